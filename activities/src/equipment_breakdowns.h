#pragma once
// Breakdowns of a scripted equipment body (docs/scenario-format.md,
// `equipment[].breakdowns`): its scripted motion with each failure's repair
// inserted where it happens. The body stands where it failed for the repair,
// then goes on along its route where it left off, so the rest of the motion
// shifts later by the repairs so far.

#include "sitesim/activities/scenario.h"
#include "sitesim/engine/random.h"
#include "sitesim/planning/trajectory.h"

#include <cstdint>

namespace sitesim::activities::detail {

/// The motion of a failing body and its failures up to the end of its motion.
struct FailingMotion {
  planning::Trajectory trajectory;  ///< knots over [min(0, start), min(until, horizon)]
  std::int64_t breakdowns = 0;      ///< failures before the end of the motion
  double repair_time = 0.0;         ///< s in repair, counted up to that end
};

/// Equipment `e` (with `e.breakdowns`) driven over [0, horizon]. Operating
/// time is time moving along the route and dwelling at its waypoints, from
/// `start` to the end of the last leg (a `once` body then stands for good);
/// `every` and `repair` are drawn alternately from `failures`, `every` first.
/// `until` is a clock time: the body stops there wherever the repairs have
/// put it. A repair running at that end counts up to it.
/// `zones`: the site's speed-limit zones along its route.
FailingMotion failing_motion(const Equipment& e, engine::RandomStream& failures, double horizon,
                             const std::vector<planning::SpeedZone>& zones = {});

}  // namespace sitesim::activities::detail
