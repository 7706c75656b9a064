#pragma once
// Private state of a Roadmap: the Boost.Graph of the GVD edges, an R-tree of
// the edges (for attaching start and goal), and the layout's wall index.

#include "arc_walks.h"
#include "roadmap_obstacle_index.h"
#include "sitesim/planning/roadmap.h"

#include <boost/graph/compressed_sparse_row_graph.hpp>

namespace sitesim::planning::detail {

/// A maximal run of roadmap edges through vertices of degree 2, between two
/// junctions (vertices of degree != 2; a cycle without any junction gets its
/// smallest vertex as one). The sampled medial axis is mostly such runs (one
/// vertex per sample pair), so searching junction to junction visits about a
/// tenth of the vertices; a shortest or loopless path crosses a run whole
/// unless it starts or ends on it, which the query overlay handles.
struct Chain {
  std::vector<int> vertices;  ///< from junction to junction, edges.size() + 1 entries
  std::vector<int> edges;     ///< indices into Roadmap::edges(), in order along the run
  double length = 0.0;        ///< sum of the edges' lengths
  double clearance = 0.0;     ///< smallest of the edges' clearances
};

/// Arc data of the search graph: one arc per direction of each chain whose
/// ends differ (a chain from a junction back to itself is in no loopless path).
struct GraphArc {
  double length = 0.0;     ///< length units, == chains[chain].length
  double clearance = 0.0;  ///< length units, == chains[chain].clearance
  unsigned chain = 0;      ///< index into Roadmap::Impl::chains
};

/// Compressed sparse row graph over the roadmap's vertex numbering (only
/// junctions have arcs): immutable, contiguous arcs, the fastest Boost.Graph
/// layout for read-only searches. Queries never copy it: they see it through
/// a QueryGraph overlay (path_join.h).
using Graph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, GraphArc>;

}  // namespace sitesim::planning::detail

namespace sitesim::planning {

struct Roadmap::Impl {
  std::vector<Vec2> vertices;
  std::vector<RoadmapEdge> edges;
  RoadmapOptions options;
  detail::ObstacleIndex walls;
  /// A chained roadmap's walls of every obstacle of its layouts (roadmap_chain.h):
  /// thinning keeps clear of them, so a way round an obstacle of one layout
  /// is not cut through it. Null for a layout's own roadmap (then `walls`).
  std::shared_ptr<const detail::ObstacleIndex> thin_walls;
  /// The walls a chain's thinning keeps clear of.
  const detail::ObstacleIndex& thinning_walls() const { return thin_walls ? *thin_walls : walls; }
  std::vector<detail::Chain> chains;
  std::vector<int> chain_of_edge;  ///< edge index -> index into chains
  std::vector<int>
      place_in_chain;  ///< edge index -> its position in chains[chain_of_edge[e]].edges
  detail::Graph graph;
  detail::BoxTree edge_tree;  ///< box of edge i -> i
  double extent = 0.0;        ///< larger side of the boundary's bounding box
  /// Thinned chains of the roadmap search, filled by the trips searched on it.
  std::shared_ptr<detail::ArcWalkCache> walks = std::make_shared<detail::ArcWalkCache>();
};

namespace detail {
/// Fills m.chains, m.chain_of_edge, m.place_in_chain and m.graph from m.edges
/// (deterministic: junctions and their edges in index order).
void build_search_graph(Roadmap::Impl& m);
/// m.vertices: only the `points` that m.edges use, renumbered in first use
/// (so vertices() has no isolated points); m.edges' ends renumbered with them.
void keep_used_vertices(Roadmap::Impl& m, const std::vector<Vec2>& points);
/// Fills m.edge_tree from m.edges, then the search graph (build_search_graph).
void finish_graph(Roadmap::Impl& m);
}  // namespace detail

}  // namespace sitesim::planning
