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
  int jobs = 1;                       ///< worker threads (>= 1); output does not depend on it
  bool trace = false;                 ///< keep the engine trace of each replication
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
RunResult run_scenario(const Scenario& scenario, const RunOptions& options, const ReplicationSink& sink);

}  // namespace sitesim::activities
