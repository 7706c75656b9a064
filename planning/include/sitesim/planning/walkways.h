#pragma once
/// Walkways and crossings (`site.walkways`, docs/scenario-format.md): the
/// areas workers prefer to walk on. The roadmap search charges a route's
/// length off them at planning.off_walkway_factor (docs/spacetime.md,
/// "Walkways").

#include "sitesim/planning/geometry.h"

#include <memory>
#include <vector>

namespace sitesim::planning {

/// The union of the walkways (Boost.Geometry), queried for how much of a
/// polyline runs off it. Cheap to copy (shared, immutable).
class Walkways {
 public:
  Walkways() = default;
  /// `areas`: simple polygons, either orientation; they may overlap.
  explicit Walkways(const std::vector<Polygon>& areas);
  bool empty() const { return !impl_; }
  /// Length of `polyline` outside every walkway (a stretch on a walkway's
  /// edge counts as on it); its whole length when there are none.
  double off_length(const std::vector<Vec2>& polyline) const;

  struct Impl;

 private:
  std::shared_ptr<const Impl> impl_;
};

/// A walkway drawn as a centreline and a width (> 0): the points within
/// width / 2 of the polyline, with flat ends and mitred joins (Boost.Geometry
/// buffer), as one or more simple polygons (outer rings).
std::vector<Polygon> walkway_outline(const std::vector<Vec2>& centreline, double width);

}  // namespace sitesim::planning
