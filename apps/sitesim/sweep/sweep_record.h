#pragma once
// One run of a sweep as a self-describing record: the figures of one
// replication of one variant, plus the sweep's fingerprint so that `merge`
// refuses shards of different sweeps, scenario versions or sitesim versions.

#include "scenario_hash.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace sitesim::cli {

/// What identifies a sweep: equal fingerprints <=> the runs can be merged.
struct SweepFingerprint {
  std::string scenario;  ///< the scenario file as given (informative, not compared)
  std::string name;      ///< the scenario's name, the chart's title (informative, not compared)
  std::string scenario_hash;      ///< "fnv1a64:<16 hex digits>" of the file's bytes
  std::vector<std::string> sets;  ///< the --set specs as given, in order
  int replications = 1;           ///< R
  std::uint64_t seed = 0;         ///< the --seed, or the base scenario's run.seed
  bool seed_given = false;        ///< whether --seed was given (a swept run.seed then is ignored)
  std::string version;            ///< sitesim version that ran it
  std::size_t runs = 0;           ///< variants * R
};

/// One (variant, replication) run and its per-replication figures.
struct RunRecord {
  SweepFingerprint fingerprint;
  std::size_t index = 0;  ///< stable run index, < fingerprint.runs
  std::size_t variant = 0;
  int replication = 0;
  std::uint64_t seed = 0;           ///< the seed the run used
  std::vector<std::string> values;  ///< the swept values, in axis order
  /// Dotted name (as in summary.json) -> value of this replication; NaN (JSON
  /// null in the file) when the figure does not exist in it (a cut run's makespan).
  std::map<std::string, double> metrics;
};

/// The record file format this sitesim writes and reads. Version 2 added the
/// checksum of a record's figures.
inline constexpr const char* kRecordFormat = "sitesim-sweep-run/2";

/// The checksum of a record's figures (run, variant, replication, seed,
/// values, metrics) as content_hash of their compact JSON: an edited or
/// damaged number is detected. It guards against accidents, not forgery.
std::string record_checksum(const RunRecord& record);

/// The record as JSON; doubles are written in shortest round-trip form, so
/// from_json(to_json(r)) == r exactly.
nlohmann::ordered_json to_json(const RunRecord& record);
/// Reads a record; throws std::runtime_error naming `origin` when a field is
/// missing or mistyped, a metric is not a finite number, or the checksum
/// does not match the figures.
RunRecord record_from_json(const nlohmann::json& j, const std::string& origin);

/// The swept keys of a fingerprint (each --set spec up to its '=').
std::vector<std::string> swept_keys(const SweepFingerprint& fingerprint);

/// File name of run i inside a sweep directory: `runs/run-000012.json`.
std::string run_file_name(std::size_t index);

/// Why two fingerprints cannot be merged, "" when they can. `a_from` and
/// `b_from` name where each came from (file paths) for the message.
std::string fingerprint_mismatch(const SweepFingerprint& a, const std::string& a_from,
                                 const SweepFingerprint& b, const std::string& b_from);

}  // namespace sitesim::cli
