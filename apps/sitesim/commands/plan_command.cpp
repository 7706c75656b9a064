// sitesim plan FILE [--trip N | --worker W [--nth I]] [--replication R] [--seed S] --json OUT.json [--svg ST.svg]
// One trip of a run, planned as `sitesim run` plans it (the replication's
// schedule, then the same planner): its trips.csv row, path, forbidden
// regions, STOP/MOVE plan, knots and conflicts (docs/cli.md); the SVG is the
// paper's Figure 3 diagram of the chosen plan.
#include "console_text.h"
#include "json_numbers.h"
#include "json_clock.h"
#include "cli_util.h"
#include "command.h"
#include "number_format.h"
#include "svg_spacetime.h"

#include "sitesim/activities/limits.h"
#include "sitesim/activities/runner.h"
#include "sitesim/planning/machine.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace sitesim::cli {
namespace {

using namespace planning;
using nlohmann::ordered_json;

/// A number for JSON: non-finite values (a body parked for good) become null.
ordered_json num(double x) { return std::isfinite(x) ? ordered_json(x) : ordered_json(nullptr); }

ordered_json opt(const std::optional<double>& x) { return x ? num(*x) : ordered_json(nullptr); }

/// Which trip the options name: a trips.csv number, or a worker's trip template.
struct Selection {
  int replication = 0;
  std::uint64_t seed = 0;
  std::int64_t trip = 0;  ///< with `source` empty
  std::string source;     ///< `workers[k].trips[i]`: its first departure
};

std::string range(long long count) {
  return count == 0 ? std::string("none") : "0.." + std::to_string(count - 1);
}

Selection selection(const Args& args, const activities::Scenario& sc) {
  Selection s;
  s.seed =
      args.value("seed") ? static_cast<std::uint64_t>(args.integer("seed", 0, 0)) : sc.run.seed;
  const long long last = activities::limits::kMaxReplications - 1;
  const long long replication = args.integer("replication", 0, 0);
  if (replication > last)
    throw UsageError("--replication " + std::to_string(replication) +
                     ": replications are numbered 0.." + std::to_string(last));
  s.replication = static_cast<int>(replication);
  const bool by_worker = args.value("worker") || args.value("nth");
  if (by_worker && args.value("trip"))
    throw UsageError(
        "--trip N names a trip of the run; --worker W --nth I a worker's trip: give one of them");
  if (!by_worker) {
    s.trip = args.integer("trip", 0, 0);
    return s;
  }
  if (sc.workers.empty()) throw UsageError("--worker: the scenario has no workers");
  const activities::Worker* w =
      args.value("worker") ? sc.worker(*args.value("worker")) : &sc.workers.front();
  if (!w) {
    std::string names;
    for (const auto& x : sc.workers) names += (names.empty() ? "" : ", ") + x.id;
    throw UsageError("--worker: no worker '" + *args.value("worker") + "' (workers: " + names +
                     ")");
  }
  const long long nth = args.integer("nth", 0, 0), count = static_cast<long long>(w->trips.size());
  if (nth >= count)
    throw UsageError("--nth " + std::to_string(nth) + ": worker '" + w->id + "' has " +
                     std::to_string(count) + " trip(s) (" + range(count) + ")");
  s.source =
      "workers[" + std::to_string(w - sc.workers.data()) + "].trips[" + std::to_string(nth) + "]";
  return s;
}

/// The executed plan back in the planner's form (for the SVG).
VelocityPlan velocity_plan(const activities::TripRecord& t) {
  VelocityPlan p;
  p.status = t.status == planning::PlanStatus::safe ? PlanStatus::safe : PlanStatus::unavoidable;
  p.depart = t.depart;
  p.arrive = t.arrive;
  p.wait = t.wait;
  p.segments = t.plan;
  return p;
}

/// The trips.csv row's fields, by the same names and values.
ordered_json record_json(const Selection& s, const activities::TripRecord& t) {
  return {{"replication", s.replication},
          {"seed", s.seed},
          {"trip", t.index},
          {"worker", t.worker},
          {"source", t.source},
          {"activity", t.activity},
          {"epoch", t.epoch},
          {"depart", t.depart},
          {"status", activities::to_string(t.status)},
          {"reason", t.reason},
          {"length", t.length},
          {"arrive", t.arrive},
          {"wait", t.wait},
          {"naive_arrive", t.naive_arrive},
          {"alternatives", t.alternatives},
          {"naive_conflicts", t.naive_conflicts},
          {"residual_conflicts", t.residual_conflicts},
          {"exposure", t.exposure},
          {"min_clearance", t.min_clearance},
          {"shortest_length", t.shortest_length},
          {"shortest_arrive",
           t.shortest_arrive ? ordered_json(*t.shortest_arrive) : ordered_json(nullptr)},
          {"detour", t.detour}};
}

ordered_json plan_json(const activities::TripRecord& t) {
  ordered_json segs = ordered_json::array();
  for (const auto& p : t.plan)
    segs.push_back({{"action", p.action == PlanAction::stop ? "STOP" : "MOVE"},
                    {"t0", p.t0},
                    {"t1", p.t1},
                    {"s0", p.s0},
                    {"s1", p.s1}});
  return {{"status", activities::to_string(t.status)},
          {"arrive", t.arrive},
          {"wait", t.wait},
          {"segments", segs}};
}

ordered_json conflicts_json(const std::vector<activities::ConflictRecord>& conflicts) {
  ordered_json out = ordered_json::array();
  for (const auto& c : conflicts) {
    out.push_back({{"kind", c.residual ? "residual" : "naive"},
                   {"body", c.body},
                   {"begin", c.begin},
                   {"end", c.end},
                   {"min_separation", c.min_separation},
                   {"at", {c.at.x(), c.at.y()}},
                   {"ttc", opt(c.ttc)},
                   {"pet", opt(c.pet)},
                   {"part", c.part}});
  }
  return out;
}

ordered_json knots_json(const Trajectory& tr) {
  ordered_json a = ordered_json::array();
  for (const Knot& k : tr.knots) a.push_back({k.t, k.p.x(), k.p.y()});
  return a;
}

ordered_json points_json(const std::vector<Vec2>& pts) {
  ordered_json a = ordered_json::array();
  for (const Vec2& p : pts) a.push_back({p.x(), p.y()});
  return a;
}

/// The chosen path's forbidden regions against the bodies of the trip's window.
struct Regions {
  std::vector<RegionPiece> pieces;
  std::vector<RegionComponent> components;
  double t_end = 0.0;
};

Regions regions(const activities::Scenario& sc, const activities::TripReplay& r,
                const WorkerPath& path) {
  const activities::Worker& w = *sc.worker(r.record.worker);
  const double end = std::max({r.record.depart, r.record.arrive, r.record.naive_arrive});
  Regions out;
  out.t_end =
      end + 0.15 * (end - r.record.depart) + 1.0;  // inside the bodies' window (replay_trip)
  const RegionQuery rq{.worker_radius = w.radius,
                       .safety_buffer = sc.planning.safety_buffer,
                       .worker_speed = w.speed,
                       .depart = r.record.depart,
                       .horizon = out.t_end};
  out.pieces = forbidden_regions(path, r.bodies, rq);
  out.components = merge_regions(out.pieces);
  return out;
}

ordered_json regions_json(const Regions& g, const activities::TripReplay& r) {
  ordered_json out = ordered_json::array();
  for (const auto& c : g.components) {
    out.push_back({{"body", r.bodies[c.body].id},
                   {"s_min", c.box.s_min},
                   {"s_max", c.box.s_max},
                   {"t_min", num(std::max(c.box.t_min, r.record.depart))},
                   {"t_max", num(c.box.t_max)}});
  }
  return out;
}

void write_svg(const std::string& svg, const activities::Scenario& sc,
               const activities::TripReplay& r, const WorkerPath& path, const Regions& g) {
  const activities::TripRecord& t = r.record;
  const VelocityPlan plan = velocity_plan(t);
  const VelocityPlan naive = naive_plan(path, sc.worker(t.worker)->speed, t.depart);
  // Which figure this is, as the console line says it.
  std::string title = (sc.name.empty() ? std::string("plan") : sc.name) + ": trip " +
                      std::to_string(t.index) + " (" + t.worker + "), " +
                      activities::to_string(t.status);
  SpacetimeFigure fig{&path, &g.pieces, &g.components, &plan,           &naive,
                      {},    t.depart,  g.t_end,       std::move(title)};
  // A machine's parts are bodies of one id: the label names the part too.
  for (const auto& b : r.bodies)
    fig.body_names.push_back(b.machine ? b.id + " " + std::string(planning::part_name(b.part))
                                       : b.id);
  write_file_atomic(svg, spacetime_svg(fig));
}

// The console line: the row's figures in trips.csv's own number form.
std::string summary_line(const activities::TripRecord& t) {
  std::string line = console_text(t.worker) + " trip " + std::to_string(t.index) + ": " +
                     activities::to_string(t.status);
  if (t.status == planning::PlanStatus::unreachable)
    return line + " (" + console_text(t.reason) + ")\n";
  return line + ", length " + format_number(t.length) + ", arrive " + format_number(t.arrive) +
         " (naive " + format_number(t.naive_arrive) + ", " + std::to_string(t.naive_conflicts) +
         " naive conflicts), wait " + format_number(t.wait) + "\n";
}

activities::TripReplay replay(const activities::Scenario& sc, const Selection& s) {
  activities::TripReplay r = activities::replay_trip(sc, s.seed, s.replication, s.trip, s.source);
  if (r.found) return r;
  const std::string where =
      " in replication " + std::to_string(s.replication) + " (seed " + std::to_string(s.seed) + ")";
  if (!s.source.empty()) throw UsageError(s.source + " has no departure" + where);
  const std::string has = r.trips == 0 ? std::string(" has no trips")
                                       : " has " + std::to_string(r.trips) + " trip(s) (" +
                                             range(static_cast<long long>(r.trips)) + ")";
  throw UsageError("--trip " + std::to_string(s.trip) + ": replication " +
                   std::to_string(s.replication) + " (seed " + std::to_string(s.seed) + ")" + has);
}

int run(const Args& args) {
  if (args.positional().size() != 1) throw UsageError("expected one scenario FILE");
  if (args.value("mode"))
    throw UsageError(
        "--mode is gone: plan plans a trip as run does; set planning.velocity in the scenario "
        "instead");
  const std::string out_json = args.required_output("json");
  const std::optional<std::string> svg_path = args.output("svg");
  const activities::Scenario sc = load_or_exit(args.positional()[0], args.flag("quiet"));
  const Selection sel = selection(args, sc);
  const activities::TripReplay r = replay(sc, sel);
  const activities::TripRecord& t = r.record;
  ordered_json doc = record_json(sel, t);
  if (sc.calendar) {
    // trips.csv's clock columns, after the row's seconds fields as there.
    doc["depart_clock"] = clock_json(*sc.calendar, t.depart);
    doc["arrive_clock"] = clock_json(*sc.calendar, t.status != planning::PlanStatus::unreachable
                                                       ? std::optional(t.arrive)
                                                       : std::nullopt);
  }
  const WorkerPath path(t.path);
  const Regions g = t.path.empty() ? Regions{} : regions(sc, r, path);
  doc["path"] = t.path.empty()
                    ? ordered_json(nullptr)
                    : ordered_json{{"length", path.length()}, {"points", points_json(t.path)}};
  doc["plan"] = plan_json(t);
  doc["trajectory"] = knots_json(r.trajectory);
  doc["forbidden_regions"] = regions_json(g, r);
  doc["conflicts"] = conflicts_json(r.conflicts);
  doc["naive"] = {{"arrive", t.naive_arrive}, {"conflicts", t.naive_conflicts}};
  round_json_numbers(doc);
  write_file_atomic(out_json, doc.dump(2) + "\n");
  if (svg_path && !t.path.empty()) write_svg(*svg_path, sc, r, path, g);
  if (svg_path && t.path.empty() && !args.flag("quiet"))
    std::cerr << "note: no (s, t) diagram written: the trip has no path\n";
  std::cout << summary_line(t);
  return kExitOk;
}

}  // namespace

Command plan_command() {
  return {"plan",
          "sitesim plan FILE [--trip N | --worker W [--nth I]] [--replication R] [--seed S] --json "
          "OUT.json "
          "[--svg ST.svg] [--quiet]",
          "plans one trip of a run as run does: its trips.csv row, forbidden regions, STOP/MOVE "
          "plan, knots, conflicts",
          "FILE",
          "the scenario file (YAML)",
          {{"--trip", "N", "the trip numbered N in trips.csv (default 0)"},
           {"--worker", "W", "a worker's trip instead: worker W (default the first worker)"},
           {"--nth", "I", "with --worker: its I-th trip, counted from 0 (default 0)"},
           {"--replication", "R", "the replication whose schedule is run (default 0)"},
           {"--seed", "S", "base seed, as run --seed (default run.seed)"},
           {"--json", "OUT.json", "the plan as JSON (required)"},
           {"--svg", "ST.svg", "also draw the (s, t) diagram of the chosen path"},
           {"-q,--quiet", "", "do not print the loader's warnings and notes"},
           {"--mode", "M", "gone: set planning.velocity in the scenario", true}},
          run};
}
}  // namespace sitesim::cli
