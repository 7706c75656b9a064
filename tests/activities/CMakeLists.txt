include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
sitesim_add_test_exe(activities_tests SOURCES ${SITESIM_ACTIVITIES_TEST_SOURCES}
  LIBS sitesim::activities)
# trip_epochs_test.cpp searches a window's chained roadmaps with its obstacle
# stand-ins (the trip pass's private activities/src/trip_layout.h).
target_include_directories(activities_tests PRIVATE ${PROJECT_SOURCE_DIR}/activities/src)
