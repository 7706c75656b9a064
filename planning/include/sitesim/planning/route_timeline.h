#pragma once
/// A scripted route motion kept by its period: the knots of one cycle, from
/// which the knots of any time window are generated on demand. Memory is
/// O(route points) whatever the horizon and speed; a window costs O(route
/// points + knots in the window). Times in s, lengths in length units.

#include "sitesim/planning/moving_body.h"

#include <optional>
#include <vector>

namespace sitesim::planning {

class RouteTimeline {
 public:
  RouteTimeline() = default;
  /// The motion of route_trajectory(motion, horizon), not expanded.
  RouteTimeline(const RouteMotion& motion, double horizon);

  /// The knots of that trajectory a window [t0, t1] needs, as slicing the full
  /// expansion would give them: the last knot before t0, every knot in
  /// [t0, t1], the first knot after t1. Knot times are start + k * period +
  /// offset in the cycle, so they equal the full expansion's running sums up
  /// to rounding (a few ulps per cycle).
  Trajectory window(double t0, double t1) const;
  /// Time of one cycle (s; 0 when the body never moves).
  double period() const { return period_; }

 private:
  /// One knot of the cycle: its offset from the cycle's start and whether it
  /// ends a dwell (else it is an arrival at a waypoint).
  struct CycleKnot {
    double offset = 0.0;
    Vec2 p{0.0, 0.0};
    bool dwell_end = false;
    bool reverse = false;  ///< the leg leaving it is driven backwards (Knot::reverse)
  };

  /// The cycle of a constant-speed motion, or of a driven() one (rest to
  /// rest between stops); each returns whether the cycle's first leg is
  /// driven backwards (unset: the cycle never moves).
  std::optional<bool> constant_cycle(const RouteMotion& motion);
  std::optional<bool> driven_cycle(const RouteMotion& motion);

  std::vector<Knot> lead_;        ///< standing at route[0] until `start` (cut at the end)
  std::vector<CycleKnot> cycle_;  ///< empty: it never moves
  double start_ = 0.0;            ///< when cycle 0 begins
  double end_ = 0.0;              ///< min(until, horizon): the motion is cut there
  double period_ = 0.0;
  bool repeats_ = false;  ///< loop / back-and-forth
};

}  // namespace sitesim::planning
