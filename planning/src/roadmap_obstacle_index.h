#pragma once
// Spatial index of a layout's walls: every obstacle edge and every boundary
// edge in a Boost.Geometry R-tree, and the obstacles' bounding boxes in a
// second one. All free-space questions of the roadmap (is this segment free?
// how far is it from the nearest wall?) go through here, so that no query
// scans all obstacle edges (the paper's Algorithm 1 lines 4-11 double loop).

#include "sitesim/planning/geometry.h"

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <utility>
#include <vector>

namespace sitesim::planning::detail {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using BBox = bg::model::box<BPoint>;
using BoxId = std::pair<BBox, unsigned>;
using BoxTree = bgi::rtree<BoxId, bgi::rstar<16>>;

/// Axis-aligned bounding box of a segment, grown by `pad` (>= 0) on every side.
BBox box_of(const Segment& s, double pad = 0.0);

/// One wall: an edge of obstacle `owner` (index into the obstacle list) or of
/// the boundary (owner == -1).
struct Wall {
  Segment seg;
  int owner;
};

/// Free space = inside the boundary and outside (or on the edge of) every obstacle.
class ObstacleIndex {
 public:
  ObstacleIndex() = default;
  ObstacleIndex(Polygon boundary, std::vector<Polygon> obstacles);

  /// Smallest distance (length units) from s to any wall; 0 when s touches one.
  /// Exact: candidates are the walls whose boxes meet box(s) grown by an upper
  /// bound U of the answer (U = distance from s.a to one wall), which holds the
  /// wall that attains the minimum since that wall comes within answer <= U of s.
  double clearance(const Segment& s) const;

  /// Distance from p to the nearest wall.
  double clearance(const Vec2& p) const { return clearance(Segment{p, p}); }

  /// True when p is inside or on the boundary and not strictly inside an obstacle.
  bool is_free(const Vec2& p) const;

  /// True when every point of s is free (touching walls is allowed).
  bool is_free(const Segment& s) const;

  /// True when p lies strictly inside obstacle `except`-excluded obstacles
  /// (`except` = -2 for none).
  bool inside_obstacle(const Vec2& p, int except = -2) const;

  /// The parts of s inside the boundary, in order along s (possibly none).
  std::vector<Segment> clip_to_site(const Segment& s) const;

  /// Walls whose boxes meet `box` (indices into walls()).
  std::vector<unsigned> walls_near(const BBox& box) const;

  const std::vector<Wall>& walls() const { return walls_; }
  const Polygon& boundary() const { return boundary_; }
  const std::vector<Polygon>& obstacles() const { return obstacles_; }

 private:
  Polygon boundary_;
  std::vector<Polygon> obstacles_;
  std::vector<Wall> walls_;
  BoxTree wall_tree_;
  BoxTree obstacle_tree_;
};

}  // namespace sitesim::planning::detail
