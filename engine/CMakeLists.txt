# engine: the discrete-event kernel. Knows nothing of construction or geometry.
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
sitesim_add_module(engine SOURCES ${SITESIM_ENGINE_SOURCES})
# The library is built position-independent (it may go into a shared object),
# and -fPIC alone lets GCC assume any exported function may be interposed at
# load time, so calls between the kernel's own functions stay calls instead of
# being inlined. Nothing interposes them: about 10% of the M/M/1 bench's time
# (docs/performance.md, "The engine beside its peers").
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(sitesim_engine PRIVATE -fno-semantic-interposition)
endif()
