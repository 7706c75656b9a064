# Roadmap (GVD) and path search tests.
list(APPEND SITESIM_PLANNING_TEST_SOURCES
  roadmap_build_test.cpp
  roadmap_oracle_test.cpp
  path_search_test.cpp
  roadmap_paper_site_test.cpp
  roadmap_fcl_oracle_test.cpp
  roadmap_chain_test.cpp)
