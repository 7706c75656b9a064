set(SITESIM_PLANNING_TEST_SOURCES geometry_test.cpp polygon_index_test.cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/roadmap_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/spacetime_tests.cmake)
sitesim_add_test_exe(planning_tests SOURCES ${SITESIM_PLANNING_TEST_SOURCES}
  LIBS sitesim::planning Boost::boost sitesim_dep::fcl)
# velocity_sweep_test.cpp calls the private planners (planning/src/velocity_internal.h).
target_include_directories(planning_tests PRIVATE ${PROJECT_SOURCE_DIR}/planning/src)
