#pragma once
/// Moving bodies (equipment) as disks on piecewise-linear trajectories, and the
/// scripted route motion of the scenario's `equipment` entries (paper IV.A: the
/// dump truck going back and forth between A and B).

#include "sitesim/planning/body_part.h"
#include "sitesim/planning/drive_profile.h"
#include "sitesim/planning/trajectory.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sitesim::planning {

class Machine;  // sitesim/planning/machine.h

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
  /// Set: the body is part `part` of this articulated machine (machine.h;
  /// docs/spacetime.md, "Articulated machines"); radius and box are unused,
  /// and the trajectory stands at the machine's pivot: between its first and
  /// last knot the part is covered by its certified time slices, outside by
  /// a disk of its whole reach about the pivot.
  std::shared_ptr<const Machine> machine{};
  BodyPart part = BodyPart::body;
  /// A bound (length units) on the distance from the body's true position to
  /// trajectory.position(t) at every t: an accelerating body's knots are
  /// points of its motion and the chords between them stay within it
  /// (kChordSlack; 0: the trajectory is the motion). Regions and conflicts
  /// grow by it (docs/spacetime.md, "Accelerating bodies").
  double slack = 0.0;
  /// A box that turns at a finite rate while standing: a standing piece
  /// followed by travel in another heading is its turn, covered by the disk
  /// of the box's half-diagonal (docs/spacetime.md, "Turning in place").
  bool turns_in_place = false;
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
  std::vector<Vec2> route;  ///< >= 1 point (a single point: it stands there)
  double speed = 1.0;       ///< length units per second, > 0
  MotionPattern pattern = MotionPattern::once;
  double start = 0.0;           ///< s; stands at route[0] before
  std::optional<double> until;  ///< s; stands where it is from then on
  double dwell = 0.0;           ///< s stopped on arrival at every waypoint, >= 0
  /// Acceleration, deceleration and turn rate; zeros: constant speed, turns at once.
  DriveDynamics dynamics{};
  /// Speed-limit zones the route is slowed in (cut at their boundaries).
  std::vector<SpeedZone> zones{};
  /// True when dynamics or zones change the constant-speed motion.
  bool driven() const {
    return dynamics.accelerates() || dynamics.turn_rate > 0.0 || !zones.empty();
  }
  /// Empty, or one flag per route point: reverse[i] drives the leg arriving
  /// at route[i] backwards (for `loop`, reverse[0] the closing leg). On the way
  /// back of back-and-forth every leg is driven forwards (a leg reversed in
  /// is driven out facing the same way, without turning).
  std::vector<bool> reverse{};
};

/// The MovingBody fields that keep a route's regions conservative: the
/// chord slack of an accelerating motion, turning in place at a finite rate.
void set_drive_allowances(MovingBody& body, const DriveDynamics& dynamics);

/// The knots of `motion` covering [min(0, start), horizon] (s): the body stands
/// at route[0] until `start`, drives each leg at `speed` (zero-length legs are
/// skipped, without dwell), dwells `dwell` on arrival at each waypoint, and is
/// cut (with an interpolated knot) at min(until, horizon). A driven() motion
/// goes from rest to rest between stops (the route's start and end, every
/// waypoint with a dwell, a back-and-forth's turn-around, a lap's end, and
/// with a turn rate every waypoint where the heading changes, where it turns
/// after its dwell) by drive_run; docs/spacetime.md, "Accelerating bodies".
/// Every knot on a reversed leg (the leg's first and, for a driven() motion,
/// its inner knots) has Knot::reverse set. Times are non-decreasing; the result has at least one knot when the route is non-empty.
Trajectory route_trajectory(const RouteMotion& motion, double horizon);

}  // namespace sitesim::planning
