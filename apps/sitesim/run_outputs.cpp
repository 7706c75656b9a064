#include "run_outputs.h"

#include "cli_util.h"
#include "number_format.h"

#include <iomanip>
#include <sstream>

namespace sitesim::cli {
namespace {

using activities::RunResult;
using activities::Stat;
using nlohmann::ordered_json;

// Rounds to 12 significant digits so that JSON numbers stay short and stable.
double tidy(double v) {
  std::ostringstream o;
  o << std::setprecision(12) << v;
  return v == 0.0 ? 0.0 : std::stod(o.str());
}

void put(ordered_json& obj, const std::string& key, const RunResult& r, const std::string& metric) {
  auto it = r.metrics.find(metric);
  const Stat s = it == r.metrics.end() ? Stat{} : it->second;
  obj[key] = tidy(s.mean);
  if (r.replications.size() > 1) obj[key + "_ci95"] = {tidy(s.lo), tidy(s.hi)};
}

ordered_json spread(const RunResult& r, const std::string& metric) {
  auto it = r.metrics.find(metric);
  const Stat s = it == r.metrics.end() ? Stat{} : it->second;
  return {{"mean", tidy(s.mean)}, {"sd", tidy(s.sd)}, {"ci95", {tidy(s.lo), tidy(s.hi)}}};
}

std::string activities_csv(const RunResult& r) {
  std::string out = "replication,activity,start,finish,cycles,finished\n";
  for (const auto& rep : r.replications)
    for (const auto& a : rep.activities)
      out += std::to_string(rep.replication) + "," + csv_cell(a.id) + "," + format_number(a.start) + "," +
             format_number(a.finish) + "," + std::to_string(a.cycles) + "," + (a.finished ? "true" : "false") + "\n";
  return out;
}

std::string trips_csv(const RunResult& r) {
  std::string out =
      "replication,trip,worker,source,activity,epoch,depart,status,reason,length,arrive,wait,naive_arrive,"
      "alternatives,naive_conflicts,residual_conflicts,exposure,min_clearance\n";
  for (const auto& rep : r.replications) {
    for (const auto& t : rep.trips) {
      out += std::to_string(rep.replication) + "," + std::to_string(t.index) + "," + csv_cell(t.worker) + "," +
             csv_cell(t.source) + "," + csv_cell(t.activity) + "," + std::to_string(t.epoch) + "," +
             format_number(t.depart) + "," + activities::to_string(t.status) + "," + csv_cell(t.reason) + "," +
             format_number(t.length) + "," + format_number(t.arrive) + "," + format_number(t.wait) + "," +
             format_number(t.naive_arrive) + "," + std::to_string(t.alternatives) + "," +
             std::to_string(t.naive_conflicts) + "," + std::to_string(t.residual_conflicts) + "," +
             format_number(t.exposure) + "," + format_number(t.min_clearance) + "\n";
    }
  }
  return out;
}

std::string conflicts_csv(const RunResult& r) {
  std::string out = "replication,trip,worker,body,kind,begin,end,min_separation,x,y,ttc,pet\n";
  for (const auto& rep : r.replications) {
    for (const auto& c : rep.conflicts) {
      out += std::to_string(rep.replication) + "," + std::to_string(c.trip) + "," + csv_cell(c.worker) + "," +
             csv_cell(c.body) + "," + (c.residual ? "residual" : "naive") + "," + format_number(c.begin) + "," +
             format_number(c.end) + "," + format_number(c.min_separation) + "," + format_number(c.at.x()) + "," +
             format_number(c.at.y()) + "," + format_optional(c.ttc) + "," + format_optional(c.pet) + "\n";
    }
  }
  return out;
}

std::string epochs_csv(const activities::Scenario& sc, const RunResult& r) {
  std::string out = "replication,epoch,start,obstacles\n";
  for (const auto& rep : r.replications) {
    for (std::size_t e = 0; e < rep.epochs.size(); ++e) {
      std::string ids;
      for (int i : rep.epochs[e].present) ids += (ids.empty() ? "" : ";") + sc.site.obstacles[static_cast<std::size_t>(i)].id;
      out += std::to_string(rep.replication) + "," + std::to_string(e) + "," + format_number(rep.epochs[e].start) +
             "," + csv_cell(ids) + "\n";
    }
  }
  return out;
}

std::string events_csv(const RunResult& r) {
  std::string out = "replication,time,priority,seq,label\n";
  for (const auto& rep : r.replications) {
    std::istringstream in(rep.trace_csv);
    std::string line;
    std::getline(in, line);  // the engine's own header
    while (std::getline(in, line)) out += std::to_string(rep.replication) + "," + line + "\n";
  }
  return out;
}

}  // namespace

ordered_json summary_json(const activities::Scenario& sc, const RunResult& r) {
  ordered_json j;
  j["scenario"] = r.scenario;
  j["seed"] = r.seed;
  j["replications"] = r.replications.size();
  bool finished = true;
  for (const auto& rep : r.replications) finished = finished && rep.finished;
  j["finished"] = finished;
  j["makespan"] = spread(r, "makespan");
  ordered_json acts = ordered_json::object();
  for (const auto& a : sc.activities) {
    ordered_json o;
    put(o, "start", r, "activities." + a.id + ".start");
    put(o, "finish", r, "activities." + a.id + ".finish");
    acts[a.id] = o;
  }
  j["activities"] = acts;
  ordered_json fleets = ordered_json::object();
  for (const auto& f : sc.fleets) {
    ordered_json o;
    for (const char* k : {"count", "cycles", "utilization"}) put(o, k, r, "fleets." + f.id + "." + k);
    fleets[f.id] = o;
  }
  j["fleets"] = fleets;
  ordered_json res = ordered_json::object();
  for (const auto& x : sc.resources) {
    ordered_json o;
    for (const char* k : {"utilization", "mean_queue", "mean_wait"}) put(o, k, r, "resources." + x.id + "." + k);
    res[x.id] = o;
  }
  j["resources"] = res;
  ordered_json trips;
  for (const char* k : {"count", "unreachable", "mean_wait", "total_wait"}) put(trips, k, r, std::string("trips.") + k);
  j["trips"] = trips;
  ordered_json conflicts;
  for (const char* k : {"naive", "residual", "exposure"}) put(conflicts, k, r, std::string("conflicts.") + k);
  j["conflicts"] = conflicts;
  return j;
}

void write_run_outputs(const activities::Scenario& sc, const RunResult& r, const std::string& dir, bool trace) {
  write_file_atomic(dir + "/summary.json", summary_json(sc, r).dump(2) + "\n");
  write_file_atomic(dir + "/activities.csv", activities_csv(r));
  write_file_atomic(dir + "/trips.csv", trips_csv(r));
  write_file_atomic(dir + "/conflicts.csv", conflicts_csv(r));
  write_file_atomic(dir + "/epochs.csv", epochs_csv(sc, r));
  if (trace) write_file_atomic(dir + "/events.csv", events_csv(r));
}

std::string summary_table(const RunResult& r) {
  std::ostringstream out;
  const bool many = r.replications.size() > 1;
  out << std::left << std::setw(28) << "metric" << std::right << std::setw(14) << "mean";
  if (many) out << std::setw(28) << "95% CI";
  out << "\n";
  for (const char* key : {"makespan", "trips.count", "trips.unreachable", "trips.mean_wait", "trips.total_wait",
                          "conflicts.naive", "conflicts.residual", "conflicts.exposure"}) {
    auto it = r.metrics.find(key);
    if (it == r.metrics.end()) continue;
    out << std::left << std::setw(28) << key << std::right << std::setw(14) << std::setprecision(6) << it->second.mean;
    if (many) {
      std::ostringstream ci;
      ci << std::setprecision(6) << "[" << it->second.lo << ", " << it->second.hi << "]";
      out << std::setw(28) << ci.str();
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace sitesim::cli
