# Tests of how outputs are written (CLI level): escaping of user text in every
# SVG/HTML/XML writer, special files as targets, the atomic output set and its
# lock, SIGTERM during a run, CSV cells, console text and `check` on special
# entries; unit tests of the pure helpers (the app libraries they link).
list(APPEND SITESIM_APPS_TEST_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/escaping_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/breakdowns_cli_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/calendar_outputs_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stations_cli_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/output_files_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/output_set_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/output_set_unit_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/signal_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/streamed_file_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/text_cells_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/number_format_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/csv_table_test.cpp
)
list(APPEND SITESIM_APPS_TEST_LIBS sitesim_output)
# Headless Chromium opens the SVGs and report.html of a scenario whose ids
# are <script> elements; exits 77 (skipped) without Chromium.
add_test(NAME svg_injection_browser
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/browser/svg_injection_test.sh
          $<TARGET_FILE:sitesim> ${PROJECT_SOURCE_DIR}/tests/hostile/script-injection-ids-in-svg.yaml
          ${PROJECT_BINARY_DIR}/test-scratch/svg_injection_browser)
set_tests_properties(svg_injection_browser PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 180)
