#pragma once
// The scenario's content hash in summary.json and sweep records (docs/cli.md).

#include "sitesim/activities/scenario.h"

#include <string>

namespace sitesim::cli {

/// content_hash (FNV-1a 64, "fnv1a64:<16 hex digits>") of the scenario file's
/// bytes followed by the bytes of each file it reads (Scenario::inputs: the
/// site.dxf drawing), in that order. `--set` values are not part of it. A
/// scenario of one file hashes as that file alone.
std::string scenario_hash(const activities::Scenario& scenario);

}  // namespace sitesim::cli
