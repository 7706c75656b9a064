#pragma once
/// A simple polygon with an R-tree of its edges, for many point and segment
/// queries against one large polygon: O(log n + k) per query (k: the edges
/// near the query or crossing the shortest axis-parallel ray out of the
/// polygon's bounding box) instead of the O(n) scans of geometry.h.

#include "sitesim/planning/geometry.h"

#include <memory>

namespace sitesim::planning {

class PolygonIndex {
 public:
  explicit PolygonIndex(const Polygon& poly);
  ~PolygonIndex();
  PolygonIndex(PolygonIndex&&) noexcept;
  PolygonIndex& operator=(PolygonIndex&&) noexcept;

  /// As planning::locate(p, poly, tol).
  Side locate(const Vec2& p, double tol = 1e-9) const;
  /// As planning::crosses_interior(s, poly).
  bool crosses_interior(const Segment& s) const;
  /// True when every point of s lies inside or on the polygon (on: within
  /// 1e-9, as locate); as planning::covered_by(s, poly) up to that tolerance.
  bool covers(const Segment& s) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sitesim::planning
