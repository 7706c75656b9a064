# Roadmap (GVD) and path search tests.
foreach(src roadmap_build_test.cpp roadmap_oracle_test.cpp path_search_test.cpp
            roadmap_cache_test.cpp roadmap_paper_site_test.cpp roadmap_fcl_oracle_test.cpp)
  if(EXISTS ${CMAKE_CURRENT_LIST_DIR}/${src})
    list(APPEND SITESIM_PLANNING_TEST_SOURCES ${src})
  endif()
endforeach()
