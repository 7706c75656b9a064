// Shortest path (A*) and Yen's k loopless shortest paths on the joined
// roadmap (paper Algorithm 1 line 15; Yen replaces the paper's exponential
// enumeration of all paths by breadth-first search). Both search the same
// per-query overlay (path_join.h); returned paths are simplified
// (path_simplify.h).

#include "sitesim/planning/path_search.h"
#include "sitesim/planning/assert.h"

#include "path_astar.h"
#include "path_join.h"
#include "path_simplify.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <variant>

namespace sitesim::planning {
namespace {

using detail::Path;
using detail::QueryGraph;

double path_length(const QueryGraph& q, const Path& p) {
  double len = 0.0;
  for (const std::size_t id : p.arcs) len += q.arc_length(id);
  return len;
}

// Drops repeated points and interior points where the polyline goes straight on.
std::vector<Vec2> drop_straight(const std::vector<Vec2>& pts) {
  std::vector<Vec2> out;
  for (const Vec2& p : pts) {
    if (!out.empty() && out.back() == p) continue;
    if (out.size() >= 2) {
      const Vec2 u = out.back() - out[out.size() - 2];
      const Vec2 v = p - out.back();
      const bool straight =
          std::abs(u.x() * v.y() - u.y() * v.x()) <= 1e-12 * u.norm() * v.norm() && u.dot(v) > 0.0;
      if (straight) {
        out.back() = p;  // keep exact end points; drop the middle one
        continue;
      }
    }
    out.push_back(p);
  }
  return out;
}

// The path through the roadmap's own vertices (chains expanded).
detail::RawPath raw_path(const QueryGraph& q, const Path& p) {
  detail::Trace t{{p.vertices.front()}, {}, {}};
  for (std::size_t i = 0; i < p.arcs.size(); ++i) q.append(p.vertices[i], p.arcs[i], t);
  detail::RawPath raw{{}, std::move(t.clearance), std::move(t.connector)};
  for (const std::size_t v : t.vertices) raw.points.push_back(q.pos(v));
  return raw;
}

// Length and clearances are those of the polyline returned (after simplification).
PathResult to_result(const QueryGraph& q, const Path& p, const PathQuery& query) {
  detail::RawPath raw = raw_path(q, p);
  if (query.simplify) {
    double roadmap_min = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < raw.clearance.size(); ++i)
      if (!raw.connector[i]) roadmap_min = std::min(roadmap_min, raw.clearance[i]);
    raw = detail::douglas_peucker(q.roadmap().thinning_walls(), raw,
                                  0.25 * q.roadmap().options.sample_spacing,
                                  std::min(roadmap_min, query.min_clearance));
  }
  PathResult r;
  r.status = PathStatus::found;
  r.min_clearance = std::numeric_limits<double>::infinity();
  r.connector_clearance = std::numeric_limits<double>::infinity();
  double weighted = 0.0, roadmap_length = 0.0;
  for (std::size_t i = 0; i + 1 < raw.points.size(); ++i) {
    const double len = (raw.points[i + 1] - raw.points[i]).norm();
    r.length += len;
    if (raw.connector[i]) {
      r.connector_clearance = std::min(r.connector_clearance, raw.clearance[i]);
      continue;
    }
    r.min_clearance = std::min(r.min_clearance, raw.clearance[i]);
    weighted += raw.clearance[i] * len;
    roadmap_length += len;
  }
  if (!std::isfinite(r.min_clearance)) r.min_clearance = r.connector_clearance;
  r.mean_clearance = roadmap_length > 0.0 ? weighted / roadmap_length : r.min_clearance;
  r.points = drop_straight(raw.points);
  return r;
}

PathResult failure(PathStatus s) {
  PathResult r;
  r.status = s;
  return r;
}

}  // namespace

namespace detail {

std::variant<QueryGraph, PathStatus> join(const Roadmap& roadmap, const PathQuery& query) {
  const Roadmap::Impl& m = roadmap.impl();
  if (!m.walls.is_free(query.start)) return PathStatus::start_blocked;
  if (!m.walls.is_free(query.goal)) return PathStatus::goal_blocked;
  const auto at_s = attach(m, query.start, query.min_clearance);
  if (!at_s) return PathStatus::start_unconnected;
  const auto at_g = attach(m, query.goal, query.min_clearance);
  if (!at_g) return PathStatus::goal_unconnected;
  return QueryGraph(m, query.start, *at_s, query.goal, *at_g);
}

}  // namespace detail

std::string to_string(PathStatus status) {
  switch (status) {
    case PathStatus::found:
      return "found";
    case PathStatus::unreachable:
      return "unreachable";
    case PathStatus::start_blocked:
      return "start_blocked";
    case PathStatus::goal_blocked:
      return "goal_blocked";
    case PathStatus::start_unconnected:
      return "start_unconnected";
    case PathStatus::goal_unconnected:
      return "goal_unconnected";
  }
  return "unknown";
}

PathResult shortest_path(const Roadmap& roadmap, const PathQuery& query) {
  auto j = detail::join(roadmap, query);
  if (auto* s = std::get_if<PathStatus>(&j)) return failure(*s);
  const QueryGraph& q = std::get<QueryGraph>(j);
  detail::AStar search(q);
  const Path p = search.run(q.start(), query.min_clearance, {});
  if (p.vertices.empty()) return failure(PathStatus::unreachable);
  return to_result(q, p, query);
}

// Yen's spur step for found.back(): every deviation from it, added to the
// candidates (also the roadmap search's routes, sipp_search.cpp).
void detail::yen_spurs(const QueryGraph& q, detail::AStar& search, const std::vector<Path>& found,
                       double min_clearance, std::set<std::pair<double, Path>>& candidates) {
  const Path& last = found.back();
  detail::Bans bans;
  for (std::size_t i = 0; i < last.arcs.size(); ++i) {
    bans.arcs.clear();
    bans.vertices.assign(q.num_vertices(), false);
    const auto root_end = static_cast<long>(i);
    for (const Path& p : found) {
      if (p.arcs.size() > i &&
          std::equal(last.vertices.begin(), last.vertices.begin() + root_end + 1,
                     p.vertices.begin()) &&
          std::equal(last.arcs.begin(), last.arcs.begin() + root_end, p.arcs.begin()))
        bans.arcs.insert(p.arcs[i]);
    }
    for (std::size_t r = 0; r < i; ++r)
      bans.vertices[last.vertices[r]] = true;  // keeps paths loopless
    const Path spur = search.run(last.vertices[i], min_clearance, bans);
    if (spur.vertices.empty()) continue;
    Path total{{last.vertices.begin(), last.vertices.begin() + root_end},
               {last.arcs.begin(), last.arcs.begin() + root_end}};
    total.vertices.insert(total.vertices.end(), spur.vertices.begin(), spur.vertices.end());
    total.arcs.insert(total.arcs.end(), spur.arcs.begin(), spur.arcs.end());
    const double len = path_length(q, total);
    candidates.insert({len, std::move(total)});
  }
}

namespace {

// Simplified results in increasing (simplified) length; a path whose
// simplified polyline repeats an earlier one's is dropped.
std::vector<PathResult> simplified_results(const QueryGraph& q, const std::vector<Path>& found,
                                           const PathQuery& query) {
  std::vector<PathResult> out;
  for (const Path& p : found) {
    PathResult r = to_result(q, p, query);
    const bool repeat = std::any_of(out.begin(), out.end(),
                                    [&](const PathResult& o) { return o.points == r.points; });
    if (!repeat) out.push_back(std::move(r));
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const PathResult& a, const PathResult& b) { return a.length < b.length; });
  return out;
}

}  // namespace

std::vector<PathResult> k_shortest_paths(const Roadmap& roadmap, const PathQuery& query, int k) {
  SITESIM_PLANNING_EXPECTS(k >= 1, "k_shortest_paths: k must be >= 1");
  auto j = detail::join(roadmap, query);
  if (auto* s = std::get_if<PathStatus>(&j)) return {failure(*s)};
  const QueryGraph& q = std::get<QueryGraph>(j);
  detail::AStar search(q);
  std::vector<Path> found{search.run(q.start(), query.min_clearance, {})};
  if (found.front().vertices.empty()) return {failure(PathStatus::unreachable)};
  std::set<std::pair<double, Path>> candidates;  // ordered: deterministic ties
  while (static_cast<int>(found.size()) < k) {
    detail::yen_spurs(q, search, found, query.min_clearance, candidates);
    while (!candidates.empty() &&
           std::find(found.begin(), found.end(), candidates.begin()->second) != found.end()) {
      candidates.erase(candidates.begin());
    }
    if (candidates.empty()) break;
    found.push_back(candidates.begin()->second);
    candidates.erase(candidates.begin());
  }
  return simplified_results(q, found, query);
}

}  // namespace sitesim::planning
