# Find the Debian-packaged dependencies once and normalise their target names:
# yaml-cpp exports `yaml-cpp` (0.7) or `yaml-cpp::yaml-cpp` (0.8), FCL `fcl`.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
find_package(yaml-cpp REQUIRED)
find_package(fcl REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)  # JSON outputs (apps) and reading shard results
# site.geo: the GeoJSON outputs in WGS84 longitude/latitude (apps). PROJ's
# config accepts only its own major version, so the floor is checked here.
find_package(PROJ CONFIG REQUIRED)
if(PROJ_VERSION VERSION_LESS 8)
  message(FATAL_ERROR "sitesim needs PROJ 8 or later (found ${PROJ_VERSION})")
endif()
find_package(CLI11 2.1 CONFIG REQUIRED)     # the command line of apps/sitesim (header-only)
# calendar.time_zone: local site time with its offset changes, from the
# system's tz database (Debian libhowardhinnant-date-dev; date::date-tz reads
# /usr/share/zoneinfo).
find_package(date CONFIG REQUIRED)

if(NOT TARGET sitesim_dep::yaml)
  add_library(sitesim_dep_yaml INTERFACE)
  add_library(sitesim_dep::yaml ALIAS sitesim_dep_yaml)
  if(TARGET yaml-cpp::yaml-cpp)
    target_link_libraries(sitesim_dep_yaml INTERFACE yaml-cpp::yaml-cpp)
  else()
    target_link_libraries(sitesim_dep_yaml INTERFACE yaml-cpp)
  endif()
  add_library(sitesim_dep_fcl INTERFACE)
  add_library(sitesim_dep::fcl ALIAS sitesim_dep_fcl)
  target_link_libraries(sitesim_dep_fcl INTERFACE fcl)
endif()

# libdxflib (Debian libdxflib-dev) ships no CMake package: site.dxf layouts.
find_path(SITESIM_DXFLIB_INCLUDE dxflib/dl_dxf.h REQUIRED)
find_library(SITESIM_DXFLIB_LIBRARY dxflib REQUIRED)
if(NOT TARGET sitesim_dep::dxflib)
  add_library(sitesim_dep_dxflib INTERFACE)
  add_library(sitesim_dep::dxflib ALIAS sitesim_dep_dxflib)
  target_include_directories(sitesim_dep_dxflib SYSTEM INTERFACE ${SITESIM_DXFLIB_INCLUDE})
  target_link_libraries(sitesim_dep_dxflib INTERFACE ${SITESIM_DXFLIB_LIBRARY})
endif()

# libxml2 (Debian libxml2-dev): schedule.import reads MSPDI and P6 XML.
find_package(LibXml2 REQUIRED)

# The Python module (SITESIM_PYTHON): Debian's interpreter, the one that
# python3-numpy, -pandas and -pytest install into, before any python3 found
# first on PATH (pyenv, a venv); -DPython3_EXECUTABLE=... chooses another.
if(SITESIM_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG REQUIRED)
endif()

if(SITESIM_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(SITESIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
