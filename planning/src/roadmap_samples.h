#pragma once
// Step 1 of the roadmap (paper Algorithm 1 lines 1-2): sample points along
// obstacle and boundary edges, each tagged with its owner for the GVD rule.

#include "roadmap_obstacle_index.h"

#include <vector>

namespace sitesim::planning::detail {

/// Owner ids of boundary samples are <= -1: one per maximal straight run of
/// boundary edges. The boundary is not one owner: then the medial axis of the
/// site itself (the only roadmap of an empty site, and the link between the
/// arms of an L-shaped site) would be dropped by the ownership rule.

/// Ownership group of every obstacle: obstacles that touch or overlap form one
/// group (a GVD edge between them would run through their contact point and
/// has no clearance), named by its smallest obstacle index. Via the wall R-tree.
std::vector<int> ownership_groups(const ObstacleIndex& index);

/// A sample point on a wall with the owner group of that wall.
struct Sample {
  Vec2 p;
  int owner;
};

/// Samples every `spacing` (> 0) along every boundary and obstacle edge, polygon
/// vertices included; drops obstacle samples strictly inside another obstacle
/// or outside the boundary (they bound no free space).
std::vector<Sample> sample_walls(const ObstacleIndex& index, const std::vector<int>& groups,
                                 double spacing);

}  // namespace sitesim::planning::detail
