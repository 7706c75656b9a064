# validate and run agree on what they reject (tests/invalid files, run through the CLI).
list(APPEND SITESIM_APPS_TEST_SOURCES ${CMAKE_CURRENT_LIST_DIR}/validate_run_agree_test.cpp)
