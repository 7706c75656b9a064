#pragma once
// Plans one worker trip after the schedule has run (docs/runner.md, the
// trip pass): equipment does not yield to workers, so the motion of every
// body over the trip's window is already known. The trip is planned on the
// roadmap of the layout epoch in force at its departure.

#include "schedule_model.h"

#include "sitesim/planning/moving_body.h"
#include "sitesim/planning/roadmap_cache.h"
#include "sitesim/planning/route_timeline.h"

#include <optional>

#include <vector>

namespace sitesim::activities::detail {

/// The bodies of one replication: scripted equipment by its period (its knots
/// generated per window, so memory does not grow with horizon x frequency),
/// fleet units by their knots sorted by time; sliced cheaply per trip window.
class BodyTimeline {
 public:
  /// One body: `route` set for scripted equipment (then `body.trajectory` is
  /// empty), else the body's own knots.
  struct Entry {
    planning::MovingBody body;
    std::optional<planning::RouteTimeline> route;
  };
  /// `offsite_point`: where fleet units on an off-site leg are (ScheduleOutcome);
  /// `owners[i]`: the worker whose stationary work entry i is (a standing
  /// worker's body, stationary_work.h), "" for equipment; empty: every entry is equipment.
  explicit BodyTimeline(std::vector<Entry> bodies,
                        std::optional<planning::Vec2> offsite_point = std::nullopt,
                        std::vector<std::string> owners = {})
      : bodies_(std::move(bodies)), offsite_point_(offsite_point), owners_(std::move(owners)) {}
  /// Each body's planning::window over [t0, t1] (trajectory_window.h: the knots
  /// inside and one either side, exact on [t0, t1]), in entry order.
  /// The standing bodies of worker `skip` (its own, for its own trips) stay
  /// where they wait off the site (their first knot) throughout.
  std::vector<planning::MovingBody> window(double t0, double t1,
                                           const std::string& skip = "") const;
  const std::vector<Entry>& entries() const { return bodies_; }
  const std::optional<planning::Vec2>& offsite_point() const { return offsite_point_; }
  /// The worker whose standing body entry i is, or "" for equipment.
  const std::string& owner(std::size_t i) const;

 private:
  std::vector<Entry> bodies_;
  std::optional<planning::Vec2> offsite_point_;
  std::vector<std::string> owners_;  ///< empty: every entry is equipment
};

/// A box body's heading at t0 from its whole motion (for a window cut at t0).
planning::Vec2 heading_before(const planning::MovingBody& body,
                              const planning::RouteTimeline* route, double t0);

/// A planned trip: its record and its conflicts (naive and residual).
struct PlannedTrip {
  TripRecord record;
  std::vector<ConflictRecord> conflicts;
  /// The executed plan as timed knots (trajectories.csv); empty when unreachable.
  planning::Trajectory trajectory;
};

/// Plans `request` on the roadmap of its epoch, ranking up to
/// planning.alternatives candidate paths by planning.rank.
PlannedTrip plan_trip(const Scenario& scenario, const TripRequest& request,
                      const std::vector<LayoutEpoch>& epochs, const BodyTimeline& bodies,
                      planning::RoadmapCache& roadmaps);

}  // namespace sitesim::activities::detail
