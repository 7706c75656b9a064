// site.roads: named road points and lanes (docs/scenario-format.md "Roads"),
// fleet travel steps that name road points, and the checks that need the
// activities (which obstacles are present throughout the run).
#include "road_network.h"
#include "scenario_parser.h"

#include <algorithm>
#include <unordered_set>

namespace sitesim::activities::detail {

void ScenarioParser::roads(const Field& f) {
  if (!r_.expect_map(f, "site.roads")) return;
  const Field pts = r_.child(f, "points"), lanes = r_.child(f, "lanes");
  const bool have_points = r_.require(pts), have_lanes = r_.require(lanes);
  if (!have_points) return;
  if (!pts.node.IsMap()) {
    r_.diags().error(pts.node, pts.path,
                     "expected a map of name: [x, y], found " + describe(pts.node));
    return;
  }
  Roads& roads = sc_.site.roads;
  // Names given but rejected (their error is reported): lanes through them say nothing more.
  std::unordered_set<std::string> rejected;
  for (const auto& kv : pts.node) {
    if (kv.first.IsScalar()) rejected.insert(kv.first.Scalar());
    const std::string name = kv.first.IsScalar() ? kv.first.Scalar() : "";
    const Field pf{kv.second, pts.path + "." + name, pts.node};
    if (name.empty()) {
      r_.diags().error(kv.first, pts.path, "expected a point name, found " + describe(kv.first));
      continue;
    }
    if (!r_.check_id(kv.first, pf.path, name)) continue;
    auto p = r_.point(pf, nullptr);
    if (!p) continue;
    // Road points are named points too (a route may name them), so a name is used once.
    if (road_index_.count(name) || sc_.site.point(name)) {
      r_.diags().error(kv.first, pf.path,
                       "duplicate point name '" + name + "'" +
                           (road_index_.count(name) ? "" : " (site.points has it)"));
      continue;
    }
    if (!sc_.site.boundary.empty() && boundary_shape().locate(*p) == planning::Side::outside) {
      r_.diags().error(kv.second, pf.path, "point lies outside the site boundary");
      continue;
    }
    rejected.erase(name);
    road_index_.emplace(name, roads.points.size());
    road_names_.push_back(name);
    roads.points.push_back({name, *p});
  }
  // A broken entry drops its lane: travel steps are then not judged by reachability.
  roads_broken_ = !rejected.empty();
  if (!have_lanes || !r_.expect_sequence(lanes, 1)) {
    roads_broken_ = true;
    return;
  }
  std::size_t dropped = lanes.node.size();
  for (std::size_t i = 0; i < lanes.node.size(); ++i) {
    const Field lf = r_.item(lanes, i);
    RoadLane lane;
    lane.mark = mark_of(lf.node);
    Field through = lf;
    if (lf.node.IsMap()) {
      if (!r_.expect_map(lf, "site.roads.lanes.*")) continue;
      through = r_.child(lf, "points");
      if (!r_.require(through)) continue;
      if (const Field ow = r_.child(lf, "one_way"); ow.present()) {
        auto v = r_.choice(ow, {"true", "false"});
        if (!v) continue;
        lane.one_way = *v == "true";
      }
    }
    if (!r_.expect_sequence(through, 2)) continue;
    bool ok = true;
    std::vector<Vec2> line;
    for (std::size_t k = 0; k < through.node.size(); ++k) {
      const Field pf = r_.item(through, k);
      const std::string name = pf.node.IsScalar() ? pf.node.Scalar() : "";
      const auto it = road_index_.find(name);
      if (it == road_index_.end() && rejected.count(name)) {
        ok = false;
        continue;
      }
      if (it == road_index_.end()) {
        std::string msg = pf.node.IsScalar() ? "unknown road point '" + name + "'"
                                             : "expected a name from site.roads.points, found " +
                                                   describe(pf.node);
        if (pf.node.IsScalar()) {
          if (auto h = r_.hint(name, road_names_); !h.empty())
            msg += " (did you mean '" + h + "'?)";
          else
            msg += " (not in site.roads.points)";
        }
        r_.diags().error(pf.node, pf.path, msg);
        ok = false;
        continue;
      }
      const Vec2& p = roads.points[it->second].xy;
      if (!line.empty() && p == line.back()) {
        r_.diags().error(pf.node, pf.path,
                         "leg " + std::to_string(k - 1) + " of the lane has zero length ('" +
                             roads.points[lane.points.back()].name + "' and '" + name +
                             "' are at the same place)");
        ok = false;
        continue;
      }
      lane.points.push_back(it->second);
      line.push_back(p);
    }
    if (!ok) continue;
    --dropped;
    check_route_in_site(through, line);
    lane_fields_.push_back(through);
    roads.lanes.push_back(std::move(lane));
  }
  if (dropped > 0) roads_broken_ = true;
  for (const NamedPoint& p : roads.points) sc_.site.points.push_back(p);
}

void ScenarioParser::road_step(const Field& travel, CycleStep& step) {
  if (road_index_.empty() || !travel.node.IsSequence()) return;
  std::vector<std::size_t> at;
  for (std::size_t k = 0; k < travel.node.size(); ++k) {
    const YAML::Node& p = travel.node[k];
    const auto it = p.IsScalar() ? road_index_.find(p.Scalar()) : road_index_.end();
    if (it == road_index_.end()) return;  // a route point that is no road point: driven straight
    at.push_back(it->second);
  }
  step.route_roads = std::move(at);
}

void ScenarioParser::check_roads() {
  if (road_index_.empty()) return;
  // Present throughout the run: present from the start and removed by no activity.
  std::vector<bool> always(sc_.site.obstacles.size(), false);
  for (std::size_t k = 0; k < always.size(); ++k)
    always[k] = sc_.site.obstacles[k].initially_present;
  for (const Activity& a : sc_.activities)
    for (const LayoutEffect* e : {&a.layout, &a.on_finish})
      for (const std::string& id : e->remove)
        if (auto it = obstacle_index_.find(id); it != obstacle_index_.end())
          always[it->second] = false;
  const RoadNetwork net(sc_.site);
  for (const RoadNetwork::Arc& arc : net.arcs()) {
    if (arc.from != sc_.site.roads.lanes[arc.lane].points[arc.leg]) continue;  // one message a leg
    for (const std::size_t k : arc.blocked_by) {
      if (!always[k]) continue;
      const Field at = r_.item(lane_fields_[arc.lane], arc.leg);
      r_.diags().error(at.node, at.path,
                       "leg " + std::to_string(arc.leg) + " of the lane ('" +
                           sc_.site.roads.points[arc.from].name + "' to '" +
                           sc_.site.roads.points[arc.to].name + "') crosses obstacle '" +
                           sc_.site.obstacles[k].id + "', which is present throughout the run");
      break;
    }
  }
  if (roads_broken_) return;  // lanes are missing: their errors say why
  // A pair of road points with no lane route in any layout: every lane open
  // but those through obstacles present throughout (reported above).
  for (const DrivenRoute& d : driven_routes_) {
    if (d.fleet == std::string::npos) continue;
    const std::vector<std::size_t>& at = sc_.fleets[d.fleet].cycle[d.step].route_roads;
    const Field& travel = d.route;
    for (std::size_t k = 0; k + 1 < at.size(); ++k) {
      if (net.route(at[k], at[k + 1], always)) continue;
      const Field pf = r_.item(travel, k + 1);
      r_.diags().error(pf.node, pf.path,
                       "no lane route from '" + sc_.site.roads.points[at[k]].name + "' to '" +
                           sc_.site.roads.points[at[k + 1]].name +
                           "' in any layout (site.roads.lanes; mind one_way lanes)");
    }
  }
}

}  // namespace sitesim::activities::detail
