# engine: the discrete-event kernel. Knows nothing of construction or geometry.
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
sitesim_add_module(engine SOURCES ${SITESIM_ENGINE_SOURCES})
