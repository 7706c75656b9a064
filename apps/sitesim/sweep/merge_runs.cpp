#include "merge_runs.h"

#include "atomic_file.h"
#include "cli_util.h"
#include "file_kind.h"
#include "sweep_spec.h"

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace sitesim::cli {
namespace fs = std::filesystem;
namespace {

std::vector<fs::path> run_files(const std::string& dir) {
  fs::path root(dir);
  if (!fs::is_directory(root)) throw std::runtime_error(dir + ": not a directory");
  if (fs::is_directory(root / "runs")) root /= "runs";
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(root)) {
    const std::string name = e.path().filename().string();
    // A record that is a FIFO, a device or a dangling link is listed too, so
    // that it is reported (read_record_text), not skipped as a missing run.
    if (name.rfind("run-", 0) != 0 || e.path().extension() != ".json") continue;
    out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());  // directory order is not portable
  if (out.empty()) throw std::runtime_error(dir + ": no run files (run-*.json) found");
  return out;
}

std::string missing_list(const std::vector<bool>& have) {
  std::string out;
  std::size_t n = 0;
  for (std::size_t i = 0; i < have.size(); ++i) {
    if (have[i]) continue;
    if (n++ < 10) out += (out.empty() ? "" : ", ") + std::to_string(i);
  }
  if (n > 10) out += ", ... (" + std::to_string(n) + " in all)";
  return out;
}

// nlohmann's what() starts with "[json.exception.parse_error.101] "; the
// user needs only the reason after it.
std::string json_reason(const nlohmann::json::exception& e) {
  const std::string what = e.what();
  const auto close = what.find("] ");
  return close == std::string::npos ? what : what.substr(close + 2);
}

// Every run of one sweep reports the same metrics (they are named after the
// scenario's ids, which --set cannot change); a record with one missing or
// added would shrink or skew that metric's replications silently.
void check_same_metrics(const RunRecord& r, const std::string& origin, const RunRecord& first,
                        const std::string& first_origin) {
  if (r.metrics.size() == first.metrics.size() &&
      std::equal(r.metrics.begin(), r.metrics.end(), first.metrics.begin(),
                 [](const auto& a, const auto& b) { return a.first == b.first; }))
    return;
  std::string missing, extra;
  for (const auto& [k, v] : first.metrics)
    if (!r.metrics.count(k)) missing += (missing.empty() ? "'" : ", '") + k + "'";
  for (const auto& [k, v] : r.metrics)
    if (!first.metrics.count(k)) extra += (extra.empty() ? "'" : ", '") + k + "'";
  throw std::runtime_error("cannot merge: " + origin + " does not report the metrics of " +
                           first_origin + " (" + (missing.empty() ? "" : "missing " + missing) +
                           (missing.empty() || extra.empty() ? "" : "; ") +
                           (extra.empty() ? "" : "extra " + extra) + ")");
}

// The sweep the fingerprint describes: its size and every variant's values
// follow from the --set specs and R, so a record cannot claim another size
// (a tampered "runs" of 4e11 would otherwise size the missing-run list).
SweepPlan plan_of(const SweepFingerprint& f, const std::string& origin) {
  try {
    SweepPlan plan = make_plan(f.sets, f.replications);
    if (plan.runs() != f.runs)
      throw std::runtime_error(
          origin + ": the record says the sweep has " + std::to_string(f.runs) +
          " runs, but its --set specs and replications make " + std::to_string(plan.runs()));
    return plan;
  } catch (const UsageError& e) {
    throw std::runtime_error(origin + ": the record's sweep cannot be read (" +
                             std::string(e.what()) + ")");
  }
}

// The record must agree with its own index (a hand-edited or foreign file otherwise).
void check_consistent(const RunRecord& r, const std::string& origin) {
  const auto reps = static_cast<std::size_t>(std::max(1, r.fingerprint.replications));
  if (r.index >= r.fingerprint.runs || r.variant != r.index / reps ||
      r.replication != static_cast<int>(r.index % reps) ||
      r.values.size() != r.fingerprint.sets.size())
    throw std::runtime_error(origin + ": run " + std::to_string(r.index) +
                             " does not fit its sweep (" + std::to_string(r.fingerprint.runs) +
                             " runs, " + std::to_string(reps) + " replications)");
}

}  // namespace

RunRecord parse_record(const std::string& text, const std::string& origin) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // Also out_of_range (a number such as 1e400 that no double holds).
    throw std::runtime_error(origin + ": not a valid run record (" + json_reason(e) + ")");
  }
  RunRecord r = record_from_json(j, origin);
  check_consistent(r, origin);
  return r;
}

std::string read_record_text(const std::string& path) {
  if (const std::string kind = special_file_kind(path); !kind.empty())
    throw std::runtime_error(path + ": a run record must be a regular file, not " + kind);
  // A record is a few KiB; a huge file in runs/ is not one, and is not read.
  constexpr std::uintmax_t kMaxRecordBytes = 16u << 20;
  std::error_code ec;
  if (const auto size = fs::file_size(path, ec); !ec && size > kMaxRecordBytes)
    throw std::runtime_error(path + ": too large for a run record (" + std::to_string(size) +
                             " bytes; the limit is 16 MiB)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read (" + os_reason(errno) + ")");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<RunRecord> collect_runs(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw std::runtime_error("no shard directory given");
  std::map<std::size_t, std::pair<RunRecord, std::string>> by_index;
  std::string first_origin;
  RunRecord first_record;
  SweepFingerprint first;
  SweepPlan plan;
  for (const auto& dir : dirs) {
    for (const fs::path& p : run_files(dir)) {
      const std::string origin = p.string();
      RunRecord r = parse_record(read_record_text(origin), origin);
      if (first_origin.empty()) {
        first_origin = origin;
        first_record = r;
        first = r.fingerprint;
        plan = plan_of(first, origin);
      } else if (auto why = fingerprint_mismatch(first, first_origin, r.fingerprint, origin);
                 !why.empty()) {
        throw std::runtime_error("cannot merge: " + why);
      }
      check_same_metrics(r, origin, first_record, first_origin);
      if (r.values != plan.values_of(r.variant))
        throw std::runtime_error("cannot merge: " + origin + ": run " + std::to_string(r.index) +
                                 " names swept values that are not those of its variant " +
                                 std::to_string(r.variant));
      auto [it, fresh] = by_index.try_emplace(r.index, r, origin);
      if (!fresh && to_json(it->second.first).dump() != to_json(r).dump())
        throw std::runtime_error("cannot merge: run " + std::to_string(r.index) +
                                 " has different results in " + it->second.second + " and " +
                                 origin);
    }
  }
  std::vector<bool> have(first.runs, false);
  for (const auto& [i, rec] : by_index) have[i] = true;
  if (by_index.size() != first.runs)
    throw std::runtime_error("cannot merge: " + std::to_string(first.runs - by_index.size()) +
                             " of " + std::to_string(first.runs) + " runs are missing (run " +
                             missing_list(have) + "); merge the directories of all shards");
  std::vector<RunRecord> out;
  for (auto& [i, rec] : by_index) out.push_back(std::move(rec.first));
  return out;
}

}  // namespace sitesim::cli
