#pragma once
// Running the runs of a sweep: every variant loaded (and validated) up front,
// then (variant, replication) runs spread over threads. Run i is exactly
// replication k of its variant as `sitesim run` computes it (common random
// numbers: replication k uses (seed, k) for every stream in every variant).

#include "sweep_record.h"
#include "sweep_spec.h"

#include "sitesim/activities/scenario.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace sitesim::cli {

/// A sweep ready to run.
struct SweepSetup {
  std::string file;   ///< the scenario file
  std::string title;  ///< the base scenario's name
  SweepPlan plan;
  SweepFingerprint fingerprint;
  std::vector<activities::Scenario> variants;  ///< variant v = base + plan.overrides_of(v)
  std::optional<std::uint64_t> seed;           ///< --seed; otherwise each variant's run.seed
};

/// Loads the base scenario and every variant. Prints every diagnostic (once
/// each, even when all variants share it) and throws ExitWith{2} on any
/// error, such as a `--set` key that does not exist or a value of the wrong type.
SweepSetup prepare_sweep(const std::string& file, const std::vector<std::string>& specs,
                         std::optional<int> replications, std::optional<std::uint64_t> seed,
                         bool quiet);

/// Runs the given run indices on `jobs` threads (>= 1); the records come back
/// in the order of `indices` whatever `jobs` is. `done(record)` is called from
/// the worker thread as soon as a run has finished (to store it at once, so a
/// killed sweep keeps its finished runs); `progress(done, total)` is called
/// under a lock from the worker threads.
std::vector<RunRecord> run_records(const SweepSetup& setup, const std::vector<std::size_t>& indices,
                                   int jobs, const std::function<void(const RunRecord&)>& done,
                                   const std::function<void(std::size_t, std::size_t)>& progress);

/// The summary files write_sweep_outputs writes.
inline const std::vector<std::string> kSweepSummaryFiles{"sweep.csv", "intervals.csv", "sweep.svg",
                                                         "report.html"};

/// Writes sweep.csv and sweep.svg into `dir` from complete records (sorted by
/// run index, one fingerprint, non-empty) and returns the console table: the
/// one code path shared by `sweep` and `merge`, so both write the same bytes.
std::string write_sweep_outputs(const std::vector<RunRecord>& records, const std::string& dir);

}  // namespace sitesim::cli
