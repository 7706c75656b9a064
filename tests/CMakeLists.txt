# One test executable per module (tests/<module>/<unit>_test.cpp).
include(GoogleTest)
function(sitesim_add_test_exe name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    SITESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SITESIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  sitesim_set_warnings(${name})
  # NO_PRETTY_VALUES: ctest names use the parameter index, not the printed
  # value (which for structs holding strings shows addresses that change).
  # LABELS: the executable's name, so that a job can pick whole modules
  # (tools/sanitize.sh --ci runs the engine and planning executables).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES TIMEOUT 600 LABELS ${name})
endfunction()
set(SITESIM_TEST_MODULES engine planning activities apps CACHE STRING
  "Modules whose test executables are built (a subset speeds up a local edit-test loop)")
set(_sitesim_known_test_modules engine planning activities apps)
foreach(module ${SITESIM_TEST_MODULES})
  # A misspelt module is an error, not a silently empty test set.
  if(NOT module IN_LIST _sitesim_known_test_modules)
    message(FATAL_ERROR "SITESIM_TEST_MODULES: unknown module '${module}' "
      "(known: ${_sitesim_known_test_modules})")
  endif()
  add_subdirectory(${module})
endforeach()

# A pytest directory as one ctest NAME, run against the built CLI ($SITESIM),
# with Debian's python3 (where python3-ezdxf, -shapely and -pyproj are installed).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
function(sitesim_add_pytest name)
  cmake_parse_arguments(T "" "TIMEOUT" "" ${ARGN})
  add_test(NAME ${name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
            --basetemp=${PROJECT_BINARY_DIR}/test-scratch/${name}-pytest)
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "SITESIM=$<TARGET_FILE:sitesim>" TIMEOUT ${T_TIMEOUT})
endfunction()

# site.dxf on drawings written by an independent DXF writer (ezdxf).
add_subdirectory(dxf)

# The GeoJSON outputs read back by an independent reader (json, shapely, pyproj).
add_subdirectory(geojson)

# Hostile inputs against the CLI: exit code, message, no crash (tests/hostile/README.md).
add_subdirectory(hostile)

# Sweeps on a private single-node Slurm and with GNU parallel (tests/cluster).
add_subdirectory(cluster)

# The C++ sources are in .clang-format's layout (tools/format.sh reformats them).
add_test(NAME format_check COMMAND ${PROJECT_SOURCE_DIR}/tools/format.sh --check)
set_tests_properties(format_check PROPERTIES LABELS lint)

# The installed package works for a downstream CMake project.
add_test(NAME install_consumer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.sh ${PROJECT_BINARY_DIR}
          ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test-scratch/consumer)
set_tests_properties(install_consumer PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION "makespan [0-9.]+ s, [0-9]+ trips")
