// sitesim plan FILE [--worker ID] [--trip I] [--mode exact|paper] --json OUT.json [--svg ST.svg]
// One worker trip against the scenario's scripted equipment: path, forbidden
// regions, STOP/MOVE plan, conflicts, naive walk and ranked alternatives
// (docs/cli.md); the SVG is the paper's Figure 3 diagram.
#include "console_text.h"
#include "cli_util.h"
#include "sitesim/activities/bodies.h"
#include "command.h"
#include "svg_spacetime.h"

#include "sitesim/planning/path_search.h"
#include "sitesim/planning/ranking.h"
#include "sitesim/planning/roadmap.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace sitesim::cli {
namespace {

using namespace planning;
using nlohmann::json;

/// A number for JSON: non-finite values (a body parked for good) become null.
json num(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json opt(const std::optional<double>& x) { return x ? num(*x) : json(nullptr); }

std::vector<RankKey> rank_keys(const std::vector<activities::RankKey>& keys) {
  std::vector<RankKey> out;
  for (auto k : keys) {
    switch (k) {
      case activities::RankKey::conflicts: out.push_back(RankKey::conflicts); break;
      case activities::RankKey::length: out.push_back(RankKey::length); break;
      case activities::RankKey::arrival: out.push_back(RankKey::arrival); break;
      case activities::RankKey::wait: out.push_back(RankKey::wait); break;
      case activities::RankKey::exposure: out.push_back(RankKey::exposure); break;
      case activities::RankKey::clearance: break;  // a roadmap property, not ranked here
    }
  }
  return out;
}

/// Candidate paths of the trip: the given path, or the roadmap's k alternatives.
std::vector<PathResult> trip_paths(const activities::Scenario& sc, const activities::Worker& w,
                                   const activities::Trip& trip) {
  if (!trip.path.empty()) {
    PathResult given;
    given.status = PathStatus::found;
    given.points = trip.path;
    given.length = WorkerPath(trip.path).length();
    return {given};
  }
  std::vector<Polygon> obstacles;
  for (const auto& o : sc.site.obstacles) {
    if (o.initially_present) obstacles.push_back(o.polygon);
  }
  const Roadmap rm = build_roadmap(sc.site.boundary, obstacles,
                                   {sc.planning.sample_spacing, sc.planning.convexify});
  const PathQuery q{*trip.from, *trip.to, w.radius + sc.planning.margin, true};
  return k_shortest_paths(rm, q, sc.planning.alternatives);
}

json plan_json(const VelocityPlan& p) {
  static const char* status[] = {"safe", "unavoidable", "unreachable"};
  json segs = json::array();
  for (const auto& s : p.segments) {
    segs.push_back({{"action", s.action == PlanAction::move ? "MOVE" : "STOP"},
                    {"t0", s.t0}, {"t1", s.t1}, {"s0", s.s0}, {"s1", s.s1}});
  }
  return {{"status", status[static_cast<int>(p.status)]}, {"arrive", p.arrive}, {"wait", p.wait},
          {"segments", segs}};
}

json conflicts_json(const SafetyReport& r, const std::vector<MovingBody>& bodies) {
  json out = json::array();
  for (const auto& c : r.conflicts) {
    out.push_back({{"body", bodies[c.body].id}, {"begin", c.begin}, {"end", c.end},
                   {"min_separation", c.min_separation}, {"at", {c.at.x(), c.at.y()}},
                   {"ttc", opt(c.ttc)}, {"pet", opt(c.pet)}});
  }
  return out;
}

json points_json(const std::vector<Vec2>& pts) {
  json a = json::array();
  for (const Vec2& p : pts) a.push_back({p.x(), p.y()});
  return a;
}

int run(const std::vector<std::string>& argv) {
  const Args args(argv, {"worker", "trip", "mode", "json", "svg"}, {"quiet"});
  if (args.positional().size() != 1) throw UsageError("expected one scenario FILE");
  const std::string out_json = args.required_output("json");
  const std::optional<std::string> svg_path = args.output("svg");
  const activities::Scenario sc = load_or_exit(args.positional()[0], args.flag("quiet"));
  if (sc.workers.empty()) throw UsageError("the scenario has no workers");
  const activities::Worker* w = args.value("worker") ? sc.worker(*args.value("worker")) : &sc.workers.front();
  if (!w) throw UsageError("--worker: no worker '" + *args.value("worker") + "'");
  const auto ti = static_cast<std::size_t>(args.integer("trip", 0, 0));
  if (ti >= w->trips.size()) throw UsageError("--trip: worker '" + w->id + "' has " + std::to_string(w->trips.size()) + " trip(s)");
  const activities::Trip& trip = w->trips[ti];
  PlanOptions options;
  options.mode = sc.planning.velocity == activities::VelocityMode::paper ? PlanMode::paper : PlanMode::exact;
  if (auto m = args.value("mode")) {
    if (*m != "exact" && *m != "paper") throw UsageError("--mode expects exact or paper (got '" + *m + "')");
    options.mode = *m == "paper" ? PlanMode::paper : PlanMode::exact;
  }
  options.safety_buffer = sc.planning.safety_buffer;
  const double depart = trip.every ? trip.start : trip.depart;
  std::vector<PathResult> found = trip_paths(sc, *w, trip);
  json doc = {{"worker", w->id}, {"trip", ti}, {"mode", options.mode == PlanMode::paper ? "paper" : "exact"},
              {"depart", depart}};
  if (found.empty() || found.front().status != PathStatus::found) {
    doc["path"] = nullptr;
    doc["status"] = "unreachable";
    doc["plan"] = {{"status", "unreachable"}, {"arrive", nullptr}, {"wait", 0.0}, {"segments", json::array()}};
    write_file_atomic(out_json, doc.dump(2) + "\n");
    std::cout << console_text(w->id) << " trip " << ti << ": unreachable\n";
    return kExitOk;
  }
  // A one-off trip's horizon: 20 naive walks of the longest candidate, capped by run.horizon.
  double longest = 0.0;
  for (const auto& p : found) longest = std::max(longest, p.length);
  options.horizon = std::min(sc.run.horizon, depart + 20.0 * longest / w->speed + 60.0);
  const std::vector<MovingBody> bodies = activities::scripted_bodies(sc, options.horizon);
  std::vector<WorkerPath> paths;
  for (const auto& p : found) paths.emplace_back(p.points);
  const auto ranked = rank_paths(paths, bodies, w->radius, w->speed, depart, options, rank_keys(sc.planning.rank));
  const RankedPath& best = ranked.front();
  const WorkerPath& path = paths[best.index];
  const PathResult& chosen = found[best.index];
  doc["path"] = {{"length", path.length()}, {"points", points_json(path.points())},
                 {"min_clearance", trip.path.empty() ? json(chosen.min_clearance) : json(nullptr)}};
  const RegionQuery rq{w->radius, options.safety_buffer, w->speed, depart, options.horizon};
  const auto pieces = forbidden_regions(path, bodies, rq);
  const auto comps = merge_regions(pieces);
  json regions = json::array();
  for (const auto& c : comps) {
    regions.push_back({{"body", bodies[c.body].id}, {"s_min", c.box.s_min}, {"s_max", c.box.s_max},
                       {"t_min", num(std::max(c.box.t_min, depart))}, {"t_max", num(c.box.t_max)}});
  }
  doc["forbidden_regions"] = regions;
  doc["plan"] = plan_json(best.plan);
  const SafetyReport residual = evaluate_safety(plan_trajectory(path, best.plan), w->radius, bodies, options.safety_buffer);
  doc["conflicts"] = conflicts_json(residual, bodies);
  const VelocityPlan naive = naive_plan(path, w->speed, depart);
  doc["naive"] = {{"arrive", naive.arrive}, {"conflicts", best.naive_conflicts}, {"exposure", best.naive_exposure}};
  json alts = json::array();
  for (const auto& r : ranked) {
    alts.push_back({{"rank", r.rank}, {"length", r.length}, {"arrive", r.plan.arrive}, {"wait", r.plan.wait},
                    {"conflicts", r.naive_conflicts}, {"residual_conflicts", r.plan_conflicts},
                    {"status", plan_json(r.plan)["status"]}});
  }
  doc["alternatives"] = alts;
  write_file_atomic(out_json, doc.dump(2) + "\n");
  if (const auto& svg = svg_path) {
    SpacetimeFigure fig{&path, &pieces, &comps, &best.plan, &naive, {}, depart,
                        std::max(best.plan.arrive, naive.arrive) * 1.15 + 1.0};
    for (const auto& b : bodies) fig.body_names.push_back(b.id);
    write_file_atomic(*svg, spacetime_svg(fig));
  }
  std::cout << console_text(w->id) << " trip " << ti << ": " << plan_json(best.plan)["status"].get<std::string>()
            << ", length " << path.length() << ", arrive " << best.plan.arrive << " (naive " << naive.arrive
            << ", " << best.naive_conflicts << " naive conflicts), wait " << best.plan.wait << "\n";
  return kExitOk;
}

const CommandRegistrar registrar{{"plan",
                                  "sitesim plan FILE [--worker ID] [--trip I] [--mode exact|paper] --json OUT.json [--svg ST.svg]",
                                  "plans one worker trip in space-time: forbidden regions, STOP/MOVE plan, conflicts",
                                  run}};

}  // namespace
}  // namespace sitesim::cli
