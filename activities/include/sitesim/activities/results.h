#pragma once
/// What one run of a scenario produces: per-replication records (activities,
/// trips, conflicts, layout epochs) and the figures summarised across
/// replications. Times in seconds, lengths in the scenario's unit.

#include "sitesim/activities/scenario.h"
#include "sitesim/engine/trace.h"
#include "sitesim/planning/moving_body.h"
#include "sitesim/planning/velocity_plan.h"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sitesim::activities {

/// When an activity ran in one replication.
struct ActivityRecord {
  std::string id;
  double start = 0.0;       ///< meaningful only when `started`
  double finish = 0.0;      ///< meaningful only when `finished`
  std::int64_t cycles = 0;  ///< fleet cycles completed (work-driven activities)
  double down_time =
      0.0;  ///< s its fleet's units stood in repair during its work (up to the end of the run)
  bool started = false;  ///< false when the horizon came first
  bool finished = false;
};

/// A layout epoch: from `start` the obstacles with these indices (into
/// Scenario::site.obstacles, ascending) are present.
struct LayoutEpoch {
  double start = 0.0;
  std::vector<int> present;
};

/// One planned worker trip.
struct TripRecord {
  std::int64_t index = 0;  ///< order of departure in the replication
  std::string worker;
  std::string source;    ///< "workers[0].trips[1]" or "activities[2].trips[0]"
  std::string activity;  ///< the activity it belongs to, or ""
  int epoch = 0;
  double depart = 0.0;
  planning::PlanStatus status = planning::PlanStatus::unreachable;
  /// Why unreachable ("goal_blocked", ...); `past_horizon` for a planned trip
  /// whose plan or naive walk ends after run.horizon (motion past it is not
  /// known, so conflicts there are missed); else "".
  std::string reason;
  double length = 0.0;
  double arrive = 0.0;  ///< safe/unavoidable only
  double wait = 0.0;
  double naive_arrive = 0.0;
  int alternatives = 0;  ///< candidate paths ranked
  int naive_conflicts = 0;
  int residual_conflicts = 0;
  double exposure = 0.0;  ///< s in conflict in the executed plan
  double min_clearance = 0.0;
  double shortest_length = 0.0;  ///< the shortest roadmap route (the given path for a `path` trip)
  std::optional<double>
      shortest_arrive;     ///< earliest safe arrival on that route; absent when it has none
  double detour = 0.0;     ///< length - shortest_length
  std::vector<Vec2> path;  ///< the chosen path (empty when unreachable)
  std::vector<planning::PlanSegment> plan;  ///< the executed STOP/MOVE plan
};

/// One struck-by conflict (SUMO-SSM-like record).
struct ConflictRecord {
  std::int64_t trip = 0;  ///< TripRecord::index
  std::string worker;
  std::string body;       ///< equipment id or "fleet#unit"
  bool residual = false;  ///< true: in the executed plan; false: naive walk
  double begin = 0.0;
  double end = 0.0;
  double min_separation = 0.0;
  Vec2 at{0.0, 0.0};
  std::optional<double> ttc;
  std::optional<double> pet;
  /// The part of the body involved (planning::part_name: body, or
  /// reversing_zone, tail, boom, load, drop_zone; conflicts.csv `part`).
  std::string part{};
};

/// One stationary work of a replication (stations.csv): a worker standing at
/// a point or working in an area over [from, until], exposed to the bodies
/// (its conflicts are ConflictRecords with `trip` = this index).
struct StationRecord {
  std::int64_t index = 0;  ///< order of `from` in the replication
  std::string worker;
  std::string source;    ///< "workers[0].work_at[1]" or "activities[2].work_at[0]"
  std::string activity;  ///< the activity it belongs to, or ""
  bool area = false;     ///< a polygon work area (else a point)
  Vec2 at{0.0, 0.0};     ///< the point, or the area's first vertex
  double from = 0.0;
  double until = 0.0;
  int conflicts = 0;
  double exposure = 0.0;                 ///< s in conflict
  std::optional<double> min_separation;  ///< least over its conflicts; none without one
};

/// One knot of a body's motion as equipment.csv lists it.
struct BodyKnot {
  double t = 0.0;  ///< s
  Vec2 p{0.0, 0.0};
  double heading =
      0.0;  ///< degrees counter-clockwise from +x, in (-180, 180]: the travel leaving the knot
  bool on_site = true;  ///< the body is on the site (a standing body stays a body)
};

/// A body's knots for equipment.csv: every knot of a fleet unit; a scripted
/// body's knots in the replay windows (generated from its cycle).
struct BodyKnots {
  std::string id;
  std::vector<BodyKnot> knots;
};

/// Fleet figures of one replication.
struct FleetRecord {
  std::string id;
  std::int64_t count = 0;
  std::int64_t cycles = 0;
  /// Busy unit-time / (count * `worked`), both up to the end of the run (the
  /// horizon when it cut the run); 0 (and the metric absent) when `worked` is 0.
  double utilization = 0.0;
  double worked = 0.0;          ///< s the fleet worked for activities (0: it never did)
  bool breaks_down = false;     ///< the fleet has `breakdowns` (the two figures below exist)
  std::int64_t breakdowns = 0;  ///< failures of its units
  double repair_time = 0.0;     ///< s its units stood in repair (up to the end of the run)
  /// Units still waiting at the end of the run for a lane route of site.roads
  /// that no layout opened (docs/scenario-format.md "Roads").
  std::int64_t lane_waiting = 0;
};

/// Failures of a scripted equipment body with `breakdowns`, in one replication.
struct EquipmentRecord {
  std::string id;
  std::int64_t breakdowns = 0;  ///< failures before the end of its motion
  double repair_time = 0.0;     ///< s it stood in repair (up to that end)
};

/// Resource figures of one replication, time-averaged over the time that ran:
/// [0, makespan], or [0, run.horizon] when the horizon cut the run.
struct ResourceRecord {
  std::string id;
  double utilization = 0.0;
  double mean_queue = 0.0;
  double mean_wait = 0.0;  ///< over granted requests (0, and the metric absent, with none)
  std::uint64_t grants = 0;
};

/// Everything one replication produced.
struct ReplicationResult {
  int replication = 0;
  std::uint64_t seed = 0;
  bool finished = true;  ///< false when the horizon cut the schedule short
  /// The last activity's finish; when the horizon cut the run (`finished`
  /// false) it is run.horizon, the end of the time that ran, not a finish time
  /// (the `makespan` metric is then absent).
  double makespan = 0.0;
  std::vector<ActivityRecord> activities;
  std::vector<LayoutEpoch> epochs;
  std::vector<FleetRecord> fleets;
  std::vector<EquipmentRecord> equipment;  ///< the equipment with `breakdowns`, in scenario order
  std::vector<ResourceRecord> resources;
  std::vector<TripRecord> trips;
  std::vector<ConflictRecord> conflicts;
  std::vector<StationRecord> stations;
  /// The stations' conflicts (kind `station` in conflicts.csv; `trip` = StationRecord::index).
  std::vector<ConflictRecord> station_conflicts;
  std::vector<engine::TraceRecord> trace;  ///< engine trace, when requested (written as events.csv)
  /// Every moving body of the replication (scripted equipment, then fleet
  /// units) with its motion over the trips' span; conflict `body` ids name these.
  std::vector<planning::MovingBody> bodies;
  /// Each trip's executed plan as timed knots, parallel to `trips` (empty when unreachable).
  std::vector<planning::Trajectory> trajectories;
  /// Every body's knots with headings (RunOptions::body_knots), in body order.
  std::vector<BodyKnots> body_knots;
  std::size_t roadmaps = 0;  ///< distinct layouts planned on
};

/// Mean and spread of one figure over the replications where it exists (a
/// cut replication has no makespan, an unfinished activity no finish).
/// Not engine::Summary (which it is computed from): it adds what the outputs
/// need and Summary has no notion of, n = 0 for a figure absent everywhere
/// and a CI that collapses to the mean for one value (Summary's half-width
/// is +inf below two values), stored as the interval's ends.
struct Stat {
  double mean = 0.0;
  double sd = 0.0;
  double lo = 0.0;  ///< 95% CI of the mean (= mean with one value)
  double hi = 0.0;
  std::size_t n = 1;  ///< replications where the figure exists; 0: none (mean etc. meaningless)
};

/// The summary of per-replication values where NaN marks "absent in that
/// replication": mean, sd and CI over the others, n their number.
Stat summarise_present(const std::vector<double>& values);

/// A whole run.
struct RunResult {
  std::string scenario;
  std::uint64_t seed = 0;
  std::vector<ReplicationResult> replications;  ///< empty when streamed (runner.h)
  int replication_count = 0;                    ///< replications run
  bool finished = true;  ///< every replication's schedule finished before the horizon
  /// Figures by dotted metric name (`makespan`, `trips.count`,
  /// `fleets.trucks.utilization`, `finished_fraction` (1 or 0 per
  /// replication), ...), summarised over the replications where they exist.
  std::map<std::string, Stat> metrics;
  /// Fleet id -> replications that ended with a unit of it waiting for a
  /// lane route of site.roads (none: no fleet was left waiting).
  std::map<std::string, int> lane_waiting;
};

/// "safe", "unavoidable", "unreachable".
std::string to_string(planning::PlanStatus status);

}  // namespace sitesim::activities
