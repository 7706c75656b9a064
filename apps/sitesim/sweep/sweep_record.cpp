#include "sweep_record.h"

#include "sitesim/activities/limits.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace sitesim::cli {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "--set " : " --set ") + s;
  return out.empty() ? "(none)" : out;
}

// "seed 42 (--seed)" or "seed 42 (run.seed)": two sweeps may share the number
// and still differ in where it came from (a swept run.seed is ignored under --seed).
std::string seed_origin(const SweepFingerprint& f) {
  return "seed " + std::to_string(f.seed) +
         (f.seed_given ? " (--seed)" : " (run.seed of the scenario)");
}

template <class T>
T field(const json& j, const char* key, const std::string& origin) {
  if (!j.is_object() || !j.contains(key))
    throw std::runtime_error(origin + ": not a sweep run record (no '" + key + "')");
  try {
    return j.at(key).get<T>();
  } catch (const json::exception&) {
    throw std::runtime_error(origin + ": field '" + key + "' has the wrong type");
  }
}

ordered_json fingerprint_json(const SweepFingerprint& f) {
  return {{"scenario", f.scenario},
          {"name", f.name},
          {"scenario_hash", f.scenario_hash},
          {"sets", f.sets},
          {"replications", f.replications},
          {"seed", f.seed},
          {"seed_given", f.seed_given},
          {"version", f.version},
          {"runs", f.runs}};
}

SweepFingerprint fingerprint_from(const json& j, const std::string& origin) {
  SweepFingerprint f;
  f.scenario = field<std::string>(j, "scenario", origin);
  f.name = field<std::string>(j, "name", origin);
  f.scenario_hash = field<std::string>(j, "scenario_hash", origin);
  f.sets = field<std::vector<std::string>>(j, "sets", origin);
  f.replications = field<int>(j, "replications", origin);
  f.seed = field<std::uint64_t>(j, "seed", origin);
  f.seed_given = field<bool>(j, "seed_given", origin);
  f.version = field<std::string>(j, "version", origin);
  f.runs = field<std::size_t>(j, "runs", origin);
  // Not covered by the checksum (compared across records instead), so range
  // checked here: a run count or R of 0 must not reach the sweep's arithmetic.
  if (f.replications < 1 || f.replications > activities::limits::kMaxReplications)
    throw std::runtime_error(origin + ": field 'replications' is out of range (1 to " +
                             std::to_string(activities::limits::kMaxReplications) + ", got " +
                             std::to_string(f.replications) + ")");
  if (f.runs < 1) throw std::runtime_error(origin + ": field 'runs' is out of range (got 0)");
  return f;
}

// The figures a record's checksum covers: everything but the fingerprint
// (whose fields are compared across records and checked against the run index).
ordered_json figures_json(const RunRecord& r) {
  ordered_json metrics = ordered_json::object();
  // NaN (absent in this replication) is JSON null, so the checksum covers it too.
  for (const auto& [k, v] : r.metrics)
    metrics[k] = std::isnan(v) ? ordered_json(nullptr) : ordered_json(v);
  return {{"run", r.index}, {"variant", r.variant}, {"replication", r.replication},
          {"seed", r.seed}, {"values", r.values},   {"metrics", metrics}};
}

std::map<std::string, double> metrics_from(const json& j, const std::string& origin) {
  if (!j.is_object()) throw std::runtime_error(origin + ": field 'metrics' has the wrong type");
  std::map<std::string, double> out;
  for (const auto& [name, value] : j.items()) {
    if (value.is_null()) {  // the figure does not exist in this replication
      out[name] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    if (!value.is_number())
      throw std::runtime_error(origin + ": metric '" + name + "' is not a number (got " +
                               value.dump() + ")");
    const double v = value.get<double>();
    if (!std::isfinite(v))
      throw std::runtime_error(origin + ": metric '" + name + "' is not finite");
    out[name] = v;
  }
  return out;
}

}  // namespace

std::string record_checksum(const RunRecord& r) { return content_hash(figures_json(r).dump()); }

ordered_json to_json(const RunRecord& r) {
  ordered_json out{{"format", kRecordFormat}, {"fingerprint", fingerprint_json(r.fingerprint)}};
  const ordered_json figures = figures_json(r);
  for (const auto& [k, v] : figures.items()) out[k] = v;
  out["checksum"] = record_checksum(r);
  return out;
}

RunRecord record_from_json(const json& j, const std::string& origin) {
  if (const auto format = field<std::string>(j, "format", origin); format != kRecordFormat)
    throw std::runtime_error(origin + ": unknown record format '" + format +
                             "' (this sitesim reads " + kRecordFormat +
                             "; run the sweep again with this version)");
  RunRecord r;
  r.fingerprint = fingerprint_from(field<json>(j, "fingerprint", origin), origin);
  r.index = field<std::size_t>(j, "run", origin);
  r.variant = field<std::size_t>(j, "variant", origin);
  r.replication = field<int>(j, "replication", origin);
  r.seed = field<std::uint64_t>(j, "seed", origin);
  r.values = field<std::vector<std::string>>(j, "values", origin);
  r.metrics = metrics_from(field<json>(j, "metrics", origin), origin);
  if (field<std::string>(j, "checksum", origin) != record_checksum(r))
    throw std::runtime_error(
        origin +
        ": the record's figures do not match its checksum (the file was edited or "
        "damaged; run this run again with --shard or a fresh sweep)");
  return r;
}

std::vector<std::string> swept_keys(const SweepFingerprint& f) {
  std::vector<std::string> out;
  for (const auto& s : f.sets) out.push_back(s.substr(0, s.find('=')));
  return out;
}

std::string run_file_name(std::size_t index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "runs/run-%06zu.json", index);
  return buf;
}

std::string fingerprint_mismatch(const SweepFingerprint& a, const std::string& a_from,
                                 const SweepFingerprint& b, const std::string& b_from) {
  const std::string where = " (" + a_from + " vs " + b_from + ")";
  if (a.version != b.version)
    return "the runs were written by different sitesim versions: " + a.version + " vs " +
           b.version + where;
  if (a.scenario_hash != b.scenario_hash)
    return "the runs come from different versions of the scenario file (content " +
           a.scenario_hash + " vs " + b.scenario_hash + ")" + where;
  if (a.sets != b.sets)
    return "the runs belong to different sweeps: " + joined(a.sets) + " vs " + joined(b.sets) +
           where;
  if (a.replications != b.replications)
    return "the runs belong to different sweeps: --replications " + std::to_string(a.replications) +
           " vs " + std::to_string(b.replications) + where;
  if (a.seed != b.seed || a.seed_given != b.seed_given)
    return "the runs belong to different sweeps: " + seed_origin(a) + " vs " + seed_origin(b) +
           where;
  if (a.runs != b.runs)
    return "the runs disagree on the sweep's size: " + std::to_string(a.runs) + " vs " +
           std::to_string(b.runs) + where;
  return "";
}

}  // namespace sitesim::cli
