#pragma once
// Where a segment meets one polygon edge, as parameters along it: the one
// rule crosses_interior() and PolygonIndex share (split s at every meeting;
// s enters the interior exactly when some piece's midpoint is inside).

#include "sitesim/planning/geometry.h"

#include <vector>

namespace sitesim::planning::detail {

/// Appends the parameters u in (0, 1) of s.a + u (s.b - s.a) where s crosses
/// the line of `e` within e, and where an endpoint of `e` projects onto s
/// (collinear overlaps and vertex touches). Nothing for a zero-length s.
inline void add_segment_cuts(const Segment& s, const Segment& e, std::vector<double>& out) {
  const Vec2 d = s.b - s.a;
  const double len2 = d.squaredNorm();
  if (len2 == 0.0) return;
  const Vec2 f = e.b - e.a;
  const double denom = d.x() * f.y() - d.y() * f.x();
  const Vec2 w = e.a - s.a;
  if (denom != 0.0) {
    const double u = (w.x() * f.y() - w.y() * f.x()) / denom;
    if (u > 0.0 && u < 1.0) out.push_back(u);
  }
  for (const Vec2& q : {e.a, e.b}) {
    const double u = (q - s.a).dot(d) / len2;
    if (u > 0.0 && u < 1.0) out.push_back(u);
  }
}

}  // namespace sitesim::planning::detail
