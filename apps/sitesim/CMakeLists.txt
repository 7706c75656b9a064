# The sitesim CLI: argument parsing (CLI11) and writers only, no model logic.
# One folder per job; every folder but the executable's is a static library
# that tests/apps (and the Python module) link, so tests run the code the CLI
# runs. A folder's headers are included by file name ("run_outputs.h"): each
# library exports its folder as an include directory.
#   commands/  the executable (main.cpp's command table, one <name>_command.cpp
#              per subcommand) and sitesim_cli: parsed arguments, the CLI11
#              parser, console text, progress
#   output/    sitesim_output: the files a run writes (CSV, summary.json,
#              GeoJSON), atomic files and output sets, number formatting
#   report/    sitesim_report: report.html and its pictures
#   sweep/     sitesim_sweep: `sweep` and `merge` (specs, records, tables, charts)
#   check/     sitesim_check: `check` (expectations, trends, JUnit XML)
# Dependencies run down that list's reverse: check -> sweep -> report ->
# output -> cli. A new source goes in its folder's list below; a new command's
# <name>_command.cpp in SITESIM_APP_SOURCES and main.cpp's command table.

# sitesim_app_library(<target> <folder> SOURCES ... LIBS ...)
function(sitesim_app_library target folder)
  cmake_parse_arguments(L "" "" "SOURCES;LIBS" ${ARGN})
  list(TRANSFORM L_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/)
  add_library(${target} STATIC ${L_SOURCES})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/${folder})
  target_link_libraries(${target} PUBLIC ${L_LIBS})
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_definitions(${target} PRIVATE SITESIM_VERSION="${PROJECT_VERSION}")
  sitesim_set_warnings(${target})
endfunction()

sitesim_app_library(sitesim_cli commands
  SOURCES cli_util.cpp command.cpp console_text.cpp progress.cpp
  LIBS sitesim::activities sitesim::planning CLI11::CLI11 Threads::Threads)

# atomic_file.cpp writes one file atomically, output_set.cpp an atomic set of
# files in a directory; geo_projection.cpp places the site on the earth (PROJ).
sitesim_app_library(sitesim_output output
  SOURCES number_format.cpp csv_table.cpp atomic_file.cpp file_kind.cpp output_set.cpp staging_cleanup.cpp
          streamed_file.cpp run_outputs.cpp json_clock.cpp motion_rows.cpp scenario_hash.cpp
          geo_projection.cpp geojson_writer.cpp
  LIBS sitesim_cli sitesim::activities sitesim::planning sitesim::engine
       nlohmann_json::nlohmann_json PROJ::proj)

# report.html: the CSS/JS stay real files under report/report_assets/ and are
# embedded at build time into a generated .cpp.
set(_report_assets ${CMAKE_CURRENT_SOURCE_DIR}/report/report_assets)
set(_report_gen ${CMAKE_CURRENT_BINARY_DIR}/generated/report_assets.cpp)
add_custom_command(OUTPUT ${_report_gen}
  COMMAND ${CMAKE_COMMAND} -DOUT=${_report_gen} -DCSS=${_report_assets}/report.css
          -DJS=${_report_assets}/report.js -P ${_report_assets}/embed_assets.cmake
  DEPENDS ${_report_assets}/report.css ${_report_assets}/report.js ${_report_assets}/embed_assets.cmake
  COMMENT "Embedding report.html assets" VERBATIM)
sitesim_app_library(sitesim_report report
  SOURCES report_html.cpp report_layout.cpp report_machines.cpp report_replay.cpp report_st.cpp
          report_thin.cpp report_write.cpp
  LIBS sitesim_output sitesim::activities sitesim::planning nlohmann_json::nlohmann_json)
target_sources(sitesim_report PRIVATE ${_report_gen})

# `sweep --resume` (sweep_resume.cpp) and `sweep --slurm` (sweep_slurm.cpp) too.
sitesim_app_library(sitesim_sweep sweep
  SOURCES sweep_spec.cpp sweep_record.cpp sweep_table.cpp sweep_svg.cpp sweep_reading.cpp
          sweep_runner.cpp merge_runs.cpp sweep_resume.cpp sweep_slurm.cpp
  LIBS sitesim_report sitesim_output sitesim_cli sitesim::activities nlohmann_json::nlohmann_json)

sitesim_app_library(sitesim_check check
  SOURCES check_eval.cpp check_run.cpp check_sweep.cpp check_trend.cpp junit_xml.cpp
  LIBS sitesim_sweep sitesim_output sitesim_cli sitesim::activities nlohmann_json::nlohmann_json)

set(SITESIM_APP_SOURCES
  main.cpp
  validate_command.cpp
  roadmap_command.cpp
  plan_command.cpp
  run_command.cpp
  sweep_command.cpp
  merge_command.cpp
  check_command.cpp)
list(TRANSFORM SITESIM_APP_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/commands/)
add_executable(sitesim ${SITESIM_APP_SOURCES})
target_link_libraries(sitesim PRIVATE sitesim_check sitesim_sweep sitesim_report sitesim_output
  sitesim_cli sitesim::activities sitesim::planning sitesim::engine
  nlohmann_json::nlohmann_json CLI11::CLI11 Threads::Threads)
sitesim_set_warnings(sitesim)
install(TARGETS sitesim RUNTIME DESTINATION bin)
target_compile_definitions(sitesim PRIVATE SITESIM_VERSION="${PROJECT_VERSION}")
