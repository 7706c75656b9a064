# The hostile corpus: one ctest per case file, run by run_case.sh against the
# built CLI under the case's memory and time limits (README.md here).
file(GLOB SITESIM_HOSTILE_CASES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml)
foreach(case ${SITESIM_HOSTILE_CASES})
  get_filename_component(name ${case} NAME_WE)
  add_test(NAME hostile.${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh $<TARGET_FILE:sitesim> ${case}
            ${PROJECT_BINARY_DIR}/test-scratch/hostile/${name})
  # The runner enforces the case's own timeout; this only bounds a stuck runner.
  set_tests_properties(hostile.${name} PROPERTIES LABELS hostile TIMEOUT 900)
endforeach()

# The runner catches every failure kind (signal, timeout, exit code, missing
# message, internal message, replaced special file) and passes a correct run.
add_test(NAME hostile.runner_selftest
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/selftest/run_case_selftest.sh
          ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh ${CMAKE_CURRENT_SOURCE_DIR}/selftest/fake_sitesim.sh
          ${PROJECT_BINARY_DIR}/test-scratch/hostile-selftest)
set_tests_properties(hostile.runner_selftest PROPERTIES LABELS hostile TIMEOUT 120)
