# libFuzzer targets (docs/fuzzing.md; tools/fuzz.sh builds and runs them).
# Configured only with SITESIM_FUZZ=ON and clang (cmake/SitesimFuzz.cmake).
add_executable(loader_fuzz loader_fuzz.cpp)
target_link_libraries(loader_fuzz PRIVATE sitesim::activities)

add_executable(planner_fuzz planner_fuzz.cpp fuzz_checks.cpp)
target_link_libraries(planner_fuzz PRIVATE sitesim::planning)

foreach(target loader_fuzz planner_fuzz)
  sitesim_set_warnings(${target})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# The planner target's independent checks are harness, not code under test:
# without coverage instrumentation they cost a fraction and add no noise.
set_source_files_properties(fuzz_checks.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-sanitize-coverage=inline-8bit-counters,indirect-calls,trace-cmp,pc-table")
