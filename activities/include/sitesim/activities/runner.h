#pragma once
/// Runs a scenario end to end (docs/runner.md):
/// the discrete-event model of the schedule and fleets first, then every
/// worker trip planned against the equipment motion of its time window.

#include "sitesim/activities/results.h"
#include "sitesim/activities/scenario.h"

#include <cstdint>
#include <functional>
#include <optional>

namespace sitesim::activities {

struct RunOptions {
  std::optional<std::uint64_t> seed;  ///< overrides run.seed
  std::optional<int> replications;    ///< overrides run.replications (>= 1)
  /// Number of the first replication run: replications first, first + 1, ...
  /// (a shard of a sweep runs one replication k by itself; its streams are those of k).
  int first_replication = 0;
  int jobs = 1;        ///< worker threads (>= 1); output does not depend on it
  bool trace = false;  ///< keep the engine trace of each replication
  /// Called from the calling thread as work completes: (done, total) units:
  /// trips when all replications fit one batch, else replications.
  std::function<void(std::size_t, std::size_t)> progress;
  /// When set, only the replication with this index (0 = the first run)
  /// carries ReplicationResult::bodies (the report's replay); the others
  /// leave it empty (-1: none does). Unset: all carry them.
  std::optional<int> bodies_of;
  /// Seconds of body motion kept before and after each trip in
  /// ReplicationResult::bodies: scripted equipment is expanded only there.
  double replay_pad = 60.0;
  /// Fill ReplicationResult::body_knots (equipment.csv) in every replication:
  /// fleet units' knots, scripted bodies' knots in the windows of `replay_pad`.
  bool body_knots = false;
};

/// Receives each finished replication, in replication order, on the calling
/// thread; it may keep what it needs (the record is its own).
using ReplicationSink = std::function<void(ReplicationResult&&)>;

/// Runs every replication. Replication k uses seed `seed` and replication
/// number k for all its random streams, so variants of a scenario share
/// random numbers (common random numbers). Deterministic for a given
/// scenario and seed, whatever `jobs` is.
/// Holds every replication in RunResult::replications.
RunResult run_scenario(const Scenario& scenario, const RunOptions& options = {});

/// The same run, streamed: replications are scheduled and planned in bounded
/// batches (a few per job, fewer when they have many trips) and each is handed
/// to `sink` as soon as its batch is done. Only each metric's per-replication
/// values are kept, so memory follows one batch, not the replication count
/// (docs/runner.md gives the budget). The result's `replications` is empty.
RunResult run_scenario(const Scenario& scenario, const RunOptions& options,
                       const ReplicationSink& sink);

/// One trip of a run planned again by itself (`sitesim plan --trip N`): the
/// schedule of the replication is run as run_scenario runs it and the trip is
/// planned by the same planner, so its record is the trips.csv row.
struct TripReplay {
  std::size_t trips = 0;  ///< trips the replication lists
  bool found = false;     ///< the asked trip exists (then the fields below are set)
  TripRecord record;
  std::vector<ConflictRecord> conflicts;
  planning::Trajectory trajectory;           ///< the executed plan's knots
  std::vector<planning::MovingBody> bodies;  ///< every body over [depart, end of the trip + 60 s]
};

/// Trip number `trip` (trips.csv's `trip`) of replication `replication` of a
/// run with `seed`; with a non-empty `source` (`workers[0].trips[1]`), the
/// first trip of that template instead.
TripReplay replay_trip(const Scenario& scenario, std::uint64_t seed, int replication,
                       std::int64_t trip, const std::string& source = "");

/// The layout epochs of replication `replication` of a run with `seed`: the
/// schedule model alone, run as run_scenario runs it (the same streams), so
/// epoch N is epochs.csv's epoch N of that replication.
std::vector<LayoutEpoch> layout_epochs(const Scenario& scenario, std::uint64_t seed,
                                       int replication);

}  // namespace sitesim::activities
