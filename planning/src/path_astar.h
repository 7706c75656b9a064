#pragma once
// A* with the Euclidean heuristic and early exit on the query overlay
// (path_join.h), for shortest_path and for Yen's spur searches.
//
// Why not boost::astar_search: the overlay is not a Boost graph; modelling it
// would mean IncidenceGraph + VertexListGraph traits with out-edge iterators
// that merge the CSR arcs with the overlay arcs and skip hidden edges, and
// astar_search still initialises its colour/distance maps over every vertex
// on each call (O(V) per Yen spur search) and stops at the goal only by
// throwing from a visitor. A binary-heap A* over the CSR arcs with
// generation-stamped labels is shorter and costs O(explored) per search.

#include "path_join.h"

#include <compare>
#include <cstdint>
#include <set>
#include <utility>
#include <vector>

namespace sitesim::planning::detail {

/// A walk in a QueryGraph: arcs[i] (an Arc::id) leads from vertices[i] to
/// vertices[i + 1]. Two chains may join the same two junctions, so the arcs
/// are part of a path's identity.
struct Path {
  std::vector<std::size_t> vertices;
  std::vector<std::size_t> arcs;
  auto operator<=>(const Path&) const = default;
  bool operator==(const Path&) const = default;
};

/// What a search may not use, on top of arcs with clearance below the
/// query's minimum (Yen's spur searches ban root vertices and used arcs).
struct Bans {
  std::set<std::size_t> arcs;  ///< Arc::id values
  std::vector<bool> vertices;  ///< empty = none banned, else one flag per vertex
};

/// Reusable search state for one QueryGraph (labels are stamped, so a new
/// search does not clear them).
class AStar {
 public:
  explicit AStar(const QueryGraph& q);

  /// Shortest usable path from `from` to q.goal(), or an empty one when the
  /// goal cannot be reached. Arcs are usable when they are connectors or have
  /// clearance >= min_clearance, and neither they nor their ends are banned
  /// (`from` itself excepted).
  Path run(std::size_t from, double min_clearance, const Bans& bans);

 private:
  bool reached(std::size_t v) const { return stamp_[v] == generation_; }
  double heuristic(std::size_t v) const;

  const QueryGraph* q_;
  std::vector<double> dist_;
  std::vector<std::size_t> pred_;
  std::vector<std::size_t> pred_arc_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t generation_ = 0;
};

/// Yen's spur step for found.back() (found: the loopless paths so far, in
/// order): every deviation from it, with its length, added to `candidates`.
void yen_spurs(const QueryGraph& q, AStar& search, const std::vector<Path>& found,
               double min_clearance, std::set<std::pair<double, Path>>& candidates);

}  // namespace sitesim::planning::detail
