# Scale tests: streamed runs (same bytes, bounded memory), hard limits on the
# command line, trips past the horizon.
list(APPEND SITESIM_APPS_TEST_SOURCES ${CMAKE_CURRENT_LIST_DIR}/scale_test.cpp)
