#pragma once
// Stationary work (`work_at`, docs/scenario-format.md section 8.2): a worker
// standing at a point or working in an area for a time is exposed to the
// bodies like a trip, and a worker standing at a point is a standing body for
// the other workers' trips.

#include "schedule_model.h"
#include "trip_planner.h"

#include <string>
#include <vector>

namespace sitesim::activities::detail {

/// One evaluated stationary work: its record and its conflicts.
struct PlannedStation {
  StationRecord record;
  std::vector<ConflictRecord> conflicts;
};

/// The standing body of each point station (a disk of the worker's radius,
/// id "worker:ID"), appended to `bodies` with its owner in `owners`: off the
/// site (far beyond the boundary) before `from` and after `until`.
void add_station_bodies(const Scenario& scenario, const std::vector<StationRequest>& stations,
                        std::vector<BodyTimeline::Entry>& bodies, std::vector<std::string>& owners);

/// `station` against the equipment bodies of `timeline` (not the standing
/// workers): a point as a worker standing there (planning::evaluate_conflicts),
/// an area by planning::evaluate_area.
PlannedStation evaluate_station(const Scenario& scenario, const StationRequest& station,
                                const BodyTimeline& timeline);

}  // namespace sitesim::activities::detail
