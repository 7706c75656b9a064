// Static parts of report.html's data: site, routes, epochs and the roadmap of
// each distinct layout (paper III.A), activities.
#include "report_data.h"
#include "report_thin.h"

#include "sitesim/planning/roadmap.h"

#include <algorithm>
#include <map>

namespace sitesim::cli::report {
namespace {

using nlohmann::ordered_json;

ordered_json site_json(const activities::Scenario& sc, double tol) {
  const auto outline = [&](const planning::Polygon& p) {
    return points_json(thin_outline(p, tol, kMaxOutlineVertices));
  };
  ordered_json obstacles = ordered_json::array();
  for (const auto& o : sc.site.obstacles)
    obstacles.push_back(
        {{"id", o.id}, {"polygon", outline(o.polygon)}, {"initially", o.initially_present}});
  ordered_json points = ordered_json::array();
  for (const auto& p : sc.site.points)
    points.push_back({{"name", p.name}, {"xy", points_json({p.xy})[0]}});
  return {{"boundary", outline(sc.site.boundary)}, {"obstacles", obstacles}, {"points", points}};
}

std::size_t obstacle_vertices(const activities::Scenario& sc, const std::vector<int>& present) {
  std::size_t n = 0;
  for (int i : present) n += sc.site.obstacles[static_cast<std::size_t>(i)].polygon.size();
  return n;
}

// Equipment routes and fleet travel legs as written in the scenario.
ordered_json routes_json(const activities::Scenario& sc) {
  ordered_json out = ordered_json::array();
  for (const auto& e : sc.equipment)
    out.push_back({{"id", e.id},
                   {"kind", "equipment"},
                   {"closed", e.pattern == activities::Pattern::loop},
                   {"points", points_json(e.route)}});
  for (const auto& f : sc.fleets)
    for (const auto& step : f.cycle)
      if (step.kind == activities::CycleStep::Kind::travel)
        out.push_back({{"id", f.id},
                       {"kind", "fleet"},
                       {"closed", false},
                       {"points", points_json(step.route)}});
  return out;
}

ordered_json roadmap_json(const activities::Scenario& sc, const std::vector<int>& present) {
  std::vector<planning::Polygon> polys;
  for (int i : present) polys.push_back(sc.site.obstacles[static_cast<std::size_t>(i)].polygon);
  const planning::Roadmap rm = planning::build_roadmap(
      sc.site.boundary, polys, {sc.planning.sample_spacing, sc.planning.convexify});
  ordered_json edges = ordered_json::array();
  for (const auto& e : rm.edges()) edges.push_back({e.a, e.b, quantize(e.clearance)});
  return {{"vertices", points_json(rm.vertices())}, {"edges", edges}};
}

ordered_json activities_json(const activities::ReplicationResult& rep) {
  ordered_json out = ordered_json::array();
  for (const auto& a : rep.activities) {
    out.push_back({{"id", a.id},
                   {"start", quantize(a.start)},
                   {"finish", quantize(a.finish)},
                   {"started", a.started},
                   {"finished", a.finished},
                   {"cycles", a.cycles}});
    // Only activities whose fleet broke down carry it: other reports keep their data.
    if (a.down_time > 0.0) out.back()["down_time"] = quantize(a.down_time);
  }
  return out;
}

}  // namespace

ordered_json points_json(const std::vector<planning::Vec2>& pts) {
  ordered_json out = ordered_json::array();
  for (const auto& p : pts) out.push_back({quantize(p.x()), quantize(p.y())});
  return out;
}

double site_diagonal(const activities::Scenario& sc) {
  if (sc.site.boundary.empty()) return 0.0;
  planning::Vec2 lo = sc.site.boundary.front(), hi = lo;
  for (const auto& p : sc.site.boundary) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

ordered_json layout_data(const activities::Scenario& sc, const activities::ReplicationResult& rep,
                         const ReportOptions& opt) {
  // One roadmap per distinct layout, as the runner's cache does (docs/runner.md).
  std::map<std::vector<int>, int> index;
  ordered_json layouts = ordered_json::array(), epochs = ordered_json::array();
  for (std::size_t i = 0; i < rep.epochs.size(); ++i) {
    const auto& ep = rep.epochs[i];
    std::vector<int> key = ep.present;
    std::sort(key.begin(), key.end());
    auto it = index.find(key);
    if (it == index.end()) {
      const int id = static_cast<int>(layouts.size());
      it = index.emplace(key, id).first;
      const bool drawn = layouts.size() < opt.max_layouts &&
                         obstacle_vertices(sc, key) <= kMaxRoadmapObstacleVertices;
      ordered_json lay = {{"present", key}, {"drawn", drawn}};
      if (drawn) lay["roadmap"] = roadmap_json(sc, key);
      layouts.push_back(std::move(lay));
    }
    const double end =
        i + 1 < rep.epochs.size() ? rep.epochs[i + 1].start : std::max(rep.makespan, ep.start);
    epochs.push_back({{"start", quantize(ep.start)},
                      {"end", quantize(end)},
                      {"layout", it->second},
                      {"present", key}});
  }
  return {{"site", site_json(sc, opt.knot_tolerance * site_diagonal(sc))},
          {"routes", routes_json(sc)},
          {"layouts", layouts},
          {"epochs", epochs},
          {"activities", activities_json(rep)}};
}

}  // namespace sitesim::cli::report
