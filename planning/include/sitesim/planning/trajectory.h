#pragma once
/// Timed motion in the site plane and the worker's path parametrised by arc
/// length. Lengths are in the scenario's length unit, times in seconds.

#include "sitesim/planning/geometry.h"

#include <cstddef>
#include <string>
#include <vector>

namespace sitesim::planning {

/// One knot of a piecewise-linear trajectory: the position `p` at time `t` (s).
/// `reverse`: the motion leaving this knot (to the next) is driven backwards,
/// the body facing away from its motion (docs/spacetime.md, "Reversing").
struct Knot {
  double t = 0.0;
  Vec2 p{0.0, 0.0};
  bool reverse = false;
};

/// A piecewise-linear trajectory through knots with non-decreasing times.
/// Between two knots the motion is linear in time; before the first knot the
/// mover stands at the first knot, after the last at the last (clamped). Two
/// knots with equal times and different positions are a jump (the later wins).
/// The engine hands fleet motion over in this same form.
struct Trajectory {
  std::vector<Knot> knots;  ///< t non-decreasing; may be empty (then position() is (0,0))

  /// Position at time t (s), clamped to the first/last knot outside their span.
  Vec2 position(double t) const;
  /// Velocity (length/s) on the piece that contains t; zero outside the knot span.
  Vec2 velocity(double t) const;
  /// Time of the first knot (0 when empty).
  double start_time() const;
  /// Time of the last knot (0 when empty).
  double end_time() const;
};

/// A worker's path: a polyline with its cumulative arc length. Consecutive
/// duplicate points are dropped on construction, so every stored segment has
/// a positive length (a worker segment of zero length adds nothing to s).
class WorkerPath {
 public:
  WorkerPath() = default;
  /// Builds the path through `points` (>= 1 point for a meaningful path).
  explicit WorkerPath(const std::vector<Vec2>& points);

  /// The distinct points in order (consecutive duplicates removed).
  const std::vector<Vec2>& points() const { return points_; }
  /// s at each point: cum()[0] = 0, cum().back() = length().
  const std::vector<double>& cum() const { return cum_; }
  /// Total arc length (length units, >= 0).
  double length() const { return cum_.empty() ? 0.0 : cum_.back(); }
  /// Number of segments (points().size() - 1, or 0).
  std::size_t segment_count() const { return points_.size() < 2 ? 0 : points_.size() - 1; }
  /// Index of the segment that holds arc length s (clamped to [0, length]).
  std::size_t segment_at(double s) const;
  /// The point at arc length s, clamped to [0, length].
  Vec2 position(double s) const;
  /// Unit direction of segment i (< segment_count()).
  Vec2 direction(std::size_t i) const;
  /// True when the path has no point at all.
  bool empty() const { return points_.empty(); }

 private:
  std::vector<Vec2> points_;
  std::vector<double> cum_;
};

}  // namespace sitesim::planning
