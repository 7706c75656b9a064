# CLI tests: they run the built sitesim executable (SITESIM_BINARY_DIR/bin/sitesim).
set(SITESIM_APPS_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/golden_test.cpp)
foreach(part cli sweep report roadmap outputs loader scale plan provenance)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}_tests.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${part}_tests.cmake)
  endif()
endforeach()
sitesim_add_test_exe(apps_tests SOURCES ${SITESIM_APPS_TEST_SOURCES}
  LIBS sitesim::activities nlohmann_json::nlohmann_json)
add_dependencies(apps_tests sitesim)
