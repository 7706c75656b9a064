# CLI tests: they run the built sitesim executable (SITESIM_BINARY_DIR/bin/sitesim).
set(SITESIM_APPS_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/golden_test.cpp)
# Per-area lists; each may also append to SITESIM_APPS_TEST_LIBS.
set(SITESIM_APPS_TEST_LIBS sitesim::activities nlohmann_json::nlohmann_json)
include(${CMAKE_CURRENT_SOURCE_DIR}/cli_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/sweep_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/report_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/roadmap_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/outputs_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/loader_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/scale_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/plan_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/provenance_tests.cmake)
sitesim_add_test_exe(apps_tests SOURCES ${SITESIM_APPS_TEST_SOURCES}
  LIBS ${SITESIM_APPS_TEST_LIBS})
add_dependencies(apps_tests sitesim)
