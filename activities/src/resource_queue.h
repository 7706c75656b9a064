#pragma once
// Queues in line at a resource's place (docs/scenario-format.md, "Queues in
// line"): the geometry of the line's places, and the line of one run, which
// writes the knots of every unit standing in it. The unit served stands at
// the place `at` (place 0); the k-th one behind it at arc length k * spacing
// along the line. When the head leaves, every unit behind drives up one place
// along the line at its own speed, starting no earlier than the unit ahead
// starts and arriving no earlier than it arrives, so that on a straight line
// two units never come closer than the spacing (docs/runner.md). On a
// calendar line (every fleet that uses the resource follows the site
// calendar) the same rules hold on the working clock: the drives progress in
// working time only and the units stand where they are outside it, so the
// rules that keep them a spacing apart hold as in elapsed time.

#include "sitesim/activities/scenario.h"
#include "sitesim/activities/working_calendar.h"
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
  /// `calendar`: the working clock every unit of the line drives on (null: elapsed time).
  QueueLine(const QueuePlace& place, const WorkingCalendar* calendar) : q_(place), cal_(calendar) {}

  /// A unit standing at `from` joins at `now`: it drives straight to its
  /// place (the knots go into `trajectory`), arriving no earlier than the unit
  /// ahead reaches its own; into an empty line, coming within a spacing of
  /// the place no earlier than the last leaver is a spacing away.
  void join(planning::Trajectory& trajectory, const Vec2& from, double speed, double now);
  /// When the head (the unit granted the resource) stands at `at` (elapsed).
  double head_ready() const { return members_.front().ready_at; }
  /// The head leaves at `now` (driving away at `speed`): the others move up
  /// one place each, the new head once the leaver has driven a spacing away.
  void leave(double now, double speed);
  std::size_t size() const { return members_.size(); }

 private:
  // Times on the line's clock: working seconds since t = 0 on a calendar,
  // else elapsed seconds; `ready_at` is always elapsed.
  struct Member {
    planning::Trajectory* trajectory;
    double speed;
    double start;  // start of its last leg
    double ready;  // when it stands at its place
    double ready_at;
  };
  static void push(planning::Trajectory& tr, double t, const Vec2& p);
  /// The line's clock at elapsed `t`, and the elapsed instant at which the
  /// clock reads `w` >= clock(now) (a working instant, or a span's end).
  double clock(double t) const {
    if (!cal_) return t;
    // The run's instants only grow: count on from the last one asked.
    if (t < clock_at_) clock_at_ = clock_ = 0.0;
    clock_ += cal_->working_between(clock_at_, t);
    clock_at_ = t;
    return clock_;
  }
  double instant(double now, double now_clock, double w) const {
    return !cal_ ? w : w <= now_clock ? now : cal_->add_working(now, w - now_clock);
  }
  /// Appends the drive through `points` from clock time `start` (elapsed
  /// `at`) taking `drive` on the clock; returns the elapsed arrival.
  double drive(planning::Trajectory& tr, const std::vector<Vec2>& points, double speed,
               double start, double at, double drive) const;
  const QueuePlace& q_;
  const WorkingCalendar* cal_;
  mutable double clock_at_ = 0.0, clock_ = 0.0;  // clock(clock_at_) == clock_
  std::deque<Member> members_;
  double cleared_ = -1e300;  // when the last unit to leave is a spacing away from the place
};

}  // namespace sitesim::activities::detail
