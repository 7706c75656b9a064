#include "run_outputs.h"

#include "cli_util.h"
#include "csv_table.h"
#include "json_clock.h"
#include "motion_rows.h"
#include "number_format.h"
#include "record_cells.h"
#include "scenario_hash.h"

#include "sitesim/activities/metric_catalogue.h"
#include "sitesim/activities/version.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>

namespace sitesim::cli {
namespace {

using activities::ReplicationResult;
using activities::RunResult;
using activities::Stat;
using nlohmann::ordered_json;

// Replications a result stands for: streamed results hold none of them.
std::size_t replication_count(const RunResult& r) {
  return std::max(r.replications.size(),
                  static_cast<std::size_t>(std::max(0, r.replication_count)));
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

// One figure under `key`, in the catalogue's summary form (metric_catalogue.h).
void put(ordered_json& obj, const std::string& key, const RunResult& r, const std::string& metric,
         activities::SummaryForm form) {
  const auto s = present(r, metric);
  switch (form) {
    case activities::SummaryForm::mean_only:
      if (s) obj[key] = tidy(s->mean);
      return;
    case activities::SummaryForm::spread:
      obj[key] = {{"mean", number_or_null(s, &Stat::mean)},
                  {"sd", number_or_null(s, &Stat::sd)},
                  {"ci95", s ? ordered_json{tidy(s->lo), tidy(s->hi)} : ordered_json(nullptr)}};
      return;
    case activities::SummaryForm::mean_ci:
      obj[key] = number_or_null(s, &Stat::mean);
      if (replication_count(r) > 1)
        obj[key + "_ci95"] = s ? ordered_json{tidy(s->lo), tidy(s->hi)} : ordered_json(nullptr);
      return;
  }
}

// The console summary's figures: the catalogue's headline ones, in headline order.
std::vector<std::string> headline_metrics() {
  std::vector<std::pair<int, std::string>> ranked;
  for (const activities::MetricGroup& g : activities::metric_groups())
    for (const activities::MetricDef& m : g.figures)
      if (m.headline > 0) ranked.emplace_back(m.headline, activities::metric_name(g, "", m));
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::string> out;
  for (auto& [rank, name] : ranked) out.push_back(std::move(name));
  return out;
}

// Cut replications among those run (finished_fraction is 1 or 0 per replication).
std::size_t cut_count(const RunResult& r) {
  const auto s = present(r, "finished_fraction");
  if (!s) return r.finished ? 0 : 1;
  return static_cast<std::size_t>(
      std::llround((1.0 - s->mean) * static_cast<double>(replication_count(r))));
}

// The columns of each file (docs/cli.md, "Output file schemas"); every row
// names its cells in this order (csv_table.h).
const CsvTable kConflicts({"replication", "trip", "worker", "body", "kind", "begin", "end",
                           "min_separation", "x", "y", "ttc", "pet", "part"});
const CsvTable kEpochs({"replication", "epoch", "start", "obstacles"});
const CsvTable kEvents({"replication", "time", "priority", "seq", "label"});

// With a calendar, activities.csv and trips.csv end with wall-clock columns
// (local site time, docs/cli.md); the seconds columns stay as they are.
std::vector<std::string> with_clock(std::vector<std::string> columns, bool calendar,
                                    const ClockColumns& clock) {
  if (calendar) columns.insert(columns.end(), {clock.first, clock.second});
  return columns;
}

CsvTable activities_table(const activities::Scenario& sc) {
  return CsvTable(
      with_clock({"replication", "activity", "start", "finish", "cycles", "finished", "down_time"},
                 sc.calendar.has_value(), kActivityClock));
}

CsvTable trips_table(const activities::Scenario& sc) {
  return CsvTable(
      with_clock({"replication",  "trip",          "worker",          "source",
                  "activity",     "epoch",         "depart",          "status",
                  "reason",       "length",        "arrive",          "wait",
                  "naive_arrive", "alternatives",  "naive_conflicts", "residual_conflicts",
                  "exposure",     "min_clearance", "shortest_length", "shortest_arrive",
                  "detour"},
                 sc.calendar.has_value(), kTripClock));
}

CsvTable stations_table(const activities::Scenario& sc) {
  return CsvTable(with_clock({"replication", "station", "worker", "source", "activity", "shape",
                              "x", "y", "from", "until", "conflicts", "exposure", "min_separation"},
                             sc.calendar.has_value(), kStationClock));
}

// One row of `table` per record, its cells record_cells.h's (shared with the
// Python module): cells(record, row).
template <class Records, class Cells>
void table_rows(const CsvTable& table, const Records& records, std::string& out, Cells&& cells) {
  for (const auto& record : records) {
    CsvTable::Row row = table.row(out);
    cells(record, row);
    row.end();
  }
}

// The trips' conflicts, then the stations'.
void conflict_rows(const ReplicationResult& rep, std::string& out) {
  table_rows(kConflicts, rep.conflicts, out, [&](const auto& c, CsvTable::Row& row) {
    conflict_cells(rep.replication, c, c.residual ? "residual" : "naive", row);
  });
  table_rows(kConflicts, rep.station_conflicts, out, [&](const auto& c, CsvTable::Row& row) {
    conflict_cells(rep.replication, c, "station", row);
  });
}

void epoch_rows(const activities::Scenario& sc, const ReplicationResult& rep, std::string& out) {
  for (std::size_t e = 0; e < rep.epochs.size(); ++e) {
    std::string ids;
    for (int i : rep.epochs[e].present)
      ids += (ids.empty() ? "" : ";") + sc.site.obstacles[static_cast<std::size_t>(i)].id;
    kEpochs.row(out)
        .integer("replication", rep.replication)
        .integer("epoch", static_cast<std::int64_t>(e))
        .number("start", rep.epochs[e].start)
        .text("obstacles", ids)
        .end();
  }
}

void event_rows(const ReplicationResult& rep, std::string& out) {
  // The label holds ids (quotes, a leading '+'), so it goes through the same
  // cell rule as every text cell; times stay exact, as the engine traced them.
  for (const engine::TraceRecord& event : rep.trace) {
    kEvents.row(out)
        .integer("replication", rep.replication)
        .raw("time", format_exact(event.time))
        .integer("priority", event.priority)
        .integer("seq", static_cast<std::int64_t>(event.seq))
        .text("label", event.label)
        .end();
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
  // The figures, group by group, as the metric catalogue lists them.
  for (const activities::MetricGroup& g : activities::metric_groups()) {
    const auto entities = activities::metric_entities(sc, g.scope);
    if (g.omit_when_empty && entities.empty()) continue;
    ordered_json group =
        g.scope == activities::MetricScope::run ? ordered_json() : ordered_json::object();
    for (const activities::MetricEntity& e : entities) {
      ordered_json entity;
      ordered_json& into = g.scope == activities::MetricScope::run ? group : entity;
      for (const activities::MetricDef& m : g.figures) {
        if (m.conditional && !e.has_conditional) continue;
        const std::string name = activities::metric_name(g, e.id, m);
        put(into, std::string(m.field), r, name, m.form);
      }
      if (g.scope != activities::MetricScope::run) group[e.id] = entity;
    }
    // A group that is one figure (makespan) stands at the top level.
    if (g.figures.size() == 1 && g.figures.front().field.empty()) {
      if (group.contains("")) j[std::string(g.name)] = group[""];
    } else {
      j[std::string(g.name)] = group;
    }
  }
  add_summary_clocks(sc, r, j);  // with a calendar: local site times (json_clock.h)
  return j;
}

RunOutputStream::RunOutputStream(const activities::Scenario& scenario, std::string dir, bool trace)
    : scenario_(scenario),
      activities_(activities_table(scenario)),
      trips_(trips_table(scenario)),
      stations_(stations_table(scenario)),
      dir_(std::move(dir)) {
  files_.emplace_back(dir_ + "/activities.csv", activities_.header());
  files_.emplace_back(dir_ + "/trips.csv", trips_.header());
  files_.emplace_back(dir_ + "/conflicts.csv", kConflicts.header());
  files_.emplace_back(dir_ + "/epochs.csv", kEpochs.header());
  files_.emplace_back(dir_ + "/stations.csv", stations_.header());
  if (trace) files_.emplace_back(dir_ + "/events.csv", kEvents.header());
  files_.emplace_back(dir_ + "/trajectories.csv", kTrajectories.header());
  files_.emplace_back(dir_ + "/equipment.csv", kEquipment.header());
}

void RunOutputStream::add(const ReplicationResult& rep) {
  std::string rows;
  const auto& sc = scenario_;
  table_rows(activities_, rep.activities, rows, [&](const auto& a, CsvTable::Row& row) {
    activity_cells(sc, rep.replication, a, row);
  });
  files_[0].write(rows);
  rows.clear();
  table_rows(trips_, rep.trips, rows,
             [&](const auto& t, CsvTable::Row& row) { trip_cells(sc, rep.replication, t, row); });
  files_[1].write(rows);
  rows.clear();
  conflict_rows(rep, rows);
  files_[2].write(rows);
  rows.clear();
  epoch_rows(scenario_, rep, rows);
  files_[3].write(rows);
  rows.clear();
  table_rows(stations_, rep.stations, rows, [&](const auto& s, CsvTable::Row& row) {
    station_cells(sc, rep.replication, s, row);
  });
  files_[4].write(rows);
  if (files_.size() > 7) {
    rows.clear();
    event_rows(rep, rows);
    files_[5].write(rows);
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
  for (const std::string& key : headline_metrics()) {
    auto it = r.metrics.find(key);
    if (it == r.metrics.end() || (!cut && std::string(key) == "finished_fraction")) continue;
    // A cut run's makespan is over the finished replications ("-": none finished).
    const std::string name =
        cut && std::string(key) == "makespan" ? "makespan (finished only)" : key;
    out << std::left << std::setw(28) << name << std::right << std::setw(14);
    if (it->second.n == 0) {
      out << "-\n";
      continue;
    }
    out << format_significant(it->second.mean, 6);
    if (many)
      out << std::setw(28)
          << "[" + format_significant(it->second.lo, 6) + ", " +
                 format_significant(it->second.hi, 6) + "]";
    out << "\n";
  }
  return out.str();
}

std::string lane_waiting_warning(const RunResult& r) {
  std::ostringstream out;
  for (const auto& [fleet, reps] : r.lane_waiting)
    out << "warning: fleet '" << fleet << "' ended " << reps << " of " << replication_count(r)
        << " replication(s) with units standing still: no lane of site.roads was open for their "
           "travel step in the layout of the time (they wait for a layout change that opens one)\n";
  return out.str();
}

std::string horizon_cut_warning(const activities::Scenario& sc, const RunResult& r) {
  const std::size_t cut = cut_count(r), n = replication_count(r);
  if (cut == 0) return "";
  std::ostringstream out;
  out << "warning: run.horizon (" << format_significant(sc.run.horizon, 6)
      << " s) cut the schedule short in " << cut << " of " << n
      << " replication(s): unfinished activities have no finish (summary.json null, activities.csv "
      << "empty cell), the makespan is over the finished replications only (null when none "
         "finished), fleet and "
         "resource figures cover the time up to the horizon; raise run.horizon to see the whole "
         "schedule\n";
  return out.str();
}

std::string past_horizon_warning(const activities::Scenario& sc, const RunResult& r) {
  auto it = r.metrics.find("trips.past_horizon");
  if (it == r.metrics.end() || it->second.mean <= 0.0) return "";
  std::ostringstream out;
  out << "warning: "
      << format_significant(it->second.mean * static_cast<double>(replication_count(r)), 6)
      << " trip(s) end after the run's horizon (" << format_significant(sc.run.horizon, 6)
      << " s); motion past it is not known, so conflicts there are not counted (trips.csv reason "
         "past_horizon, "
         "summary.json trips.past_horizon): raise run.horizon to cover them\n";
  return out.str();
}

}  // namespace sitesim::cli
