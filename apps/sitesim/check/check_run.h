#pragma once
// `sitesim check`: every scenario of a suite run with its own settings and
// its `expect:` block evaluated against its summary.json.

#include "check_eval.h"

#include <functional>
#include <string>
#include <vector>

namespace sitesim::cli {

/// What checking one scenario file gave.
struct ScenarioCheck {
  std::string file;
  std::string name;                    ///< the scenario's name ("" when it did not load)
  bool loaded = false;                 ///< false: bad input, see `diagnostics`
  std::string diagnostics;             ///< the loader's errors, one a line
  std::vector<CheckOutcome> outcomes;  ///< one per expectation, in file order
  double seconds = 0.0;                ///< wall time of the run (not written to files)
  /// Whether any expectation failed.
  bool failed() const;
};

/// The scenario files named by `paths`: files as given, directories searched
/// recursively for *.yaml / *.yml (sorted). Throws UsageError for a path that
/// does not exist or a directory without scenarios.
std::vector<std::string> collect_scenarios(const std::vector<std::string>& paths);

/// Loads, runs (run.seed, run.replications) and checks every file, `jobs`
/// files at a time; results in the order of `files`.
std::vector<ScenarioCheck> check_all(const std::vector<std::string>& files, int jobs,
                                     const std::function<void(std::size_t, std::size_t)>& progress);

/// The table printed on stdout: scenario, metric, expected, got, result.
std::string check_table(const std::vector<ScenarioCheck>& checks);

}  // namespace sitesim::cli
