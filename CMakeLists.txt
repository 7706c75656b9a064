cmake_minimum_required(VERSION 3.22)
project(sitesim VERSION 0.1.0 LANGUAGES CXX)

# Struck-by hazard simulator: engine (DES kernel), planning (GVD roadmap,
# space-time plans), activities (scenario model + runner), apps (CLI).

set(SITESIM_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(SITESIM_TOP_LEVEL ON)
endif()

option(SITESIM_WERROR "Treat compiler warnings as errors" OFF)
option(SITESIM_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(SITESIM_BUILD_TESTS "Build the tests" ${SITESIM_TOP_LEVEL})
option(SITESIM_BUILD_BENCH "Build the benchmarks" ${SITESIM_TOP_LEVEL})
option(SITESIM_PYTHON "Build the Python module (python/, pybind11)" ON)
option(SITESIM_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; tools/fuzz.sh)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(SitesimWarnings)
include(SitesimDependencies)
include(SitesimModule)
include(SitesimFuzz)

add_subdirectory(engine)
add_subdirectory(planning)
add_subdirectory(activities)
add_subdirectory(apps/sitesim)
add_subdirectory(examples)

if(SITESIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# After enable_testing(): its pytest tests register with ctest.
if(SITESIM_PYTHON)
  add_subdirectory(python)
endif()
if(SITESIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SITESIM_FUZZ_ACTIVE)
  add_subdirectory(fuzz)
endif()

include(SitesimInstall)
