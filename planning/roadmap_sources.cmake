# Roadmap (GVD) and path search sources of the planning module.
list(APPEND SITESIM_PLANNING_SOURCES
  src/quantize.cpp
  src/roadmap_obstacle_index.cpp
  src/roadmap_samples.cpp
  src/roadmap_build.cpp
  src/roadmap_chains.cpp
  src/roadmap_chain.cpp)
list(APPEND SITESIM_PLANNING_SOURCES
  src/path_join.cpp
  src/path_astar.cpp
  src/path_simplify.cpp
  src/path_search.cpp
  src/roadmap_cache.cpp)
