# The sitesim CLI: argument parsing (CLI11) and writers only, no model logic.
# Each subcommand lives in <name>_command.cpp, listed in main.cpp's command table (command.h).
set(SITESIM_APP_SOURCES main.cpp command.cpp cli_util.cpp)
foreach(cmd validate roadmap plan run sweep merge check)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${cmd}_command.cpp)
    list(APPEND SITESIM_APP_SOURCES ${cmd}_command.cpp)
  endif()
endforeach()
# Further sources, listed per area so that areas can be edited independently.
foreach(part extra sweep report geojson)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}_sources.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${part}_sources.cmake)
  endif()
endforeach()
add_executable(sitesim ${SITESIM_APP_SOURCES})
target_link_libraries(sitesim PRIVATE sitesim::activities sitesim::planning sitesim::engine
  nlohmann_json::nlohmann_json CLI11::CLI11 Threads::Threads)
sitesim_set_warnings(sitesim)
install(TARGETS sitesim RUNTIME DESTINATION bin)
target_compile_definitions(sitesim PRIVATE SITESIM_VERSION="${PROJECT_VERSION}")
