#pragma once
/// Path queries on a roadmap (paper Algorithm 1 lines 13-15): join start and
/// goal to the roadmap, then the shortest path (Dijkstra) or k loopless
/// alternatives (Yen) in place of the paper's exponential all-paths search.

#include "sitesim/planning/roadmap.h"

#include <string>
#include <vector>

namespace sitesim::planning {

/// One path query.
struct PathQuery {
  Vec2 start{0.0, 0.0};
  Vec2 goal{0.0, 0.0};
  /// Roadmap edges with clearance below this (length units, >= 0; normally
  /// worker radius + planning.margin) are not usable.
  double min_clearance = 0.0;
};

/// Outcome of a query. `found` is the only one with a path.
enum class PathStatus {
  found,
  unreachable,        ///< both ends joined the roadmap, but no usable route links them
  start_blocked,      ///< start outside the site or inside an obstacle
  goal_blocked,       ///< goal outside the site or inside an obstacle
  start_unconnected,  ///< no usable roadmap edge is visible from the start
  goal_unconnected,   ///< no usable roadmap edge is visible from the goal
};

/// "found", "unreachable", "start_blocked", ...
std::string to_string(PathStatus status);

/// A path: start -> connector -> roadmap edges -> connector -> goal.
/// Clearance convention: `min_clearance` and `mean_clearance` cover the
/// roadmap part only (pieces of edges included, at their own exact
/// clearance); the two straight connectors are reported apart in
/// `connector_clearance` and never make a path fail, because a worker
/// legitimately starts at a door, next to a wall.
struct PathResult {
  PathStatus status = PathStatus::unreachable;
  /// Polyline; points.front() == start and points.back() == goal exactly;
  /// no two consecutive points equal; collinear interior points removed.
  std::vector<Vec2> points;
  double length = 0.0;               ///< length units, sum of the segment lengths
  double min_clearance = 0.0;        ///< smallest clearance along the roadmap part (length units)
  double mean_clearance = 0.0;       ///< length-weighted mean clearance of the roadmap part
  double connector_clearance = 0.0;  ///< smaller clearance of the two connectors
};

/// The shortest usable path from query.start to query.goal.
PathResult shortest_path(const Roadmap& roadmap, const PathQuery& query);

/// Up to k (>= 1) loopless paths in increasing length (Yen's algorithm over
/// the same joined graph as shortest_path; element 0 is the shortest path).
/// When no path exists the vector holds exactly one element with the failure
/// status.
std::vector<PathResult> k_shortest_paths(const Roadmap& roadmap, const PathQuery& query, int k);

}  // namespace sitesim::planning
