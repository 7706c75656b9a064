#pragma once
// Judging a trend of a sweep expectation on a sweep's table: strictly
// monotone steps or a least Spearman rank correlation (docs/cli.md).

#include "check_eval.h"
#include "sweep_table.h"

#include "sitesim/activities/scenario.h"

#include <vector>

namespace sitesim::cli {

/// Spearman rank correlation (ties get their mean rank); 0 when either
/// sequence is constant or they hold fewer than two pairs.
double spearman(const std::vector<double>& x, const std::vector<double>& y);

/// Evaluates one trend on a one-key sweep's table (variants whose swept value
/// is a number inside `over`; at least two are needed). `got` is the rank
/// correlation of the metric's means with the swept values.
CheckOutcome evaluate_trend(const activities::SweepTrend& trend, const SweepTable& table);

}  // namespace sitesim::cli
