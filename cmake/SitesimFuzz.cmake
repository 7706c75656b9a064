# SITESIM_FUZZ: libFuzzer targets (fuzz/), clang only. Every project target
# then carries libFuzzer's coverage instrumentation (-fsanitize=fuzzer-no-link,
# added by sitesim_set_warnings), and a sanitizer report aborts instead of
# printing and going on, so that libFuzzer records it as a finding.
set(SITESIM_FUZZ_ACTIVE OFF)
if(SITESIM_FUZZ)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(SITESIM_FUZZ_ACTIVE ON)
  else()
    message(WARNING "SITESIM_FUZZ needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                    "the fuzz targets are not built (configure with CXX=clang++)")
  endif()
endif()
