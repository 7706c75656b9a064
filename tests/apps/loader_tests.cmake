# validate and run agree on what they reject (tests/invalid files, run through the CLI).
list(APPEND SITESIM_APPS_TEST_SOURCES ${CMAKE_CURRENT_LIST_DIR}/validate_run_agree_test.cpp)
# schedule.import through the CLI: imported and YAML schedules give the same outputs.
list(APPEND SITESIM_APPS_TEST_SOURCES ${CMAKE_CURRENT_LIST_DIR}/schedule_import_cli_test.cpp)
