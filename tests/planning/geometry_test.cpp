// geometry.h against brute force: dense sampling of segments and polygons.
#include "roadmap_test_sites.h"
#include "sitesim/planning/geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sitesim::planning {
namespace {

using test::Rng;

double sampled_segment_distance(const Segment& s, const Segment& t) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 400; ++i) {
    const Vec2 p = s.a + (i / 400.0) * (s.b - s.a);
    best = std::min(best, test::point_segment(p, t.a, t.b));
  }
  return best;
}

TEST(Geometry, SegmentDistanceMatchesDenseSampling) {
  Rng rng(1);
  for (int k = 0; k < 500; ++k) {
    const Segment s{{rng.uniform(0, 10), rng.uniform(0, 10)},
                    {rng.uniform(0, 10), rng.uniform(0, 10)}};
    const Segment t{{rng.uniform(0, 10), rng.uniform(0, 10)},
                    {rng.uniform(0, 10), rng.uniform(0, 10)}};
    const double d = distance(s, t);
    // Sampling over-estimates by at most half a sample step times the slope.
    EXPECT_LE(d, sampled_segment_distance(s, t) + 1e-12);
    EXPECT_GE(d, sampled_segment_distance(s, t) - (s.b - s.a).norm() / 400.0);
    EXPECT_NEAR(d, test::segment_segment(s.a, s.b, t.a, t.b), 1e-12);
  }
}

TEST(Geometry, PointDistanceAndClosestPointAgreeWithProjection) {
  Rng rng(2);
  for (int k = 0; k < 500; ++k) {
    const Segment s{{rng.uniform(-5, 5), rng.uniform(-5, 5)},
                    {rng.uniform(-5, 5), rng.uniform(-5, 5)}};
    const Vec2 p(rng.uniform(-8, 8), rng.uniform(-8, 8));
    EXPECT_NEAR(distance(p, s), test::point_segment(p, s.a, s.b), 1e-12);
    EXPECT_NEAR((closest_point(p, s) - p).norm(), distance(p, s), 1e-12);
  }
  EXPECT_DOUBLE_EQ(distance(Vec2(3, 4), Segment{{0, 0}, {0, 0}}), 5.0);
}

TEST(Geometry, IntersectsIffDistanceIsZero) {
  Rng rng(3);
  for (int k = 0; k < 1000; ++k) {
    const Segment s{{rng.uniform(0, 4), rng.uniform(0, 4)}, {rng.uniform(0, 4), rng.uniform(0, 4)}};
    const Segment t{{rng.uniform(0, 4), rng.uniform(0, 4)}, {rng.uniform(0, 4), rng.uniform(0, 4)}};
    const bool apart = test::segment_segment(s.a, s.b, t.a, t.b) > 1e-9;
    EXPECT_EQ(intersects(s, t), !apart);
  }
  EXPECT_TRUE(intersects({{0, 0}, {2, 0}}, {{1, 0}, {3, 0}}));   // collinear overlap
  EXPECT_TRUE(intersects({{0, 0}, {2, 0}}, {{2, 0}, {2, 5}}));   // touching end
  EXPECT_FALSE(intersects({{0, 0}, {2, 0}}, {{3, 0}, {4, 0}}));  // collinear apart
}

// Found by fuzzing the planner: a roadmap edge on the diagonal of a square
// site, beyond the end of an obstacle edge that is almost on the same line.
// The rounding tolerance of the orientation test called one endpoint
// collinear and the other not, and the segments were reported touching, so
// the roadmap edge got clearance 0 (and was unusable) 3.2 length units away
// from the obstacle.
TEST(Geometry, NearlyCollinearSegmentsApartDoNotIntersect) {
  const Segment edge{{7.528428865783706, 7.528428865783706},
                     {7.5706049349452176, 7.5706049349452176}};
  const Segment wall{{0, 0}, {5.2926835536561407, 5.2926835536561505}};
  EXPECT_FALSE(intersects(edge, wall));
  EXPECT_FALSE(intersects(wall, edge));
  EXPECT_NEAR(distance(edge, wall), test::segment_segment(edge.a, edge.b, wall.a, wall.b), 1e-12);
  // The same on random lines: disjoint pieces of one line, endpoints moved by
  // a few ulps off it, never intersect and are as far apart as sampled.
  Rng rng(31);
  for (int k = 0; k < 2000; ++k) {
    const Vec2 o(rng.uniform(-10, 10), rng.uniform(-10, 10));
    const Vec2 d = Vec2(rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized() * rng.uniform(0.1, 10);
    auto at = [&](double u) -> Vec2 {
      return o + u * d + Vec2(rng.uniform(-1e-14, 1e-14), rng.uniform(-1e-14, 1e-14));
    };
    const Segment s{at(0.0), at(rng.uniform(0.1, 1.0))};
    const Segment t{at(rng.uniform(1.2, 2.0)), at(rng.uniform(2.1, 3.0))};
    const double apart = test::segment_segment(s.a, s.b, t.a, t.b);
    ASSERT_FALSE(intersects(s, t)) << k;
    ASSERT_NEAR(distance(s, t), apart, 1e-9 * (1.0 + apart)) << k;
  }
}

TEST(Geometry, LocateMatchesEvenOddRuleOnRandomStars) {
  Rng rng(4);
  for (int k = 0; k < 100; ++k) {
    const Polygon poly = test::star(rng, {0, 0}, 1.0, 5.0, 9);
    for (int q = 0; q < 50; ++q) {
      const Vec2 p(rng.uniform(-6, 6), rng.uniform(-6, 6));
      const Side side = locate(p, poly);
      if (boundary_distance(p, poly) < 1e-6) continue;
      EXPECT_EQ(side == Side::inside, test::inside(p, poly));
    }
  }
}

TEST(Geometry, CrossesInteriorMatchesDenseSampling) {
  Rng rng(5);
  for (int k = 0; k < 100; ++k) {
    const Polygon poly = test::star(rng, {0, 0}, 1.0, 5.0, 8);
    for (int q = 0; q < 20; ++q) {
      const Segment s{{rng.uniform(-6, 6), rng.uniform(-6, 6)},
                      {rng.uniform(-6, 6), rng.uniform(-6, 6)}};
      bool sampled = false;
      for (int i = 1; i < 2000 && !sampled; ++i) {
        const Vec2 p = s.a + (i / 2000.0) * (s.b - s.a);
        sampled = test::inside(p, poly) && boundary_distance(p, poly) > 1e-9;
      }
      // Sampling can miss only a tiny corner cut: then the crossing is shallow.
      if (sampled) {
        EXPECT_TRUE(crosses_interior(s, poly));
      }
    }
  }
  const Polygon sq = test::rect(0, 0, 2, 2);
  EXPECT_FALSE(crosses_interior({{0, 0}, {2, 0}}, sq));   // along an edge
  EXPECT_FALSE(crosses_interior({{-1, 2}, {3, 2}}, sq));  // along the top edge, beyond it
  EXPECT_TRUE(crosses_interior({{-1, 1}, {3, 1}}, sq));
  EXPECT_FALSE(crosses_interior({{-1, -1}, {3, 3}}, test::rect(0, 2.5, 1, 4)));
}

TEST(Geometry, SignedAreaAndConvexHull) {
  EXPECT_DOUBLE_EQ(signed_area(test::rect(0, 0, 2, 3)), 6.0);
  Polygon cw = test::rect(0, 0, 2, 3);
  std::reverse(cw.begin(), cw.end());
  EXPECT_DOUBLE_EQ(signed_area(cw), -6.0);
  EXPECT_GT(signed_area(counter_clockwise(cw)), 0.0);
  Rng rng(6);
  for (int k = 0; k < 50; ++k) {
    const Polygon poly = test::star(rng, {0, 0}, 1.0, 5.0, 12);
    const Polygon hull = convex_hull(poly);
    for (const Vec2& p : poly) EXPECT_NE(locate(p, hull, 1e-9), Side::outside);
    for (std::size_t i = 0; i < hull.size(); ++i)
      EXPECT_GE(cross(hull[i], hull[(i + 1) % hull.size()], hull[(i + 2) % hull.size()]), -1e-12);
  }
}

TEST(Geometry, SimplePolygonDefectsAreNamed) {
  EXPECT_FALSE(simple_polygon_defect(test::rect(0, 0, 1, 1)).has_value());
  EXPECT_TRUE(simple_polygon_defect({{0, 0}, {1, 1}, {1, 0}, {0, 1}}).has_value());  // bow tie
  EXPECT_TRUE(simple_polygon_defect({{0, 0}, {1, 0}, {2, 0}}).has_value());          // collinear
  EXPECT_TRUE(simple_polygon_defect({{0, 0}, {1, 0}}).has_value());
}

// All-pairs reference for simple_polygon_defect's sweep: the same predicate
// (closed-segment intersection), tested on every pair of non-adjacent edges.
bool simple_by_all_pairs(const Polygon& poly) {
  const std::size_t n = poly.size();
  std::vector<Vec2> distinct;
  for (const Vec2& p : poly)
    if (std::find(distinct.begin(), distinct.end(), p) == distinct.end()) distinct.push_back(p);
  if (distinct.size() < 3) return false;
  const std::vector<Segment> es = edges(poly);
  for (std::size_t i = 0; i < n; ++i) {
    if (poly[i] == poly[(i + 1) % n]) return false;
    const Vec2 u = poly[(i + n - 1) % n] - poly[i], w = poly[(i + 1) % n] - poly[i];
    if (u.x() * w.y() - u.y() * w.x() == 0.0 && u.dot(w) > 0.0) return false;  // folds back
    for (std::size_t j = i + 1; j < n; ++j) {
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;
      if (intersects(es[i], es[j])) return false;
    }
  }
  return std::abs(signed_area(poly)) > 1e-12;
}

TEST(Geometry, SimplePolygonSweepAgreesWithAllPairsOnDegenerateRandomPolygons) {
  Rng rng(12);
  int simple = 0;
  for (int k = 0; k < 20000; ++k) {
    // Vertices on a 5 x 5 grid: collinear edges, touching vertices and
    // vertical edges are common.
    Polygon poly(static_cast<std::size_t>(4 + rng.index(6)));
    for (Vec2& p : poly) p = Vec2(rng.index(5), rng.index(5));
    const auto defect = simple_polygon_defect(poly);
    ASSERT_EQ(!defect.has_value(), simple_by_all_pairs(poly))
        << k << ": " << defect.value_or("simple");
    simple += defect ? 0 : 1;
    if (defect && defect->rfind("is self-intersecting: edge ", 0) == 0) {
      std::size_t i = 0, j = 0;
      ASSERT_EQ(
          std::sscanf(defect->c_str(), "is self-intersecting: edge %zu crosses edge %zu", &i, &j),
          2);
      EXPECT_TRUE(intersects(edges(poly)[i], edges(poly)[j])) << *defect;
    }
  }
  EXPECT_GT(simple, 500);  // both verdicts are exercised
}

// Grid polygons nudged off the grid by an ulp and shifted far from the
// origin, so edges are collinear within rounding: orientation()'s tolerance is
// not transitive there and the sweep alone missed touching edges (62 of these
// 20,000). Every polygon with two non-adjacent edges that intersect (the same
// predicate, all pairs) must be refused, and a reported crossing must be one.
TEST(Geometry, SimplePolygonCheckRefusesEveryTouchOnNearlyCollinearFloatPolygons) {
  Rng rng(13);
  int touching = 0;
  for (int k = 0; k < 20000; ++k) {
    Polygon poly(static_cast<std::size_t>(4 + rng.index(6)));
    const double offset = k % 2 == 0 ? 0.0 : 1e6;
    for (Vec2& p : poly) {
      p = Vec2(offset + 0.1 * static_cast<double>(rng.index(5)),
               offset + 0.1 * static_cast<double>(rng.index(5)));
      if (rng.index(3) == 0) p.x() = std::nextafter(p.x(), rng.index(2) ? 1e300 : -1e300);
      if (rng.index(3) == 0) p.y() = std::nextafter(p.y(), rng.index(2) ? 1e300 : -1e300);
    }
    const std::size_t n = poly.size();
    const std::vector<Segment> es = edges(poly);
    bool touch = false;
    for (std::size_t i = 0; i < n && !touch; ++i)
      for (std::size_t j = i + 2; j < n && !touch; ++j)
        touch = !(i == 0 && j == n - 1) && intersects(es[i], es[j]);
    touching += touch;
    const auto defect = simple_polygon_defect(poly);
    if (touch) {
      ASSERT_TRUE(defect.has_value()) << k << ": two edges touch but the polygon is called simple";
    }
    std::size_t i = 0, j = 0;
    if (defect && std::sscanf(defect->c_str(), "is self-intersecting: edge %zu crosses edge %zu",
                              &i, &j) == 2) {
      EXPECT_TRUE(intersects(es[i], es[j])) << k << ": " << *defect;
    }
  }
  EXPECT_GT(touching, 1000);
}

TEST(Geometry, SimplePolygonCheckOfALargeStarFindsTheOneCrossing) {
  Polygon star;
  const int n = 40000;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n, r = i % 2 == 0 ? 3.0 : 2.5;
    star.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  EXPECT_FALSE(simple_polygon_defect(star).has_value());
  std::swap(star[100], star[102]);  // edges 99 .. 102 now cross each other
  const std::string defect = simple_polygon_defect(star).value_or("simple");
  std::size_t i = 0, j = 0;
  ASSERT_EQ(std::sscanf(defect.c_str(), "is self-intersecting: edge %zu crosses edge %zu", &i, &j),
            2)
      << defect;
  EXPECT_TRUE(i >= 99 && i < j && j <= 102) << defect;
  EXPECT_TRUE(intersects(edges(star)[i], edges(star)[j])) << defect;
}

}  // namespace
}  // namespace sitesim::planning
