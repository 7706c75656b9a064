# `sitesim plan` = `run` on a trip, its selectors; the motion files
# trajectories.csv and equipment.csv against trips.csv and a recomputation.
list(APPEND SITESIM_APPS_TEST_SOURCES ${CMAKE_CURRENT_LIST_DIR}/plan_cli_test.cpp)
# Reversing bodies end to end: the part column, headings, the zone in the SVG and report.
list(APPEND SITESIM_APPS_TEST_SOURCES ${CMAKE_CURRENT_LIST_DIR}/reversing_cli_test.cpp)
