#pragma once
// Collecting the per-run records of a sweep from shard directories and
// checking that they form exactly one complete sweep.

#include "sweep_record.h"

#include <string>
#include <vector>

namespace sitesim::cli {

/// Reads `runs/run-*.json` under each directory (or `run-*.json` in the
/// directory itself) and returns one record per run index, sorted. Throws
/// std::runtime_error, with a message that names the files, when a file is
/// not a run record, the records disagree on their fingerprint (different
/// sweeps, scenario versions or sitesim versions), one run index has two
/// different records, or runs are missing.
std::vector<RunRecord> collect_runs(const std::vector<std::string>& dirs);

/// Parses one record from JSON text (the form written to run files).
RunRecord parse_record(const std::string& text, const std::string& origin);

/// The text of the record file `path`, after the checks merge makes: a
/// regular file (a FIFO would block) of at most 16 MiB. Throws std::runtime_error naming the file.
std::string read_record_text(const std::string& path);

}  // namespace sitesim::cli
