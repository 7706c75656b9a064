#pragma once
/// Runs a scenario end to end (ARCHITECTURE.md "Data flow of sitesim run"):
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
  /// Called from the calling thread as work completes: (done, total) units.
  std::function<void(std::size_t, std::size_t)> progress;
};

/// Runs every replication. Replication k uses seed `seed` and replication
/// number k for all its random streams, so variants of a scenario share
/// random numbers (common random numbers). Deterministic for a given
/// scenario and seed, whatever `jobs` is.
RunResult run_scenario(const Scenario& scenario, const RunOptions& options = {});

}  // namespace sitesim::activities
