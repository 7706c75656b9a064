#pragma once
// Queues in line at a resource's place (docs/scenario-format.md, "Queues in
// line"): the geometry of the line's places, and the line of one run, which
// writes the knots of every unit standing in it. The unit served stands at
// the place `at` (place 0); the k-th one behind it at arc length k * spacing
// along the line. When the head leaves, every unit behind drives up one place
// along the line at its own speed, starting no earlier than the unit ahead
// starts and arriving no earlier than it arrives, so that on a straight line
// two units never come closer than the spacing (docs/runner.md).

#include "sitesim/activities/scenario.h"
#include "sitesim/planning/trajectory.h"

#include <cstddef>
#include <deque>
#include <vector>

namespace sitesim::activities::detail {

/// The line's place k (0: `at`), clamped to the line's end.
Vec2 queue_place_point(const QueuePlace& q, std::size_t k);

/// The unit heading (direction of travel when moving up) at place k: along
/// the line towards `at`.
Vec2 queue_place_heading(const QueuePlace& q, std::size_t k);

/// The points a unit drives through from place k + 1 to place k (both ends
/// included, the line's vertices between them).
std::vector<Vec2> queue_leg(const QueuePlace& q, std::size_t k);

/// The line's length from `at` to its last point.
double queue_line_length(const QueuePlace& q);

/// The line of one resource in one run.
class QueueLine {
 public:
  explicit QueueLine(const QueuePlace& place) : q_(place) {}

  /// A unit standing at `from` joins at `now`: it drives straight to its
  /// place (the knots go into `trajectory`), arriving no earlier than the unit
  /// ahead reaches its own; into an empty line, coming within a spacing of
  /// the place no earlier than the last leaver is a spacing away.
  void join(planning::Trajectory& trajectory, const Vec2& from, double speed, double now);
  /// When the head (the unit granted the resource) stands at `at`.
  double head_ready() const { return members_.front().ready; }
  /// The head leaves at `now` (driving away at `speed`): the others move up
  /// one place each, the new head once the leaver has driven a spacing away.
  void leave(double now, double speed);
  std::size_t size() const { return members_.size(); }

 private:
  struct Member {
    planning::Trajectory* trajectory;
    double speed;
    double start;  // start of its last leg
    double ready;  // when it stands at its place
  };
  static void push(planning::Trajectory& tr, double t, const Vec2& p);
  const QueuePlace& q_;
  std::deque<Member> members_;
  double cleared_ = -1e300;  // when the last unit to leave is a spacing away from the place
};

}  // namespace sitesim::activities::detail
