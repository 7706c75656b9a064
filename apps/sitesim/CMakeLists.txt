# The sitesim CLI: argument parsing (CLI11) and writers only, no model logic.
# Each subcommand lives in <name>_command.cpp, listed in main.cpp's command
# table (command.h); a new command's source is added here and nowhere else
# in CMake.
set(SITESIM_APP_SOURCES
  main.cpp
  command.cpp
  cli_util.cpp
  validate_command.cpp
  roadmap_command.cpp
  plan_command.cpp
  run_command.cpp
  sweep_command.cpp
  merge_command.cpp
  check_command.cpp)
set(SITESIM_APP_LIBS sitesim::activities sitesim::planning sitesim::engine
  nlohmann_json::nlohmann_json CLI11::CLI11 Threads::Threads)
# Further sources, listed per area so that areas can be edited independently;
# an area that needs a library appends it to SITESIM_APP_LIBS.
include(${CMAKE_CURRENT_SOURCE_DIR}/extra_sources.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/sweep_sources.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/report_sources.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/geojson_sources.cmake)
add_executable(sitesim ${SITESIM_APP_SOURCES})
target_link_libraries(sitesim PRIVATE ${SITESIM_APP_LIBS})
sitesim_set_warnings(sitesim)
install(TARGETS sitesim RUNTIME DESTINATION bin)
target_compile_definitions(sitesim PRIVATE SITESIM_VERSION="${PROJECT_VERSION}")
