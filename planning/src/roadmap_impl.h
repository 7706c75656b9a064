#pragma once
// Private state of a Roadmap: the Boost.Graph of the GVD edges, an R-tree of
// the edges (for attaching start and goal), and the layout's wall index.

#include "roadmap_obstacle_index.h"
#include "sitesim/planning/roadmap.h"

#include <boost/graph/adjacency_list.hpp>

namespace sitesim::planning::detail {

/// Edge data of the roadmap graph (and of per-query copies of it).
struct GraphEdge {
  double length = 0.0;      ///< length units
  double clearance = 0.0;   ///< length units
  bool connector = false;   ///< start/goal connector: usable whatever its clearance
};

/// Undirected graph; vertex i is Roadmap::vertices()[i] (query copies append
/// start, goal and the feet of their connectors).
using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                    GraphEdge>;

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
