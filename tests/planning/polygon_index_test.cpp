// PolygonIndex against the O(n) scans of geometry.h on random star polygons
// and random points and segments, many of them near or on the boundary.
#include "roadmap_test_sites.h"
#include "sitesim/planning/polygon_index.h"

#include <gtest/gtest.h>

namespace sitesim::planning {
namespace {

using test::Rng;

Vec2 random_point(Rng& rng, const Polygon& poly) {
  // Half of the points on an edge or on a chord between vertices, where the rules are delicate.
  if (rng.uniform(0.0, 1.0) < 0.5) {
    const Vec2& a = poly[static_cast<std::size_t>(rng.index(static_cast<int>(poly.size())))];
    const Vec2& b = poly[static_cast<std::size_t>(rng.index(static_cast<int>(poly.size())))];
    const double f = rng.index(3) == 0 ? 0.0 : rng.uniform(0.0, 1.0);
    return a + f * (b - a);
  }
  return Vec2(rng.uniform(-8.0, 8.0), rng.uniform(-8.0, 8.0));
}

// Reference for covers(): 4001 points along s, none outside. (Not
// planning::covered_by: Boost.Geometry's covered_by takes a segment from an
// outside point to a point on the boundary for covered.)
bool covered_by_sampled(const Segment& s, const Polygon& poly) {
  for (int i = 0; i <= 4000; ++i)
    if (locate(s.a + (i / 4000.0) * (s.b - s.a), poly) == Side::outside) return false;
  return true;
}

TEST(PolygonIndex, AgreesWithTheScansOfGeometry) {
  Rng rng(31);
  for (int k = 0; k < 60; ++k) {
    Polygon poly = test::star(rng, {0, 0}, 1.0, 6.0, 3 + rng.index(60));
    if (k % 3 == 0) poly = test::rect(-3, -2, 4, 5);  // axis-parallel edges and rays along them
    const PolygonIndex index(poly);
    for (int i = 0; i < 100; ++i) {
      const Vec2 p = random_point(rng, poly), q = random_point(rng, poly);
      ASSERT_EQ(index.locate(p), locate(p, poly)) << k << " " << p.transpose();
      const Segment s{p, q};
      ASSERT_EQ(index.crosses_interior(s), crosses_interior(s, poly))
          << k << " " << p.transpose() << " " << q.transpose();
      ASSERT_EQ(index.covers(s), covered_by_sampled(s, poly))
          << k << " " << p.transpose() << " " << q.transpose();
    }
  }
}

}  // namespace
}  // namespace sitesim::planning
