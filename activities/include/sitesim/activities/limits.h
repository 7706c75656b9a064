#pragma once
/// Hard limits of the scenario format (docs/scenario-format.md, "Hard
/// limits"): figures beyond them are meaningless for a construction site or
/// would make memory and time grow without bound. The loader rejects a
/// scenario outside them with a located error; the CLI checks its options
/// against the same figures.

#include "sitesim/activities/scenario.h"

#include <cstdint>

namespace sitesim::activities::limits {

/// Most replications of one run (`run.replications`, `--replications`).
inline constexpr int kMaxReplications = 100000;
/// Fastest equipment, fleet unit or worker, in length units per second: 100
/// m/s is 360 km/h, 100 ft/s 110 km/h, both far above any site vehicle.
inline constexpr double kMaxSpeed = 100.0;
/// Shortest time one cycle of a `loop`/`back-and-forth` route may take (s),
/// so that a trip's window holds at most a few knots per second and route point.
inline constexpr double kMinCycleSeconds = 1.0;
/// Shortest non-zero leg of a repeating route, as a fraction of the site's
/// extent: the roadmap's resolution (its vertex snap tolerance).
inline constexpr double kMinLegFraction = 1e-6;
/// Default and largest `run.max_trips` (trips of one replication).
inline constexpr std::int64_t kDefaultMaxTrips = 1000000;
inline constexpr std::int64_t kMaxMaxTrips = 10000000;

/// Most fleet work cycles one replication may run (the sum of the activities'
/// `work.cycles`): every cycle adds engine events and trajectory knots that
/// the replication holds while its trips are planned.
inline constexpr std::int64_t kMaxWorkCycles = 1000000;

/// Most fleet breakdowns one replication may expect: the sum over
/// work-driven activities of cycles x the mean operating time of a cycle /
/// the mean of `breakdowns.every` (each failure adds events and knots).
inline constexpr double kMaxExpectedBreakdowns = 1000000.0;

/// The larger side of the site boundary's bounding box (length units, >= 0).
double site_extent(const Scenario& scenario);

/// An upper bound on the trips one replication lists: one per one-off trip,
/// and for a recurring one the departures from `start` while before `until`,
/// or the run's horizon when it has none (activity trips: offsets counted from
/// time 0, since an activity ends by the horizon). A double: absurd inputs give
/// counts beyond any integer type.
double trip_count_bound(const Scenario& scenario);

/// The same bound for one trip template (departures before `end` s counted from 0).
double trip_count_bound(const Trip& trip, double end);

}  // namespace sitesim::activities::limits
