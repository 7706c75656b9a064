// The Python module's native part (`sitesim._native`): thin bindings of the
// loader, the runner, the roadmap and summary.json. The Python package
// (python/sitesim/__init__.py) turns its plain values into NumPy arrays and
// the error into sitesim.ScenarioError.
#include "record_cells.h"
#include "run_outputs.h"
#include "scenario_hash.h"

#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"
#include "sitesim/activities/version.h"
#include "sitesim/planning/roadmap.h"

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

namespace py = pybind11;
namespace act = sitesim::activities;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

py::list diagnostics(const std::vector<act::Diagnostic>& ds) {
  py::list out;
  for (const auto& d : ds) {
    py::dict e;
    e["severity"] = d.severity == act::Diagnostic::Severity::error ? "error" : "warning";
    e["file"] = d.file;
    e["line"] = d.line;
    e["column"] = d.column;
    e["path"] = d.path;
    e["message"] = d.message;
    e["text"] = d.to_string();
    out.append(e);
  }
  return out;
}

/// (scenario or None, diagnostics): the package raises on None.
py::tuple load(const std::string& path,
               const std::vector<std::pair<std::string, std::string>>& sets) {
  std::vector<act::Override> overrides;
  for (const auto& [k, v] : sets) overrides.push_back({k, v});
  act::LoadResult r;
  {
    py::gil_scoped_release unlocked;
    r = act::load_scenario_file(path, overrides);
  }
  if (!r.scenario) return py::make_tuple(py::none(), diagnostics(r.diagnostics));
  return py::make_tuple(py::cast(std::move(*r.scenario)), diagnostics(r.diagnostics));
}

py::list points(const std::vector<sitesim::planning::Vec2>& pts) {
  py::list out;
  for (const auto& p : pts) out.append(py::make_tuple(p.x(), p.y()));
  return out;
}

py::dict site(const act::Scenario& sc) {
  py::dict s, named;
  s["boundary"] = points(sc.site.boundary);
  py::list obstacles;
  for (const auto& o : sc.site.obstacles) {
    py::dict d;
    d["id"] = o.id;
    d["polygon"] = points(o.polygon);
    d["initially"] = o.initially_present ? "present" : "absent";
    obstacles.append(d);
  }
  s["obstacles"] = obstacles;
  for (const auto& p : sc.site.points) named[py::str(p.name)] = py::make_tuple(p.xy.x(), p.xy.y());
  s["points"] = named;
  return s;
}

// Columns as lists (the package makes NumPy arrays): the CSV files' columns
// (record_cells.h, the cells' one definition), with NaN for an empty number
// cell and "" for an empty wall-clock cell.
struct Columns {
  py::dict cols;
  template <class T>
  Columns& add(std::string_view name, T value) {
    const py::str key(name.data(), name.size());
    if (!cols.contains(key)) cols[key] = py::list();
    cols[key].cast<py::list>().append(value);
    return *this;
  }
  Columns& number(std::string_view c, double v) { return add(c, v); }
  Columns& optional(std::string_view c, const std::optional<double>& v) {
    return add(c, v.value_or(kNaN));
  }
  Columns& integer(std::string_view c, std::int64_t v) { return add(c, v); }
  Columns& text(std::string_view c, const std::string& v) { return add(c, v); }
  Columns& boolean(std::string_view c, bool v) { return add(c, v); }
  Columns& raw(std::string_view c, std::string_view v) { return add(c, std::string(v)); }
};

void activity_columns(const act::Scenario& sc, const act::ReplicationResult& rep, Columns& c) {
  for (const auto& a : rep.activities) sitesim::cli::activity_cells(sc, rep.replication, a, c);
}

void trip_columns(const act::Scenario& sc, const act::ReplicationResult& rep, Columns& c) {
  for (const auto& t : rep.trips) sitesim::cli::trip_cells(sc, rep.replication, t, c);
}

// The trips' conflicts (conflicts.csv without the stations').
void conflict_columns(const act::ReplicationResult& rep, Columns& c) {
  for (const auto& k : rep.conflicts)
    sitesim::cli::conflict_cells(rep.replication, k, k.residual ? "residual" : "naive", c);
}

py::dict trip_plan(const act::TripRecord& t) {
  py::dict d;
  d["trip"] = t.index;
  d["worker"] = t.worker;
  d["source"] = t.source;
  d["status"] = act::to_string(t.status);
  d["reason"] = t.reason;
  d["depart"] = t.depart;
  d["arrive"] = t.arrive;
  d["wait"] = t.wait;
  d["length"] = t.length;
  d["path"] = points(t.path);
  py::list pieces;
  for (const auto& p : t.plan) {
    py::dict e;
    e["action"] = p.action == sitesim::planning::PlanAction::stop ? "STOP" : "MOVE";
    e["t0"] = p.t0;
    e["t1"] = p.t1;
    e["s0"] = p.s0;
    e["s1"] = p.s1;
    pieces.append(e);
  }
  d["plan"] = pieces;
  return d;
}

// The run with the GIL released (other Python threads go on meanwhile).
act::RunResult run_unlocked(const act::Scenario& sc, const act::RunOptions& opts) {
  py::gil_scoped_release unlocked;
  return act::run_scenario(sc, opts);
}

/// {summary (JSON text), activities, trips, conflicts (columns), plans (per trip, when asked)}.
py::dict run(const act::Scenario& sc, std::optional<int> replications, int jobs,
             std::optional<std::uint64_t> seed) {
  act::RunOptions opts;
  opts.replications = replications;
  opts.jobs = jobs;
  opts.seed = seed;
  opts.bodies_of = -1;  // no replay data: the module returns records, not a report
  const act::RunResult result = run_unlocked(sc, opts);
  Columns activities, trips, conflicts;
  for (const auto& rep : result.replications) {
    activity_columns(sc, rep, activities);
    trip_columns(sc, rep, trips);
    conflict_columns(rep, conflicts);
  }
  py::dict out;
  out["summary"] = sitesim::cli::summary_json(sc, result).dump();
  out["activities"] = activities.cols;
  out["trips"] = trips.cols;
  out["conflicts"] = conflicts.cols;
  out["calendar"] = sc.calendar.has_value();
  return out;
}

/// The plan of trip `trip` (trips.csv's `trip`) of replication 0.
py::object plan(const act::Scenario& sc, std::int64_t trip, std::optional<std::uint64_t> seed) {
  act::RunOptions opts;
  opts.replications = 1;
  opts.seed = seed;
  opts.bodies_of = -1;
  const act::RunResult result = run_unlocked(sc, opts);
  for (const auto& t : result.replications.front().trips)
    if (t.index == trip) return trip_plan(t);
  return py::none();
}

py::dict roadmap(const act::Scenario& sc) {
  std::vector<sitesim::planning::Polygon> obstacles;
  for (const auto& o : sc.site.obstacles)
    if (o.initially_present) obstacles.push_back(o.polygon);
  sitesim::planning::Roadmap r = [&] {
    py::gil_scoped_release unlocked;
    return sitesim::planning::build_roadmap(sc.site.boundary, obstacles,
                                            {sc.planning.sample_spacing, sc.planning.convexify});
  }();
  py::dict out;
  out["vertices"] = points(r.vertices());
  Columns edges;
  for (const auto& e : r.edges()) {
    edges.add("a", e.a);
    edges.add("b", e.b);
    edges.add("length", e.length);
    edges.add("clearance", e.clearance);
  }
  out["edges"] = edges.cols;
  return out;
}

}  // namespace

PYBIND11_MODULE(_native, m) {
  m.doc() = "sitesim's native part; use the sitesim package";
  m.attr("version") = act::version();
  py::class_<act::Scenario>(m, "Scenario", py::dynamic_attr())
      .def_readonly("file", &act::Scenario::file)
      .def_readonly("name", &act::Scenario::name)
      .def_readonly("description", &act::Scenario::description)
      .def_property_readonly("length_unit", [](const act::Scenario& s) { return s.length_unit; })
      .def_property_readonly("site", &site)
      .def_property_readonly("hash",
                             [](const act::Scenario& s) { return sitesim::cli::scenario_hash(s); })
      .def_property_readonly("workers", [](const act::Scenario& s) {
        std::vector<std::string> ids;
        for (const auto& w : s.workers) ids.push_back(w.id);
        return ids;
      });
  m.def("load", &load, py::arg("path"), py::arg("sets"));
  m.def("run", &run, py::arg("scenario"), py::arg("replications"), py::arg("jobs"),
        py::arg("seed"));
  m.def("plan", &plan, py::arg("scenario"), py::arg("trip"), py::arg("seed"));
  m.def("roadmap", &roadmap, py::arg("scenario"));
}
