#pragma once
// `expect.sweep` of `sitesim check`: the scenario swept over one key, then
// every trend evaluated on the sweep's table (docs/cli.md "Sweep expectations").

#include "check_eval.h"

#include "sitesim/activities/scenario.h"

#include <string>
#include <vector>

namespace sitesim::cli {

/// Most runs (variants x replications) one sweep expectation may ask for.
inline constexpr std::size_t kMaxCheckSweepRuns = 20000;

/// Runs the sweep of `sc.expect_sweep` (loaded from `file`) on one thread and
/// evaluates its trends. Throws std::runtime_error with a located message
/// (FILE:LINE:COL: error: expect.sweep.set: ...) when the sweep cannot be set up.
std::vector<CheckOutcome> check_sweep(const std::string& file, const activities::Scenario& sc);

}  // namespace sitesim::cli
