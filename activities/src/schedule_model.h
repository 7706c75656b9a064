#pragma once
// The discrete-event model of one replication (docs/runner.md, the
// schedule pass): activities with precedence, durations or fleet work, layout
// effects, fleet units cycling through resources and routes. Every unit
// movement is recorded as trajectory knots for the planner; the worker trips
// are only listed here (they are planned afterwards, see trip_planner.h).

#include "sitesim/activities/results.h"
#include "sitesim/activities/scenario.h"
#include "sitesim/planning/moving_body.h"

#include <cstdint>
#include <optional>
#include <string>
#include <map>
#include <vector>

namespace sitesim::activities::detail {

/// A worker trip to plan: which trip template and when it departs.
struct TripRequest {
  double depart = 0.0;
  std::size_t worker = 0;  ///< index into Scenario::workers
  const Trip* trip = nullptr;
  std::string source;    ///< key path of the trip template
  std::string activity;  ///< owning activity id, or ""
};

/// A stationary work to evaluate: which template, and its absolute span.
struct StationRequest {
  std::size_t worker = 0;  ///< index into Scenario::workers
  const WorkAt* work = nullptr;
  double from = 0.0;
  double until = 0.0;    ///< > from
  std::string source;    ///< key path of the template
  std::string activity;  ///< owning activity id, or ""
};

/// What the discrete-event model of one replication produced.
struct ScheduleOutcome {
  bool finished = true;
  double makespan = 0.0;
  std::vector<ActivityRecord> activities;  ///< in scenario order
  std::vector<LayoutEpoch> epochs;         ///< epochs[0].start == 0
  std::vector<FleetRecord> fleets;
  std::vector<ResourceRecord> resources;
  std::vector<planning::MovingBody> units;  ///< fleet units' motion
  /// Where units on an off-site leg are in `units` (a point outside the
  /// site: no body there meets a worker); unset when no cycle leaves the site.
  std::optional<Vec2> offsite_point;
  /// Per resource that drives a machine (MachineEntry::loader): its services
  /// as [begin, end] in time order of their start.
  std::map<std::string, std::vector<std::pair<double, double>>> services;
  std::vector<engine::TraceRecord> trace;  ///< empty unless traced
};

/// Runs the schedule of replication `replication` under `seed` up to run.horizon.
ScheduleOutcome simulate_schedule(const Scenario& scenario, std::uint64_t seed, int replication,
                                  bool trace);

/// Every trip departing in this replication, sorted by (depart, source order).
std::vector<TripRequest> list_trips(const Scenario& scenario, const ScheduleOutcome& outcome);
/// The stationary work of one replication, in order of `from`: a worker's
/// from `from` to `until` (or the end of the project, as a recurring trip);
/// an activity's at offsets from its start, cut at its finish; every span cut
/// at run.horizon, and left out when nothing of it remains.
std::vector<StationRequest> list_stations(const Scenario& scenario, const ScheduleOutcome& outcome);

}  // namespace sitesim::activities::detail
