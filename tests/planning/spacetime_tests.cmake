# Space-time planning tests.
list(APPEND SITESIM_PLANNING_TEST_SOURCES
  trajectory_test.cpp
  preconditions_test.cpp
  route_timeline_test.cpp
  forbidden_region_test.cpp
  safety_test.cpp
  conflict_time_test.cpp
  area_safety_test.cpp
  box_body_test.cpp
  machine_test.cpp
  accel_body_test.cpp
  reversing_test.cpp
  velocity_plan_test.cpp
  velocity_plan_oracle_test.cpp
  velocity_sweep_test.cpp
  ranking_test.cpp
  roadmap_search_test.cpp
  roadmap_exposure_test.cpp)
