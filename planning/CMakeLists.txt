# planning: geometry, GVD roadmap, path search, moving bodies, space-time
# obstacles, STOP/MOVE plans, trajectory safety. Knows nothing of events.
# Source lists are split by sub-area so that they can be edited independently;
# include() without OPTIONAL makes a missing list a configure error.
set(SITESIM_PLANNING_SOURCES src/assert.cpp src/geometry.cpp src/polygon_index.cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/roadmap_sources.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/spacetime_sources.cmake)
sitesim_add_module(planning SOURCES ${SITESIM_PLANNING_SOURCES}
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS Boost::boost Boost::graph sitesim_dep::fcl)
