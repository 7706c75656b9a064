#pragma once
// The scenario's content hash in summary.json and sweep records (docs/cli.md).

#include "sitesim/activities/scenario.h"

#include <string>

namespace sitesim::cli {

/// The FNV-1a 64-bit hash of `bytes` as "fnv1a64:<hex>"; a stable content
/// fingerprint (not a security hash: it only tells versions of a file apart).
std::string content_hash(const std::string& bytes);

/// content_hash (FNV-1a 64, "fnv1a64:<16 hex digits>") of the scenario file's
/// bytes followed by the bytes of each file it reads (Scenario::inputs: the
/// site.dxf drawing), in that order. `--set` values are not part of it. A
/// scenario of one file hashes as that file alone.
std::string scenario_hash(const activities::Scenario& scenario);

}  // namespace sitesim::cli
