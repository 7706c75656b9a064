#pragma once
// The road network of a site (`site.roads`, docs/scenario-format.md "Roads")
// as a directed graph: one arc per lane leg and direction. A fleet travel
// step naming road points drives the shortest route over the arcs that no
// present obstacle blocks, chosen when the step starts.

#include "sitesim/activities/scenario.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace sitesim::activities::detail {

class RoadNetwork {
 public:
  /// One driving direction of one lane leg.
  struct Arc {
    std::size_t from = 0, to = 0;  ///< road point indices
    std::size_t lane = 0;          ///< index into the lanes
    std::size_t leg = 0;           ///< the lane's leg: points[leg] to points[leg + 1]
    double length = 0.0;
    /// Obstacles whose interior the leg's centreline enters (as the route
    /// layout check judges legs); worker-only areas never block.
    std::vector<std::size_t> blocked_by;
  };

  /// The network of `points` and `lanes` among `obstacles` (site.obstacles' order).
  RoadNetwork(const std::vector<NamedPoint>& points, const std::vector<RoadLane>& lanes,
              const std::vector<Obstacle>& obstacles);
  explicit RoadNetwork(const Site& site)
      : RoadNetwork(site.roads.points, site.roads.lanes, site.obstacles) {}

  const std::vector<Arc>& arcs() const { return arcs_; }
  std::size_t size() const { return points_.size(); }
  const Vec2& at(std::size_t point) const { return points_[point]; }

  /// The shortest route from road point `a` to `b` over the arcs none of
  /// whose blocking obstacles is present (`present[k]` for obstacle k): the
  /// road points from a to b, or none when no lane route is open. Ties of
  /// length go to the route Dijkstra's search meets first over the arcs in
  /// lane order (the same route every run). a == b: {a}.
  std::optional<std::vector<std::size_t>> route(std::size_t a, std::size_t b,
                                                const std::vector<bool>& present) const;
  /// The route's points as a polyline.
  std::vector<Vec2> polyline(const std::vector<std::size_t>& route) const;

 private:
  std::vector<Vec2> points_;
  std::vector<Arc> arcs_;
};

}  // namespace sitesim::activities::detail
