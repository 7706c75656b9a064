#pragma once
/// How a vehicle drives a run between two stops: speeding up from rest at
/// `accel`, keeping at most the speed allowed where it is (its own, lowered
/// inside speed-limit zones), slowing to rest at `decel` (docs/spacetime.md,
/// "Accelerating bodies"). The knots are points of the true motion; on a
/// phase that accelerates they are at most `sub_piece_seconds` apart, so the
/// straight chords between them stay within `kChordSlack` of it.

#include "sitesim/planning/trajectory.h"

#include <vector>

namespace sitesim::planning {

/// A polygon of the site inside which equipment drives at most `limit`.
struct SpeedZone {
  Polygon polygon;     ///< simple, either orientation
  double limit = 0.0;  ///< length units per second, > 0
};

/// A vehicle's dynamics; zeros keep the constant-speed model.
struct DriveDynamics {
  double accel = 0.0;  ///< length/s^2, > 0; 0: reaches its speed at once
  double decel = 0.0;  ///< length/s^2, > 0; 0: `accel` (and at once when both are 0)
  double turn_rate =
      0.0;  ///< rad/s, > 0: stops and turns at that rate where its heading changes; 0: at once
  bool accelerates() const { return accel > 0.0; }
};

/// The largest distance between the true motion and the chords between the
/// knots drive_run gives (length units): the growth of every region of an
/// accelerating body. A sub-piece of duration dt at acceleration a deviates
/// from its chord by at most a dt^2 / 8 (docs/spacetime.md).
inline constexpr double kChordSlack = 0.02;

/// The longest sub-piece (s) of a phase at acceleration a > 0: sqrt(8 kChordSlack / a).
double sub_piece_seconds(double a);

/// One straight stretch of a run at one speed limit.
struct DriveSpan {
  Vec2 from{0.0, 0.0}, to{0.0, 0.0};
  double speed = 0.0;  ///< > 0
};

/// The legs of `points` (zero-length legs dropped) cut where they cross a
/// zone's boundary; each span's speed is min(speed, the limits of the zones
/// holding its midpoint).
std::vector<DriveSpan> speed_spans(const std::vector<Vec2>& points, double speed,
                                   const std::vector<SpeedZone>& zones);

/// The knots after `t0` of driving `spans` from rest to rest (the first knot,
/// at (t0, spans[0].from), is not repeated), as fast as the limits and the
/// dynamics allow: the speed where two spans meet is at most the lower of
/// their limits (it slows down before it enters a slower stretch and speeds
/// up after it leaves it), lowered further where a stretch is too short to
/// reach it. A knot at every span's end. Without acceleration each span is
/// driven at its speed (knot times t0 + the running sum of length / speed).
std::vector<Knot> drive_run(const std::vector<DriveSpan>& spans, const DriveDynamics& dyn,
                            double t0);

/// Seconds to turn from unit heading a to unit heading b at `rate` rad/s (0 when rate is 0).
double turn_seconds(const Vec2& a, const Vec2& b, double rate);

}  // namespace sitesim::planning
