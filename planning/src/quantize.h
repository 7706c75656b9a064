#pragma once
// The one place where site coordinates become integers for Boost.Polygon's
// Voronoi builder (docs/roadmap.md): a fixed scale
// chosen from the bounding box so that every quantised coordinate fits in 32
// bits with a margin of 2^2 (the builder's predicates need headroom).

#include "sitesim/planning/geometry.h"

#include <cstdint>

namespace sitesim::planning::detail {

/// Maps site coordinates to int32 and back. Invariant: every point within the
/// box given at construction maps to |x|, |y| <= 2^29.
class Quantizer {
 public:
  /// `lo`, `hi`: corners of the box that holds every point to be quantised.
  Quantizer(const Vec2& lo, const Vec2& hi);

  /// Nearest grid point (length units -> integer grid units).
  std::int32_t x(double v) const;
  std::int32_t y(double v) const;

  /// Grid coordinates (possibly fractional, e.g. Voronoi vertices) -> site coordinates.
  Vec2 to_site(double gx, double gy) const;

  /// Grid units per length unit (> 0).
  double scale() const { return scale_; }

 private:
  Vec2 centre_;
  double scale_;
};

}  // namespace sitesim::planning::detail
