# Space-time planning: trajectories, moving bodies, forbidden regions,
# STOP/MOVE velocity plans, trajectory safety and ranking of alternatives.
list(APPEND SITESIM_PLANNING_SOURCES
  src/trajectory.cpp
  src/trajectory_window.cpp
  src/moving_body.cpp
  src/machine.cpp
  src/body_pieces.cpp
  src/machine_safety.cpp
  src/route_timeline.cpp
  src/drive_profile.cpp
  src/region_math.cpp
  src/forbidden_region.cpp
  src/region_index.cpp)
list(APPEND SITESIM_PLANNING_SOURCES
  src/safety.cpp
  src/conflict_time.cpp
  src/area_safety.cpp
  src/walkways.cpp
  src/box_pet.cpp
  src/velocity_levels.cpp
  src/velocity_sweep.cpp
  src/velocity_plan.cpp
  src/velocity_fallback.cpp
  src/ranking.cpp
  src/sipp_search.cpp
  src/roadmap_exposure.cpp)
