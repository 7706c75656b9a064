#pragma once
// Private state of a Roadmap: the Boost.Graph of the GVD edges, an R-tree of
// the edges (for attaching start and goal), and the layout's wall index.

#include "roadmap_obstacle_index.h"
#include "sitesim/planning/roadmap.h"

#include <boost/graph/compressed_sparse_row_graph.hpp>

namespace sitesim::planning::detail {

/// Arc data of the roadmap graph; each roadmap edge is stored as two arcs.
struct GraphArc {
  double length = 0.0;     ///< length units, == Roadmap::edges()[edge].length
  double clearance = 0.0;  ///< length units, == Roadmap::edges()[edge].clearance
  unsigned edge = 0;       ///< index into Roadmap::edges()
};

/// Compressed sparse row graph (immutable, contiguous arcs: the fastest
/// Boost.Graph layout for read-only searches); vertex i is Roadmap::vertices()[i].
/// Queries never copy it: they see it through a QueryGraph overlay (path_join.h).
using Graph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, GraphArc>;

}  // namespace sitesim::planning::detail

namespace sitesim::planning {

struct Roadmap::Impl {
  std::vector<Vec2> vertices;
  std::vector<RoadmapEdge> edges;
  RoadmapOptions options;
  detail::ObstacleIndex walls;
  detail::Graph graph;
  detail::BoxTree edge_tree;  ///< box of edge i -> i
  double extent = 0.0;        ///< larger side of the boundary's bounding box
};

}  // namespace sitesim::planning
