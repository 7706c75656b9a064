# Google Benchmark programs, one per module area (bench/<area>_bench.cpp).
function(sitesim_add_bench name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN} benchmark::benchmark)
  sitesim_set_warnings(${name})
endfunction()
sitesim_add_bench(engine_bench sitesim::engine)
# The M/M/1 run beside simcpp20 and SimPy (bench/peers/README.md).
sitesim_add_bench(engine_peers_bench sitesim::engine)
sitesim_add_bench(roadmap_bench sitesim::planning)
sitesim_add_bench(trip_search_bench sitesim::planning)
sitesim_add_bench(machines_bench sitesim::planning)
# Benchmarks of what `sitesim run` does use its allocator settings in main().
add_library(sitesim_bench_cli_main OBJECT cli_allocator_main.cpp)
target_link_libraries(sitesim_bench_cli_main PRIVATE sitesim::activities benchmark::benchmark)
sitesim_set_warnings(sitesim_bench_cli_main)
sitesim_add_bench(spacetime_bench sitesim::planning sitesim::activities sitesim_bench_cli_main)
sitesim_add_bench(project_bench sitesim::activities sitesim_bench_cli_main)
sitesim_add_bench(fleet_bench sitesim::activities sitesim_bench_cli_main)
# `sitesim merge` on 1,000 and 10,000 generated run records (the real binary).
if(TARGET sitesim)
  add_executable(merge_bench merge_bench.cpp)
  target_link_libraries(merge_bench PRIVATE sitesim_sweep sitesim::activities nlohmann_json::nlohmann_json benchmark::benchmark)
  target_compile_definitions(merge_bench PRIVATE SITESIM_EXE="$<TARGET_FILE:sitesim>"
                                                 SITESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(merge_bench sitesim)
  sitesim_set_warnings(merge_bench)
endif()
