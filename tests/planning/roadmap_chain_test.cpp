// Chained roadmaps (roadmap_chain.h) against brute force on seeded random
// sites: every edge of every part is there, every edge is free of the common
// obstacles with its exact clearance, links are short and free in a layout of
// each end, thinning keeps clear of every layout's obstacles, and the cache
// gives one chained roadmap per set of layouts.
#include "roadmap_test_sites.h"

#include "sitesim/planning/path_search.h"
#include "sitesim/planning/roadmap.h"
#include "sitesim/planning/roadmap_cache.h"
#include "sitesim/planning/roadmap_chain.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <vector>

namespace sitesim::planning {
namespace {

struct Chained {
  test::Site common;  // boundary and the obstacles present in every layout
  std::vector<test::Site> layouts;
  std::vector<Roadmap> parts;
  std::vector<Polygon> every;
  Roadmap chained;
};

Chained make(std::uint64_t seed, bool thin_by_common_only = false) {
  Chained c;
  const test::Site site = test::random_site(seed);
  test::Rng rng(seed + 101);
  std::vector<int> kind(site.obstacles.size());  // 0: common, 1: in some layouts
  for (int& k : kind) k = rng.uniform(0, 1) < 0.5 ? 0 : 1;
  c.common.boundary = site.boundary;
  for (std::size_t i = 0; i < kind.size(); ++i)
    if (kind[i] == 0) c.common.obstacles.push_back(site.obstacles[i]);
  const int n = 2 + rng.index(3);
  std::vector<bool> used(kind.size(), false);
  for (int k = 0; k < n; ++k) {
    test::Site l = c.common;
    for (std::size_t i = 0; i < kind.size(); ++i)
      if (kind[i] == 1 && rng.uniform(0, 1) < 0.5)
        l.obstacles.push_back(site.obstacles[i]), used[i] = true;
    c.layouts.push_back(l);
  }
  for (std::size_t i = 0; i < kind.size(); ++i)
    if (kind[i] == 0 || used[i]) c.every.push_back(site.obstacles[i]);
  for (const auto& l : c.layouts)
    c.parts.push_back(build_roadmap(l.boundary, l.obstacles, {2.0, false}));
  std::vector<const Roadmap*> ptrs;
  for (const Roadmap& r : c.parts) ptrs.push_back(&r);
  c.chained =
      chain_roadmaps(site.boundary, c.common.obstacles,
                     thin_by_common_only ? c.common.obstacles : c.every, ptrs, {2.0, false});
  return c;
}

TEST(ChainRoadmaps, HoldsEveryPartsEdgesFreeOfTheCommonObstaclesAndShortFreeLinks) {
  int links = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const Chained c = make(seed);
    const auto& V = c.chained.vertices();
    const auto& E = c.chained.edges();
    ASSERT_FALSE(E.empty()) << seed;
    // Vertex lookup by position (snapping moves a point by at most 1e-6 of the extent).
    std::multimap<double, int> by_x;
    for (std::size_t v = 0; v < V.size(); ++v) by_x.emplace(V[v].x(), static_cast<int>(v));
    auto near_vertex = [&](const Vec2& p) {
      int best = -1;
      for (auto it = by_x.lower_bound(p.x() - 1e-4); it != by_x.end() && it->first <= p.x() + 1e-4;
           ++it) {
        const double d = (V[it->second] - p).norm();
        if (d < 1e-4 && (best < 0 || d < (V[best] - p).norm())) best = it->second;
      }
      return best;
    };
    std::map<std::pair<int, int>, bool> has;
    for (const RoadmapEdge& e : E) has[{std::min(e.a, e.b), std::max(e.a, e.b)}] = true;
    std::map<std::pair<int, int>, bool> of_part;
    for (const Roadmap& part : c.parts) {
      for (const RoadmapEdge& e : part.edges()) {
        const int a = near_vertex(part.vertices()[e.a]), b = near_vertex(part.vertices()[e.b]);
        ASSERT_GE(a, 0) << seed;
        ASSERT_GE(b, 0) << seed;
        if (a == b) continue;
        EXPECT_TRUE(has.count({std::min(a, b), std::max(a, b)}))
            << seed << ": a part's edge is missing";
        of_part[{std::min(a, b), std::max(a, b)}] = true;
      }
    }
    for (const RoadmapEdge& e : E) {
      const Vec2 &a = V[e.a], &b = V[e.b];
      // Free of the common obstacles (sampled) with its exact clearance (brute force).
      for (int k = 0; k <= 50; ++k)
        ASSERT_TRUE(test::free_point(c.common, a + (b - a) * (k / 50.0)) ||
                    test::brute_clearance(c.common, a + (b - a) * (k / 50.0),
                                          a + (b - a) * (k / 50.0)) < 1e-9)
            << seed;
      EXPECT_NEAR(e.clearance, test::brute_clearance(c.common, a, b), 1e-9) << seed;
      EXPECT_NEAR(e.length, (b - a).norm(), 1e-12 * (1 + e.length)) << seed;
      if (of_part.count({std::min(e.a, e.b), std::max(e.a, e.b)})) continue;
      // A link: at most one sample spacing, free in some layout of each end.
      ++links;
      EXPECT_LE(e.length, 2.0 + 1e-9) << seed;
      int free_in = 0;
      for (const Roadmap& part : c.parts) free_in += part.is_free(Segment{a, b});
      EXPECT_GE(free_in, 1) << seed;
    }
    // Deterministic.
    const Chained again = make(seed);
    ASSERT_EQ(again.chained.vertices(), V) << seed;
    ASSERT_EQ(again.chained.edges().size(), E.size()) << seed;
  }
  EXPECT_GT(links, 20);  // the layouts do diverge and get linked
}

// How often the thinned walk comes closer to an obstacle of the layouts than
// both the raw walk and the query's clearance (0.5); `checked` counts the
// (walk, obstacle) pairs.
int thinning_cuts(bool thin_by_common_only, int& checked) {
  int cuts = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const Chained c = make(seed, thin_by_common_only);
    test::Rng rng(seed + 7);
    for (int k = 0; k < 5; ++k) {
      const Vec2 a(rng.uniform(2, 58), rng.uniform(2, 58)),
          b(rng.uniform(2, 58), rng.uniform(2, 58));
      PathQuery q{a, b, 0.5, false};
      const PathResult raw = shortest_path(c.chained, q);
      if (raw.status != PathStatus::found) continue;
      q.simplify = true;
      const PathResult thin = shortest_path(c.chained, q);
      EXPECT_EQ(thin.status, PathStatus::found);
      for (const Polygon& o : c.every) {
        test::Site one{c.common.boundary, {o}, ""};
        double d_raw = 1e300, d_thin = 1e300;
        for (std::size_t i = 1; i + 2 < raw.points.size(); ++i)  // connectors excluded
          d_raw = std::min(d_raw, test::brute_clearance(one, raw.points[i], raw.points[i + 1]));
        for (std::size_t i = 1; i + 2 < thin.points.size(); ++i)
          d_thin = std::min(d_thin, test::brute_clearance(one, thin.points[i], thin.points[i + 1]));
        if (d_raw > 1e299) continue;
        cuts += d_thin < std::min(d_raw, 0.5) - 1e-9;
        ++checked;
      }
    }
  }
  return cuts;
}

TEST(ChainRoadmaps, ThinningKeepsClearOfEveryLayoutsObstacles) {
  // The walk thinned on the chained roadmap replaces a run by a chord only
  // when the chord keeps the query's clearance from every obstacle of the
  // layouts: its distance to each is at least that of the raw walk, or the
  // query's clearance. Thinned against the common obstacles only, some walks
  // round an obstacle of one layout are cut closer to it (the check bites).
  int checked = 0, unchecked = 0;
  EXPECT_EQ(thinning_cuts(false, checked), 0);
  EXPECT_GT(checked, 100);
  EXPECT_GT(thinning_cuts(true, unchecked), 0);
}

TEST(RoadmapCache, ChainsOneRoadmapPerSetOfLayouts) {
  const test::Site site = test::random_site(3);
  RoadmapCache cache(site.boundary, site.obstacles);
  const int n = static_cast<int>(site.obstacles.size());
  ASSERT_GE(n, 3);
  const std::vector<int> a{0, 1}, b{1, 2}, c{0};
  const auto one = cache.get_chained({a, b, c}, {2.0, false});
  EXPECT_EQ(cache.get_chained({c, b, a, {1, 0}}, {2.0, false}),
            one);  // order and duplicates ignored
  EXPECT_NE(cache.get_chained({a, b}, {2.0, false}), one);
  EXPECT_EQ(cache.get_chained({a, {1, 0, 0}}, {2.0, false}),
            cache.get(a, {2.0, false}));  // one layout
  // The chained roadmap's walls: the obstacles common to its layouts.
  EXPECT_EQ(one->obstacles().size(), 0u);
  EXPECT_EQ(cache.get_chained({a, b}, {2.0, false})->obstacles().size(), 1u);
}

}  // namespace
}  // namespace sitesim::planning
