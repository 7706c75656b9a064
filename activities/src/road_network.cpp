// Shortest lane routes by Boost.Graph's Dijkstra over the arcs that are open
// in the present layout (docs/scenario-format.md "Roads").
#include "road_network.h"

#include "sitesim/planning/polygon_index.h"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <algorithm>
#include <limits>

namespace sitesim::activities::detail {
namespace {

struct ArcProps {
  double length = 0.0;
  std::size_t arc = 0;  ///< index into RoadNetwork::arcs()
};
using Graph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property, ArcProps>;

}  // namespace

RoadNetwork::RoadNetwork(const std::vector<NamedPoint>& points, const std::vector<RoadLane>& lanes,
                         const std::vector<Obstacle>& obstacles) {
  for (const NamedPoint& p : points) points_.push_back(p.xy);
  // Box of each obstacle, and its edge index built only when a leg's box meets it.
  std::vector<std::pair<Vec2, Vec2>> boxes;
  for (const Obstacle& o : obstacles) {
    Vec2 lo = o.polygon.front(), hi = o.polygon.front();
    for (const Vec2& v : o.polygon) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    boxes.emplace_back(lo, hi);
  }
  std::vector<std::optional<planning::PolygonIndex>> shapes(obstacles.size());
  for (std::size_t l = 0; l < lanes.size(); ++l) {
    const RoadLane& lane = lanes[l];
    for (std::size_t i = 0; i + 1 < lane.points.size(); ++i) {
      const std::size_t a = lane.points[i], b = lane.points[i + 1];
      const planning::Segment seg{points_[a], points_[b]};
      const Vec2 lo = seg.a.cwiseMin(seg.b), hi = seg.a.cwiseMax(seg.b);
      std::vector<std::size_t> blocked;
      for (std::size_t k = 0; k < obstacles.size(); ++k) {
        if (obstacles[k].workers_only) continue;  // equipment may drive there
        if ((hi.array() < boxes[k].first.array()).any() ||
            (lo.array() > boxes[k].second.array()).any())
          continue;
        if (!shapes[k]) shapes[k].emplace(obstacles[k].polygon);
        if (shapes[k]->crosses_interior(seg)) blocked.push_back(k);
      }
      const double length = (seg.b - seg.a).norm();
      arcs_.push_back({a, b, l, i, length, blocked});
      if (!lane.one_way) arcs_.push_back({b, a, l, i, length, std::move(blocked)});
    }
  }
}

std::optional<std::vector<std::size_t>> RoadNetwork::route(std::size_t a, std::size_t b,
                                                           const std::vector<bool>& present) const {
  if (a == b) return std::vector<std::size_t>{a};
  Graph g(points_.size());
  for (std::size_t i = 0; i < arcs_.size(); ++i) {
    const Arc& arc = arcs_[i];
    const bool open = std::none_of(arc.blocked_by.begin(), arc.blocked_by.end(),
                                   [&](std::size_t k) { return k < present.size() && present[k]; });
    if (open) boost::add_edge(arc.from, arc.to, ArcProps{arc.length, i}, g);
  }
  std::vector<Graph::vertex_descriptor> pred(points_.size());
  std::vector<double> dist(points_.size(), std::numeric_limits<double>::infinity());
  boost::dijkstra_shortest_paths(
      g, a,
      boost::predecessor_map(
          boost::make_iterator_property_map(pred.begin(), boost::get(boost::vertex_index, g)))
          .distance_map(
              boost::make_iterator_property_map(dist.begin(), boost::get(boost::vertex_index, g)))
          .weight_map(boost::get(&ArcProps::length, g)));
  // Dijkstra leaves an unreached vertex its own predecessor (b != a here).
  if (pred[b] == b) return std::nullopt;
  std::vector<std::size_t> out{b};
  for (std::size_t v = b; v != a; v = pred[v]) out.push_back(pred[v]);
  std::reverse(out.begin(), out.end());
  return out;
}

std::vector<Vec2> RoadNetwork::polyline(const std::vector<std::size_t>& route) const {
  std::vector<Vec2> out;
  for (std::size_t p : route) out.push_back(points_[p]);
  return out;
}

}  // namespace sitesim::activities::detail
