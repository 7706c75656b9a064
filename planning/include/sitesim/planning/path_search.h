#pragma once
/// Path queries on a roadmap (paper Algorithm 1 lines 13-15): join start and
/// goal to the roadmap, then the shortest path (A*) or k loopless
/// alternatives (Yen) in place of the paper's exponential all-paths search.
/// Queries never copy the roadmap: start and goal join it through a small
/// per-query overlay, so a query costs what its search explores.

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
  /// Thin the returned polyline (Douglas-Peucker, tolerance sample_spacing / 4):
  /// drop interior roadmap points while every new segment stays free and keeps
  /// clearance >= min(the path's own min_clearance, query min_clearance). The
  /// sampled medial axis zig-zags by ~0.01 and every extra segment costs the
  /// space-time planner. false = the raw roadmap polyline (graph-shortest).
  bool simplify = true;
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
  /// Length and clearances below are those of this polyline (simplified or not).
  std::vector<Vec2> points;
  double length = 0.0;               ///< length units, sum of the segment lengths
  double min_clearance = 0.0;        ///< smallest clearance along the roadmap part (length units)
  double mean_clearance = 0.0;       ///< length-weighted mean clearance of the roadmap part
  double connector_clearance = 0.0;  ///< smaller clearance of the two connectors
};

/// The shortest usable roadmap path from query.start to query.goal (A*, Euclidean
/// heuristic, early exit), simplified when query.simplify.
PathResult shortest_path(const Roadmap& roadmap, const PathQuery& query);

/// Up to k (>= 1) loopless paths (Yen's algorithm over the same joined graph as
/// shortest_path), each simplified like shortest_path, in increasing reported
/// length (stable; element 0 is shortest_path's result unless an alternative
/// simplifies to a shorter one); alternatives whose simplified polyline repeats
/// an earlier one are dropped. When no path exists the vector holds exactly
/// one element with the failure status.
std::vector<PathResult> k_shortest_paths(const Roadmap& roadmap, const PathQuery& query, int k);

}  // namespace sitesim::planning
