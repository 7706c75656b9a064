#pragma once
/// Moving bodies (equipment) as disks on piecewise-linear trajectories, and the
/// scripted route motion of the scenario's `equipment` entries (paper IV.A: the
/// dump truck going back and forth between A and B).

#include "sitesim/planning/trajectory.h"

#include <optional>
#include <string>
#include <vector>

namespace sitesim::planning {

/// An oriented box footprint (length units): centred on the trajectory
/// point, `length` along the heading, `width` across it. The heading is the
/// direction of travel, kept while standing (before any travel: the first
/// travel's; +x for a body that never moves) — docs/spacetime.md, "Box bodies".
struct BoxFootprint {
  double length = 0.0;  ///< > 0
  double width = 0.0;   ///< > 0
};

/// A body whose reference point follows `trajectory` (clamped: it stands at
/// its first knot before, at its last after): a disk of radius `radius` (> 0,
/// length units), or, when `box` is set, that oriented box (radius 0).
struct MovingBody {
  std::string id;
  double radius = 0.0;
  Trajectory trajectory;
  std::optional<BoxFootprint> box{};
  /// A box's heading (unit) while it stands before the first travel of
  /// `trajectory`; unset: that travel's. Set when `trajectory` is a window cut
  /// from a longer motion (the heading of the travel before the window).
  std::optional<Vec2> initial_heading{};
  /// Length (> 0, length units) of the reversing zone of a box body: while it
  /// drives a piece backwards (Knot::reverse) a second box, `reversing_zone`
  /// long and the footprint's width, is attached behind its rear; 0: none.
  /// Ignored for a disk (the loader allows it only with a box footprint).
  double reversing_zone = 0.0;
};

/// The heading (unit) a box body has at time t by the rule of BoxFootprint
/// (on the piece that starts at t when t is a knot time); +x for a body that
/// never moves and has no initial_heading.
Vec2 body_heading(const MovingBody& body, double t);

/// The direction of the first leg of positive length of `route`, if any.
std::optional<Vec2> first_leg_heading(const std::vector<Vec2>& route);

/// True when the piece of the body's trajectory holding t (the one that
/// starts at t when t is a knot time) moves and is driven backwards.
bool body_reversing(const MovingBody& body, double t);

/// How a scripted body repeats its route (the planning module's own enum;
/// activities maps the scenario's Pattern onto it).
enum class MotionPattern {
  once,            ///< route[0] -> ... -> route[n-1], then stands there
  loop,            ///< ... -> route[n-1] -> route[0] -> ..., forever
  back_and_forth,  ///< route[0] -> route[n-1] -> route[0] -> ..., forever
};

/// A scripted motion along a route at constant speed.
struct RouteMotion;

/// The heading of the first leg of positive length of the motion's route
/// (opposite to its direction when that leg is driven backwards), if any.
std::optional<Vec2> first_leg_heading(const RouteMotion& motion);

struct RouteMotion {
  std::vector<Vec2> route;      ///< >= 1 point (a single point: it stands there)
  double speed = 1.0;           ///< length units per second, > 0
  MotionPattern pattern = MotionPattern::once;
  double start = 0.0;           ///< s; stands at route[0] before
  std::optional<double> until;  ///< s; stands where it is from then on
  double dwell = 0.0;           ///< s stopped on arrival at every waypoint, >= 0
  /// Empty, or one flag per route point: reverse[i] drives the leg arriving
  /// at route[i] backwards (for `loop`, reverse[0] the closing leg). On the way
  /// back of back-and-forth every leg is driven forwards (a leg reversed in
  /// is driven out facing the same way, without turning).
  std::vector<bool> reverse{};
};

/// The knots of `motion` covering [min(0, start), horizon] (s): the body stands
/// at route[0] until `start`, drives each leg at `speed` (zero-length legs are
/// skipped, without dwell), dwells `dwell` on arrival at each waypoint, and is
/// cut (with an interpolated knot) at min(until, horizon); the knot that
/// starts a reversed leg has Knot::reverse set. Times are
/// non-decreasing; the result has at least one knot when the route is non-empty.
Trajectory route_trajectory(const RouteMotion& motion, double horizon);

}  // namespace sitesim::planning
