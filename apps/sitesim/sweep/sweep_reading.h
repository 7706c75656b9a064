#pragma once
// The one-line reading of a sweep's trade-off, computed from its table (the
// first line of the sweep's report.html and sweep.svg): how much shorter the
// job gets from the first to the last variant and how the safety figures
// change with it.

#include "sweep_table.h"

#include <string>

namespace sitesim::cli {

/// "From 1 to 8 trucks the job is 81% shorter (4.8 h to 0.9 h), while exposure
/// in conflict rises 5.1-fold (7.4 s to 37.7 s), ...". Empty when the sweep
/// has not exactly one swept key or fewer than two variants with a makespan.
std::string sweep_reading(const SweepTable& table);

/// How the chart's bars were computed (one sentence, for the chart's page).
std::string interval_legend();

}  // namespace sitesim::cli
