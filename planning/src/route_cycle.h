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

/// For each of cycle_waypoints(m): whether the leg arriving there is driven
/// backwards (RouteMotion::reverse; the way back of back-and-forth forwards).
inline std::vector<bool> cycle_reverse(const RouteMotion& m) {
  auto flag = [&](std::size_t i) { return i < m.reverse.size() && m.reverse[i]; };
  std::vector<bool> r;
  for (std::size_t i = 1; i < m.route.size(); ++i) r.push_back(flag(i));
  if (m.pattern == MotionPattern::loop) r.push_back(flag(0));
  if (m.pattern == MotionPattern::back_and_forth) r.resize(2 * (m.route.size() - 1), false);
  return r;
}

}  // namespace sitesim::planning::detail
