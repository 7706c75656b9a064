#include "sitesim/planning/moving_body.h"

#include "motion_pieces.h"
#include "route_cycle.h"

#include "sitesim/planning/route_timeline.h"

#include <algorithm>
#include <cstddef>
#include <limits>

namespace sitesim::planning {
namespace {

/// Appends knots for one pass over `waypoints`, stopping at `end`; returns false
/// once the end time is reached.
bool append_cycle(const std::vector<Vec2>& waypoints, const std::vector<bool>& reverse,
                  const RouteMotion& m, double end, std::vector<Knot>& knots) {
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const Vec2& target = waypoints[i];
    const double len = (target - knots.back().p).norm();
    if (len <= 1e-12) continue;         // zero-length leg: no motion, no dwell
    knots.back().reverse = reverse[i];  // the knot the leg leaves
    const Knot from = knots.back();
    const double arrive = from.t + len / m.speed;
    if (arrive >= end) {
      knots.push_back({end, from.p + (target - from.p) * ((end - from.t) / (arrive - from.t))});
      return false;
    }
    knots.push_back({arrive, target});
    if (m.dwell > 0.0) {
      knots.push_back({std::min(arrive + m.dwell, end), target});
      if (arrive + m.dwell >= end) return false;
    }
  }
  return true;
}

}  // namespace

Trajectory route_trajectory(const RouteMotion& m, double horizon) {
  Trajectory out;
  if (m.route.empty()) return out;
  // One generator for the periodic form and the full expansion of a driven motion.
  if (m.driven())
    return RouteTimeline(m, horizon)
        .window(-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  const double t0 = std::min(0.0, m.start);
  const double end = std::max(t0, m.until ? std::min(*m.until, horizon) : horizon);
  out.knots.push_back({t0, m.route.front()});
  if (m.start > t0) out.knots.push_back({std::min(m.start, end), m.route.front()});
  if (m.start >= end || m.speed <= 0.0) return out;
  const std::vector<Vec2> waypoints = detail::cycle_waypoints(m);
  const std::vector<bool> reverse = detail::cycle_reverse(m);
  for (;;) {
    const std::size_t before = out.knots.size();
    if (!append_cycle(waypoints, reverse, m, end, out.knots)) break;
    // `once` ends after one pass; a cycle that added nothing never moves.
    if (m.pattern == MotionPattern::once || out.knots.size() == before) break;
  }
  return out;
}

Vec2 body_heading(const MovingBody& body, double t) {
  const std::vector<detail::MotionPiece> pieces = detail::motion_pieces(body.trajectory);
  if (pieces.empty()) return body.initial_heading.value_or(Vec2(1.0, 0.0));
  const std::vector<Vec2> headings = detail::piece_headings(pieces, body.initial_heading);
  auto it = std::upper_bound(pieces.begin(), pieces.end(), t,
                             [](double x, const detail::MotionPiece& p) { return x < p.ta; });
  return headings[it == pieces.begin() ? 0 : static_cast<std::size_t>(it - pieces.begin()) - 1];
}

void set_drive_allowances(MovingBody& body, const DriveDynamics& dynamics) {
  body.slack = dynamics.accelerates() ? kChordSlack : 0.0;
  body.turns_in_place = body.box.has_value() && dynamics.turn_rate > 0.0;
}

std::optional<Vec2> first_leg_heading(const RouteMotion& m) {
  for (std::size_t i = 0; i + 1 < m.route.size(); ++i) {
    const Vec2 d = m.route[i + 1] - m.route[i];
    if (d.norm() <= 1e-12) continue;
    const bool back = i + 1 < m.reverse.size() && m.reverse[i + 1];
    return Vec2(back ? -d.normalized() : d.normalized());
  }
  return std::nullopt;
}

bool body_reversing(const MovingBody& body, double t) {
  const std::vector<detail::MotionPiece> pieces = detail::motion_pieces(body.trajectory);
  auto it = std::upper_bound(pieces.begin(), pieces.end(), t,
                             [](double x, const detail::MotionPiece& p) { return x < p.ta; });
  return it != pieces.begin() && (it - 1)->reverse;
}

std::optional<Vec2> first_leg_heading(const std::vector<Vec2>& route) {
  for (std::size_t i = 0; i + 1 < route.size(); ++i) {
    const Vec2 d = route[i + 1] - route[i];
    if (d.norm() > 1e-12) return Vec2(d.normalized());
  }
  return std::nullopt;
}

}  // namespace sitesim::planning
