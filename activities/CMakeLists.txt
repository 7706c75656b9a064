# activities: the construction model (scenario YAML -> validated value types,
# schedule, fleets, workers) and the runner that couples engine and planning.
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
sitesim_add_module(activities SOURCES ${SITESIM_ACTIVITIES_SOURCES}
  PUBLIC_DEPS sitesim::engine sitesim::planning
  PRIVATE_DEPS sitesim_dep::yaml sitesim_dep::dxflib LibXml2::LibXml2 date::date-tz Boost::boost Boost::graph Threads::Threads)
set_source_files_properties(src/version.cpp PROPERTIES COMPILE_DEFINITIONS SITESIM_PROJECT_VERSION="${PROJECT_VERSION}")
