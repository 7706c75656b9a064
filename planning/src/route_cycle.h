#pragma once
// The waypoints of one cycle of a scripted route, shared by the full
// expansion (route_trajectory) and the periodic form (RouteTimeline).

#include "sitesim/planning/moving_body.h"

#include <vector>

namespace sitesim::planning::detail {

/// The waypoint sequence of one cycle after route[0]: for `once` the route
/// itself, for `loop` closed back to route[0], for back-and-forth there and back.
inline std::vector<Vec2> cycle_waypoints(const RouteMotion& m) {
  std::vector<Vec2> w(m.route.begin() + 1, m.route.end());
  if (m.pattern == MotionPattern::loop) w.push_back(m.route.front());
  if (m.pattern == MotionPattern::back_and_forth) {
    for (std::size_t i = m.route.size() - 1; i-- > 0;) w.push_back(m.route[i]);
  }
  return w;
}

}  // namespace sitesim::planning::detail
