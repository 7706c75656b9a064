#pragma once
// `sweep --resume`: which runs of a sweep (or of one shard) already have a
// complete record in DIR/runs/, so that only the others are run again.

#include "sweep_record.h"

#include <cstddef>
#include <string>
#include <vector>

namespace sitesim::cli {

/// What a resumed sweep finds in its directory.
struct ResumeState {
  std::vector<std::size_t> todo;  ///< the wanted runs without a complete record, in order
  std::vector<std::string>
      texts;  ///< the file text of each complete record found (to carry into a new set)
  std::vector<RunRecord> kept;  ///< those records, in run order
};

/// Looks for `DIR/runs/run-NNNNNN.json` of every index in `wanted`. A record
/// is complete when it reads as merge reads it and its fingerprint is
/// `fingerprint`'s. A record of another sweep (another scenario version,
/// --set, R, seed or sitesim version) throws std::runtime_error: DIR belongs
/// to another sweep. A damaged record (or one that is not a regular file)
/// counts as missing, named on stderr, and is run again.
ResumeState find_complete_records(const std::string& dir, const SweepFingerprint& fingerprint,
                                  const std::vector<std::size_t>& wanted);

}  // namespace sitesim::cli
