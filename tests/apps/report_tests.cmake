# report.html tests: unit tests of the renderer in apps_tests, and a
# browser test that opens a shipped scenario's report in headless Chromium.
list(APPEND SITESIM_APPS_TEST_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/report_html_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/report_machines_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/report_thin_test.cpp)
# apps_tests links the renderer library itself.
list(APPEND SITESIM_APPS_TEST_LIBS sitesim_report)

# The script exits 77 (skipped) when no Chromium is installed, so builds
# without it still pass; `ctest -L browser` runs only this test.
add_test(NAME report_browser
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/browser/report_browser_test.sh
          $<TARGET_FILE:sitesim> ${PROJECT_SOURCE_DIR}/scenarios/earthmoving.yaml
          ${PROJECT_BINARY_DIR}/test-scratch/report_browser)
set_tests_properties(report_browser PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 180)

# The sweep's report.html opens on the trade-off chart (1280x800 screenshot).
add_test(NAME sweep_report_browser
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/browser/sweep_report_screenshot_test.sh
          $<TARGET_FILE:sitesim> ${PROJECT_SOURCE_DIR}/scenarios/flagship.yaml
          ${PROJECT_BINARY_DIR}/test-scratch/sweep_report_browser)
set_tests_properties(sweep_report_browser PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 180)

# report.html of a long thin site (8:1): the map spans more than 80% of a
# 1280 px page in a headless-Chromium screenshot.
add_test(NAME report_long_site_browser
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/browser/long_site_screenshot_test.sh
          $<TARGET_FILE:sitesim> ${PROJECT_SOURCE_DIR}/tests/browser/long-thin-site.yaml
          ${PROJECT_BINARY_DIR}/test-scratch/report_long_site_browser)
set_tests_properties(report_long_site_browser PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 180)

# report.html of the shipped machine scenarios: every machine drawn, turning
# with its knots, a crane's load hidden while the hook is empty (the page's
# self-test), and a screenshot of the replay at a time of interest.
add_test(NAME report_excavator_browser
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/browser/report_machines_browser_test.sh
          $<TARGET_FILE:sitesim> ${PROJECT_SOURCE_DIR}/scenarios/suites/regression/excavator_loading_beside_survey.yaml
          ${PROJECT_BINARY_DIR}/test-scratch/report_excavator_browser boom 7.8)
add_test(NAME report_crane_browser
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/browser/report_machines_browser_test.sh
          $<TARGET_FILE:sitesim> ${PROJECT_SOURCE_DIR}/scenarios/suites/regression/tower_crane_over_walkway.yaml
          ${PROJECT_BINARY_DIR}/test-scratch/report_crane_browser load 37.5)
set_tests_properties(report_excavator_browser report_crane_browser PROPERTIES
  LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 180)
