#pragma once
// sweep.svg: the fleet-size trade-off (docs/sweeps.md):
// makespan against exposure and against worker waiting, one point per
// variant with 95% CI bars in both directions.

#include "sweep_table.h"

#include <string>

namespace sitesim::cli {

/// A self-contained SVG document with two panels (x: makespan in s; y:
/// conflicts.exposure in s, and trips.mean_wait in s); each point is labelled
/// with its variant's swept values and the points are joined in variant order.
std::string sweep_svg(const SweepTable& table, const std::string& title);

}  // namespace sitesim::cli
