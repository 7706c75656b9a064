#include "run_outputs.h"

#include "cli_util.h"
#include "motion_rows.h"
#include "number_format.h"
#include "scenario_hash.h"

#include "sitesim/activities/version.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

namespace sitesim::cli {
namespace {

using activities::ReplicationResult;
using activities::RunResult;
using activities::Stat;
using nlohmann::ordered_json;

// Replications a result stands for: streamed results hold none of them.
std::size_t replication_count(const RunResult& r) {
  return std::max(r.replications.size(), static_cast<std::size_t>(std::max(0, r.replication_count)));
}

// summary.json's numbers: the output policy of number_format.h.
double tidy(double v) { return round_significant(v); }

// The figure's summary, or nullopt when it exists in no replication (a cut
// run's makespan, a never-started activity's start): written as null.
std::optional<Stat> present(const RunResult& r, const std::string& metric) {
  auto it = r.metrics.find(metric);
  if (it == r.metrics.end() || it->second.n == 0) return std::nullopt;
  return it->second;
}

ordered_json number_or_null(const std::optional<Stat>& s, double Stat::*field) {
  return s ? ordered_json(tidy((*s).*field)) : ordered_json(nullptr);
}

void put(ordered_json& obj, const std::string& key, const RunResult& r, const std::string& metric) {
  const auto s = present(r, metric);
  obj[key] = number_or_null(s, &Stat::mean);
  if (replication_count(r) > 1)
    obj[key + "_ci95"] = s ? ordered_json{tidy(s->lo), tidy(s->hi)} : ordered_json(nullptr);
}

ordered_json spread(const RunResult& r, const std::string& metric) {
  const auto s = present(r, metric);
  return {{"mean", number_or_null(s, &Stat::mean)},
          {"sd", number_or_null(s, &Stat::sd)},
          {"ci95", s ? ordered_json{tidy(s->lo), tidy(s->hi)} : ordered_json(nullptr)}};
}

// Cut replications among those run (finished_fraction is 1 or 0 per replication).
std::size_t cut_count(const RunResult& r) {
  const auto s = present(r, "finished_fraction");
  if (!s) return r.finished ? 0 : 1;
  return static_cast<std::size_t>(std::llround((1.0 - s->mean) * static_cast<double>(replication_count(r))));
}

constexpr const char* kActivitiesHeader = "replication,activity,start,finish,cycles,finished,down_time\n";
constexpr const char* kTripsHeader =
    "replication,trip,worker,source,activity,epoch,depart,status,reason,length,arrive,wait,naive_arrive,"
    "alternatives,naive_conflicts,residual_conflicts,exposure,min_clearance,shortest_length,shortest_arrive,detour\n";
constexpr const char* kConflictsHeader = "replication,trip,worker,body,kind,begin,end,min_separation,x,y,ttc,pet,part\n";
constexpr const char* kEpochsHeader = "replication,epoch,start,obstacles\n";
constexpr const char* kEventsHeader = "replication,time,priority,seq,label\n";

// A start or finish the horizon came before is an empty cell, not 0.
void activity_rows(const ReplicationResult& rep, std::string& out) {
  for (const auto& a : rep.activities)
    out += std::to_string(rep.replication) + "," + csv_cell(a.id) + "," + (a.started ? format_number(a.start) : "") +
           "," + (a.finished ? format_number(a.finish) : "") + "," + std::to_string(a.cycles) + "," +
           (a.finished ? "true" : "false") + "," + format_number(a.down_time) + "\n";
}

void trip_rows(const ReplicationResult& rep, std::string& out) {
  for (const auto& t : rep.trips) {
    out += std::to_string(rep.replication) + "," + std::to_string(t.index) + "," + csv_cell(t.worker) + "," +
           csv_cell(t.source) + "," + csv_cell(t.activity) + "," + std::to_string(t.epoch) + "," +
           format_number(t.depart) + "," + activities::to_string(t.status) + "," + csv_cell(t.reason) + "," +
           format_number(t.length) + "," + format_number(t.arrive) + "," + format_number(t.wait) + "," +
           format_number(t.naive_arrive) + "," + std::to_string(t.alternatives) + "," +
           std::to_string(t.naive_conflicts) + "," + std::to_string(t.residual_conflicts) + "," +
           format_number(t.exposure) + "," + format_number(t.min_clearance) + "," + format_number(t.shortest_length) +
           "," + format_optional(t.shortest_arrive) + "," + format_number(t.detour) + "\n";
  }
}

void conflict_rows(const ReplicationResult& rep, std::string& out) {
  for (const auto& c : rep.conflicts) {
    out += std::to_string(rep.replication) + "," + std::to_string(c.trip) + "," + csv_cell(c.worker) + "," +
           csv_cell(c.body) + "," + (c.residual ? "residual" : "naive") + "," + format_number(c.begin) + "," +
           format_number(c.end) + "," + format_number(c.min_separation) + "," + format_number(c.at.x()) + "," +
           format_number(c.at.y()) + "," + format_optional(c.ttc) + "," + format_optional(c.pet) + "," +
           std::string(planning::body_part_name(c.part)) + "\n";
  }
}

void epoch_rows(const activities::Scenario& sc, const ReplicationResult& rep, std::string& out) {
  for (std::size_t e = 0; e < rep.epochs.size(); ++e) {
    std::string ids;
    for (int i : rep.epochs[e].present) ids += (ids.empty() ? "" : ";") + sc.site.obstacles[static_cast<std::size_t>(i)].id;
    out += std::to_string(rep.replication) + "," + std::to_string(e) + "," + format_number(rep.epochs[e].start) + "," +
           csv_cell(ids) + "\n";
  }
}

void event_rows(const ReplicationResult& rep, std::string& out) {
  std::istringstream in(rep.trace_csv);
  std::string line;
  std::getline(in, line);  // the engine's own header
  // The engine writes time,priority,seq,label raw; the label holds ids (quotes,
  // a leading '+'), so it goes through the same cell rule as every text cell.
  while (std::getline(in, line)) {
    std::size_t cut = 0;  // just after the third comma: where the label starts
    for (int field = 0; field < 3 && cut < line.size(); ++field) {
      const std::size_t comma = line.find(',', cut);
      cut = comma == std::string::npos ? line.size() : comma + 1;
    }
    out += std::to_string(rep.replication) + "," + line.substr(0, cut) + csv_cell(line.substr(cut)) + "\n";
  }
}

}  // namespace

ordered_json summary_json(const activities::Scenario& sc, const RunResult& r) {
  ordered_json j;
  j["scenario"] = r.scenario;
  j["scenario_hash"] = scenario_hash(sc);  // what was run: the file and its drawing
  j["sitesim_version"] = activities::version();
  j["seed"] = r.seed;
  j["replications"] = replication_count(r);
  bool finished = r.finished;
  for (const auto& rep : r.replications) finished = finished && rep.finished;
  j["finished"] = finished;
  if (const auto f = present(r, "finished_fraction")) j["finished_fraction"] = tidy(f->mean);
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
    if (f.breakdowns)
      for (const char* k : {"breakdowns", "repair_time"}) put(o, k, r, "fleets." + f.id + "." + k);
    fleets[f.id] = o;
  }
  j["fleets"] = fleets;
  // Only equipment with breakdowns has figures; the key is absent without any.
  ordered_json equipment = ordered_json::object();
  for (const auto& e : sc.equipment) {
    if (!e.breakdowns) continue;
    ordered_json o;
    for (const char* k : {"breakdowns", "repair_time"}) put(o, k, r, "equipment." + e.id + "." + k);
    equipment[e.id] = o;
  }
  if (!equipment.empty()) j["equipment"] = equipment;
  ordered_json res = ordered_json::object();
  for (const auto& x : sc.resources) {
    ordered_json o;
    for (const char* k : {"utilization", "mean_queue", "mean_wait"}) put(o, k, r, "resources." + x.id + "." + k);
    res[x.id] = o;
  }
  j["resources"] = res;
  ordered_json trips;
  for (const char* k : {"count", "unreachable", "past_horizon", "mean_wait", "total_wait"}) put(trips, k, r, std::string("trips.") + k);
  j["trips"] = trips;
  ordered_json conflicts;
  for (const char* k : {"naive", "residual", "exposure"}) put(conflicts, k, r, std::string("conflicts.") + k);
  j["conflicts"] = conflicts;
  ordered_json workers = ordered_json::object();
  for (const auto& w : sc.workers) {
    ordered_json o;
    for (const char* k : {"trips", "unreachable", "unavoidable", "mean_wait", "total_wait", "conflicts", "exposure",
                          "min_separation"})
      put(o, k, r, "workers." + w.id + "." + k);
    workers[w.id] = o;
  }
  j["workers"] = workers;
  return j;
}

RunOutputStream::RunOutputStream(const activities::Scenario& scenario, std::string dir, bool trace)
    : scenario_(scenario), dir_(std::move(dir)) {
  files_.emplace_back(dir_ + "/activities.csv", kActivitiesHeader);
  files_.emplace_back(dir_ + "/trips.csv", kTripsHeader);
  files_.emplace_back(dir_ + "/conflicts.csv", kConflictsHeader);
  files_.emplace_back(dir_ + "/epochs.csv", kEpochsHeader);
  if (trace) files_.emplace_back(dir_ + "/events.csv", kEventsHeader);
  files_.emplace_back(dir_ + "/trajectories.csv", kTrajectoriesHeader);
  files_.emplace_back(dir_ + "/equipment.csv", kEquipmentHeader);
}

void RunOutputStream::add(const ReplicationResult& rep) {
  std::string rows;
  activity_rows(rep, rows);
  files_[0].write(rows);
  rows.clear();
  trip_rows(rep, rows);
  files_[1].write(rows);
  rows.clear();
  conflict_rows(rep, rows);
  files_[2].write(rows);
  rows.clear();
  epoch_rows(scenario_, rep, rows);
  files_[3].write(rows);
  if (files_.size() > 6) {
    rows.clear();
    event_rows(rep, rows);
    files_[4].write(rows);
  }
  trajectory_rows(rep, files_[files_.size() - 2]);
  equipment_rows(rep, files_[files_.size() - 1]);
}

void RunOutputStream::finish(const RunResult& result) {
  write_file_atomic(dir_ + "/summary.json", summary_json(scenario_, result).dump(2) + "\n");
  for (auto& f : files_) f.commit();
}

std::string summary_table(const RunResult& r) {
  std::ostringstream out;
  const bool many = replication_count(r) > 1;
  const bool cut = cut_count(r) > 0;
  out << std::left << std::setw(28) << "metric" << std::right << std::setw(14) << "mean";
  if (many) out << std::setw(28) << "95% CI";
  out << "\n";
  for (const char* key : {"makespan", "finished_fraction", "trips.count", "trips.unreachable", "trips.mean_wait",
                          "trips.total_wait", "conflicts.naive", "conflicts.residual", "conflicts.exposure"}) {
    auto it = r.metrics.find(key);
    if (it == r.metrics.end() || (!cut && std::string(key) == "finished_fraction")) continue;
    // A cut run's makespan is over the finished replications ("-": none finished).
    const std::string name = cut && std::string(key) == "makespan" ? "makespan (finished only)" : key;
    out << std::left << std::setw(28) << name << std::right << std::setw(14);
    if (it->second.n == 0) {
      out << "-\n";
      continue;
    }
    out << format_significant(it->second.mean, 6);
    if (many)
      out << std::setw(28)
          << "[" + format_significant(it->second.lo, 6) + ", " + format_significant(it->second.hi, 6) + "]";
    out << "\n";
  }
  return out.str();
}

std::string horizon_cut_warning(const activities::Scenario& sc, const RunResult& r) {
  const std::size_t cut = cut_count(r), n = replication_count(r);
  if (cut == 0) return "";
  std::ostringstream out;
  out << "warning: run.horizon (" << format_significant(sc.run.horizon, 6) << " s) cut the schedule short in " << cut
      << " of " << n << " replication(s): unfinished activities have no finish (summary.json null, activities.csv "
      << "empty cell), the makespan is over the finished replications only (null when none finished), fleet and "
         "resource figures cover the time up to the horizon; raise run.horizon to see the whole schedule\n";
  return out.str();
}

std::string past_horizon_warning(const activities::Scenario& sc, const RunResult& r) {
  auto it = r.metrics.find("trips.past_horizon");
  if (it == r.metrics.end() || it->second.mean <= 0.0) return "";
  std::ostringstream out;
  out << "warning: " << format_significant(it->second.mean * static_cast<double>(replication_count(r)), 6)
      << " trip(s) end after the run's horizon (" << format_significant(sc.run.horizon, 6)
      << " s); motion past it is not known, so conflicts there are not counted (trips.csv reason past_horizon, "
         "summary.json trips.past_horizon): raise run.horizon to cover them\n";
  return out.str();
}

}  // namespace sitesim::cli
