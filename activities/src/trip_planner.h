#pragma once
// Plans one worker trip after the schedule has run (ARCHITECTURE.md data
// flow step 4): equipment does not yield to workers, so the motion of every
// body over the trip's window is already known. The trip is planned on the
// roadmap of the layout epoch in force at its departure.

#include "schedule_model.h"

#include "sitesim/planning/moving_body.h"
#include "sitesim/planning/roadmap_cache.h"

#include <vector>

namespace sitesim::activities::detail {

/// Bodies with their knots sorted by time, sliced cheaply per trip window.
class BodyTimeline {
 public:
  explicit BodyTimeline(std::vector<planning::MovingBody> bodies) : bodies_(std::move(bodies)) {}
  /// Each body's motion restricted to [t0, t1] (positions outside are
  /// clamped, as Trajectory does; exact inside the window).
  std::vector<planning::MovingBody> window(double t0, double t1) const;
  const std::vector<planning::MovingBody>& all() const { return bodies_; }

 private:
  std::vector<planning::MovingBody> bodies_;
};

/// A planned trip: its record and its conflicts (naive and residual).
struct PlannedTrip {
  TripRecord record;
  std::vector<ConflictRecord> conflicts;
};

/// Plans `request` on the roadmap of its epoch, ranking up to
/// planning.alternatives candidate paths by planning.rank.
PlannedTrip plan_trip(const Scenario& scenario, const TripRequest& request, const std::vector<LayoutEpoch>& epochs,
                      const BodyTimeline& bodies, planning::RoadmapCache& roadmaps);

}  // namespace sitesim::activities::detail
