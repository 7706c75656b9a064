# Tests of `sitesim sweep`, `merge` and `check` (CLI level), unit tests of
# their pure helpers (the app libraries they link), and the regression suite.
list(APPEND SITESIM_APPS_TEST_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/sweep_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_units_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/merge_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_resume_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/check_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/horizon_cut_cli_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_trend_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_svg_test.cpp
)
list(APPEND SITESIM_APPS_TEST_LIBS sitesim_check sitesim_sweep)
# The regression suite: every scenario's expect: block must hold.
add_test(NAME regression_suite
  COMMAND $<TARGET_FILE:sitesim> check ${PROJECT_SOURCE_DIR}/scenarios/suites/regression --jobs 2 --quiet
          --junit ${PROJECT_BINARY_DIR}/test-scratch/regression-junit.xml)
# The flagship's sweep expectations (the fleet-size trade-off) must hold.
add_test(NAME flagship_sweep_expectations
  COMMAND $<TARGET_FILE:sitesim> check ${PROJECT_SOURCE_DIR}/scenarios/flagship.yaml --quiet)
# The main job end to end, its sweep.csv read by an independent script.
add_test(NAME main_job_tradeoff
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/flagship/main_job_test.sh $<TARGET_FILE:sitesim> ${PROJECT_SOURCE_DIR}
          ${PROJECT_BINARY_DIR}/test-scratch/main_job)
set_tests_properties(main_job_tradeoff PROPERTIES TIMEOUT 300)
