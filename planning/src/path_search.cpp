// Shortest path (Dijkstra) and Yen's k loopless shortest paths on the joined
// roadmap (paper Algorithm 1 line 15; Yen replaces the paper's exponential
// enumeration of all paths by breadth-first search).

#include "sitesim/planning/path_search.h"

#include "path_join.h"

#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/filtered_graph.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <variant>

namespace sitesim::planning {
namespace {

using detail::Graph;
using detail::QueryGraph;
using VertexPath = std::vector<std::size_t>;
using EdgeKey = std::pair<std::size_t, std::size_t>;

EdgeKey key(std::size_t a, std::size_t b) { return {std::min(a, b), std::max(a, b)}; }

// What Yen's spur searches may not use, on top of unusable edges.
struct Bans {
  std::set<EdgeKey> edges;
  std::vector<bool> vertices;
};

struct UsableEdge {
  const QueryGraph* q = nullptr;
  const Bans* bans = nullptr;
  double min_clearance = 0.0;
  bool operator()(Graph::edge_descriptor e) const {
    const detail::GraphEdge& d = q->g[e];
    if (!d.connector && d.clearance < min_clearance) return false;
    const EdgeKey k = key(boost::source(e, q->g), boost::target(e, q->g));
    if (std::find(q->disabled.begin(), q->disabled.end(), k) != q->disabled.end()) return false;
    return bans->edges.count(k) == 0;
  }
};

struct UsableVertex {
  const Bans* bans = nullptr;
  bool operator()(std::size_t v) const { return !bans->vertices[v]; }
};

// Dijkstra from `from`; the vertex sequence to q.goal, or empty when unreachable.
VertexPath dijkstra(const QueryGraph& q, std::size_t from, const Bans& bans, double min_clearance) {
  const boost::filtered_graph<Graph, UsableEdge, UsableVertex> fg(q.g, UsableEdge{&q, &bans, min_clearance},
                                                                   UsableVertex{&bans});
  const std::size_t n = boost::num_vertices(q.g);
  std::vector<std::size_t> pred(n);
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  boost::dijkstra_shortest_paths(
      fg, from,
      boost::predecessor_map(boost::make_iterator_property_map(pred.begin(), boost::get(boost::vertex_index, q.g)))
          .distance_map(boost::make_iterator_property_map(dist.begin(), boost::get(boost::vertex_index, q.g)))
          .weight_map(boost::get(&detail::GraphEdge::length, q.g)));
  // Boost marks unreached vertices by pred[v] == v (and dist = DBL_MAX, not inf).
  if (q.goal != from && pred[q.goal] == q.goal) return {};
  VertexPath path{q.goal};
  while (path.back() != from) path.push_back(pred[path.back()]);
  std::reverse(path.begin(), path.end());
  return path;
}

const detail::GraphEdge& edge_data(const QueryGraph& q, std::size_t a, std::size_t b) {
  // Among parallel a-b edges (a disabled original and nothing else) take an enabled one.
  typename boost::graph_traits<Graph>::out_edge_iterator it, end;
  const detail::GraphEdge* found = nullptr;
  for (std::tie(it, end) = boost::out_edges(a, q.g); it != end; ++it) {
    if (boost::target(*it, q.g) != b) continue;
    found = &q.g[*it];
    if (std::find(q.disabled.begin(), q.disabled.end(), key(a, b)) == q.disabled.end()) break;
  }
  return *found;
}

double path_length(const QueryGraph& q, const VertexPath& p) {
  double len = 0.0;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) len += edge_data(q, p[i], p[i + 1]).length;
  return len;
}

// Drops repeated points and interior points where the polyline goes straight on.
std::vector<Vec2> simplify(const std::vector<Vec2>& pts) {
  std::vector<Vec2> out;
  for (const Vec2& p : pts) {
    if (!out.empty() && out.back() == p) continue;
    if (out.size() >= 2) {
      const Vec2 u = out.back() - out[out.size() - 2];
      const Vec2 v = p - out.back();
      const bool straight = std::abs(u.x() * v.y() - u.y() * v.x()) <= 1e-12 * u.norm() * v.norm() && u.dot(v) > 0.0;
      if (straight) out.back() = p;  // keep exact end points; drop the middle one
      if (straight) continue;
    }
    out.push_back(p);
  }
  return out;
}

PathResult to_result(const QueryGraph& q, const VertexPath& p) {
  PathResult r;
  r.status = PathStatus::found;
  r.min_clearance = std::numeric_limits<double>::infinity();
  r.connector_clearance = std::numeric_limits<double>::infinity();
  double weighted = 0.0, roadmap_length = 0.0;
  std::vector<Vec2> pts;
  for (std::size_t i = 0; i < p.size(); ++i) {
    pts.push_back(q.pos[p[i]]);
    if (i + 1 == p.size()) break;
    const detail::GraphEdge& e = edge_data(q, p[i], p[i + 1]);
    r.length += e.length;
    if (e.connector) {
      r.connector_clearance = std::min(r.connector_clearance, e.clearance);
      continue;
    }
    r.min_clearance = std::min(r.min_clearance, e.clearance);
    weighted += e.clearance * e.length;
    roadmap_length += e.length;
  }
  if (!std::isfinite(r.min_clearance)) r.min_clearance = r.connector_clearance;
  r.mean_clearance = roadmap_length > 0.0 ? weighted / roadmap_length : r.min_clearance;
  r.points = simplify(pts);
  return r;
}

PathResult failure(PathStatus s) {
  PathResult r;
  r.status = s;
  return r;
}

// Joins start and goal, or says why it cannot.
std::variant<QueryGraph, PathStatus> joined(const Roadmap& roadmap, const PathQuery& query) {
  const Roadmap::Impl& m = roadmap.impl();
  if (!m.walls.is_free(query.start)) return PathStatus::start_blocked;
  if (!m.walls.is_free(query.goal)) return PathStatus::goal_blocked;
  const auto at_s = detail::attach(m, query.start, query.min_clearance);
  if (!at_s) return PathStatus::start_unconnected;
  const auto at_g = detail::attach(m, query.goal, query.min_clearance);
  if (!at_g) return PathStatus::goal_unconnected;
  return detail::join(m, query.start, *at_s, query.goal, *at_g);
}

}  // namespace

std::string to_string(PathStatus status) {
  switch (status) {
    case PathStatus::found: return "found";
    case PathStatus::unreachable: return "unreachable";
    case PathStatus::start_blocked: return "start_blocked";
    case PathStatus::goal_blocked: return "goal_blocked";
    case PathStatus::start_unconnected: return "start_unconnected";
    case PathStatus::goal_unconnected: return "goal_unconnected";
  }
  return "unknown";
}

PathResult shortest_path(const Roadmap& roadmap, const PathQuery& query) {
  auto j = joined(roadmap, query);
  if (auto* s = std::get_if<PathStatus>(&j)) return failure(*s);
  const QueryGraph& q = std::get<QueryGraph>(j);
  Bans bans{{}, std::vector<bool>(boost::num_vertices(q.g), false)};
  const VertexPath p = dijkstra(q, q.start, bans, query.min_clearance);
  if (p.empty()) return failure(PathStatus::unreachable);
  return to_result(q, p);
}

namespace {

// Yen's spur step for A.back(): every deviation from it, added to B.
void yen_spurs(const QueryGraph& q, const std::vector<VertexPath>& found, double min_clearance,
               std::set<std::pair<double, VertexPath>>& candidates) {
  const VertexPath& last = found.back();
  for (std::size_t i = 0; i + 1 < last.size(); ++i) {
    Bans bans{{}, std::vector<bool>(boost::num_vertices(q.g), false)};
    for (const VertexPath& p : found) {
      if (p.size() > i + 1 && std::equal(last.begin(), last.begin() + static_cast<long>(i) + 1, p.begin()))
        bans.edges.insert(key(p[i], p[i + 1]));
    }
    for (std::size_t r = 0; r < i; ++r) bans.vertices[last[r]] = true;  // keeps paths loopless
    const VertexPath spur = dijkstra(q, last[i], bans, min_clearance);
    if (spur.empty()) continue;
    VertexPath total(last.begin(), last.begin() + static_cast<long>(i));
    total.insert(total.end(), spur.begin(), spur.end());
    candidates.insert({path_length(q, total), std::move(total)});
  }
}

}  // namespace

std::vector<PathResult> k_shortest_paths(const Roadmap& roadmap, const PathQuery& query, int k) {
  auto j = joined(roadmap, query);
  if (auto* s = std::get_if<PathStatus>(&j)) return {failure(*s)};
  const QueryGraph& q = std::get<QueryGraph>(j);
  Bans none{{}, std::vector<bool>(boost::num_vertices(q.g), false)};
  std::vector<VertexPath> found{dijkstra(q, q.start, none, query.min_clearance)};
  if (found.front().empty()) return {failure(PathStatus::unreachable)};
  std::set<std::pair<double, VertexPath>> candidates;  // ordered: deterministic ties
  while (static_cast<int>(found.size()) < k) {
    yen_spurs(q, found, query.min_clearance, candidates);
    while (!candidates.empty() &&
           std::find(found.begin(), found.end(), candidates.begin()->second) != found.end()) {
      candidates.erase(candidates.begin());
    }
    if (candidates.empty()) break;
    found.push_back(candidates.begin()->second);
    candidates.erase(candidates.begin());
  }
  std::vector<PathResult> out;
  for (const VertexPath& p : found) out.push_back(to_result(q, p));
  return out;
}

}  // namespace sitesim::planning
