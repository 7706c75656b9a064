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

#include <cstdint>
#include <set>
#include <utility>
#include <vector>

namespace sitesim::planning::detail {

/// A vertex pair naming an arc of a QueryGraph (smaller vertex first).
using EdgeKey = std::pair<std::size_t, std::size_t>;
inline EdgeKey edge_key(std::size_t a, std::size_t b) { return {std::min(a, b), std::max(a, b)}; }

/// What a search may not use, on top of edges with clearance below the
/// query's minimum (Yen's spur searches ban root vertices and used edges).
struct Bans {
  std::set<EdgeKey> edges;
  std::vector<bool> vertices;  ///< empty = none banned, else one flag per vertex
};

/// Reusable search state for one QueryGraph (labels are stamped, so a new
/// search does not clear them).
class AStar {
 public:
  explicit AStar(const QueryGraph& q);

  /// Shortest usable vertex path from `from` to q.goal(), or empty when the
  /// goal cannot be reached. Arcs are usable when they are connectors or have
  /// clearance >= min_clearance, and neither they nor their ends are banned
  /// (`from` itself excepted).
  std::vector<std::size_t> run(std::size_t from, double min_clearance, const Bans& bans);

 private:
  bool reached(std::size_t v) const { return stamp_[v] == generation_; }
  double heuristic(std::size_t v) const;

  const QueryGraph* q_;
  std::vector<double> dist_;
  std::vector<std::size_t> pred_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t generation_ = 0;
};

}  // namespace sitesim::planning::detail
