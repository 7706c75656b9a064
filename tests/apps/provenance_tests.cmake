# What a run records about its input: version and scenario hash (summary.json, sweep records).
list(APPEND SITESIM_APPS_TEST_SOURCES ${CMAKE_CURRENT_LIST_DIR}/provenance_test.cpp)
