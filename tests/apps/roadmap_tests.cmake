# Tests of `sitesim roadmap` (CLI level).
list(APPEND SITESIM_APPS_TEST_SOURCES ${CMAKE_CURRENT_LIST_DIR}/roadmap_cli_test.cpp)
