include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
sitesim_add_test_exe(activities_tests SOURCES ${SITESIM_ACTIVITIES_TEST_SOURCES}
  LIBS sitesim::activities)
