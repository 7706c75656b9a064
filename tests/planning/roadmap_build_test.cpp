// Degenerate inputs and the roadmap cache.
#include "roadmap_test_sites.h"
#include "sitesim/planning/path_search.h"
#include "sitesim/planning/roadmap_cache.h"

#include <gtest/gtest.h>

#include <thread>

namespace sitesim::planning {
namespace {

void expect_exact_clearances(const test::Site& s, const Roadmap& r) {
  ASSERT_FALSE(r.edges().empty());
  for (const auto& e : r.edges()) {
    const Vec2& a = r.vertices()[static_cast<std::size_t>(e.a)];
    const Vec2& b = r.vertices()[static_cast<std::size_t>(e.b)];
    EXPECT_NEAR(e.clearance, test::brute_clearance(s, a, b), 1e-9);
  }
}

TEST(RoadmapBuild, EmptySiteGivesTheMedialAxisOfTheBoundary) {
  const test::Site s{test::rect(0, 0, 40, 20), {}, "empty"};
  const Roadmap r = build_roadmap(s.boundary, s.obstacles, {1.0, false});
  expect_exact_clearances(s, r);
  const PathResult p = shortest_path(r, {{12, 9}, {28, 11}, 5.0});
  ASSERT_EQ(p.status, PathStatus::found);
  EXPECT_NEAR(p.min_clearance, 10.0, 1e-6);  // along the centre line y = 10
}

TEST(RoadmapBuild, CollinearVerticesTouchingObstaclesAndObstaclesOnTheBoundary) {
  const test::Site s{test::rect(0, 0, 40, 40),
                     {{{10, 10}, {15, 10}, {20, 10}, {20, 20}, {10, 20}},  // collinear vertex
                      test::rect(20, 12, 26, 18),                          // touches the first
                      test::rect(30, 0, 34, 10)},                          // stands on the boundary
                     "degenerate"};
  const Roadmap r = build_roadmap(s.boundary, s.obstacles, {1.0, false});
  expect_exact_clearances(s, r);
  EXPECT_EQ(shortest_path(r, {{5, 5}, {35, 35}, 0.5}).status, PathStatus::found);
  EXPECT_EQ(shortest_path(r, {{15, 15}, {35, 35}, 0.5}).status, PathStatus::start_blocked);
}

TEST(RoadmapBuild, SameInputGivesTheSameRoadmap) {
  const test::Site s = test::random_site(7);
  const Roadmap a = build_roadmap(s.boundary, s.obstacles, {1.0, false});
  const Roadmap b = build_roadmap(s.boundary, s.obstacles, {1.0, false});
  ASSERT_EQ(a.edges().size(), b.edges().size());
  for (std::size_t i = 0; i < a.edges().size(); ++i) {
    EXPECT_EQ(a.edges()[i].a, b.edges()[i].a);
    EXPECT_EQ(a.edges()[i].clearance, b.edges()[i].clearance);
  }
}

TEST(RoadmapCache, BuildsEachLayoutOnceWhateverTheOrderAndThreads) {
  const test::Site s = test::random_site(3);
  RoadmapCache cache(s.boundary, s.obstacles);
  std::vector<std::shared_ptr<const Roadmap>> got(8);
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&, t] {
      got[static_cast<std::size_t>(t)] =
          cache.get(t % 2 ? std::vector<int>{1, 0} : std::vector<int>{0, 1, 1});
    });
  }
  for (auto& th : threads) th.join();
  for (const auto& r : got) EXPECT_EQ(r.get(), got[0].get());
  EXPECT_EQ(cache.size(), 1u);
  EXPECT_NE(cache.get({0}).get(), got[0].get());
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_EQ(cache.get({0}, {2.0, true}).get() == cache.get({0}).get(), false);
}

// A tiny square footprint at (x, y): one standing body.
Polygon footprint(double x, double y) {
  return {{x, y}, {x + 0.5, y}, {x + 0.5, y + 0.5}, {x, y + 0.5}};
}

// Bodies can stand at ever new places: the cache keeps a bounded number of
// standing-set roadmaps, never evicts layouts, and rebuilds an evicted set
// to the same roadmap.
TEST(RoadmapCache, KeepsABoundedNumberOfStandingSetsAndRebuildsEvictedOnesIdentically) {
  const test::Site s = test::random_site(5);
  RoadmapCache cache(s.boundary, s.obstacles);
  const RoadmapOptions options;
  const auto layout = cache.get({0}, options);
  const auto first = cache.get({0}, {footprint(1.0, 1.0)}, options);
  const std::size_t n = RoadmapCache::kMaxStandingSets + 8;
  for (std::size_t i = 1; i < n; ++i)
    cache.get({0}, {footprint(1.0 + 0.01 * static_cast<double>(i), 1.0)}, options);
  EXPECT_EQ(cache.size(), 1 + RoadmapCache::kMaxStandingSets);
  EXPECT_EQ(cache.get({0}, options).get(), layout.get());             // the layout stayed
  const auto again = cache.get({0}, {footprint(1.0, 1.0)}, options);  // the oldest set was evicted
  EXPECT_NE(again.get(), first.get());
  ASSERT_EQ(again->vertices().size(), first->vertices().size());
  for (std::size_t v = 0; v < first->vertices().size(); ++v) {
    EXPECT_EQ(again->vertices()[v].x(), first->vertices()[v].x());
    EXPECT_EQ(again->vertices()[v].y(), first->vertices()[v].y());
  }
  // The most recently used set is still there.
  const auto last =
      cache.get({0}, {footprint(1.0 + 0.01 * static_cast<double>(n - 1), 1.0)}, options);
  EXPECT_EQ(
      cache.get({0}, {footprint(1.0 + 0.01 * static_cast<double>(n - 1), 1.0)}, options).get(),
      last.get());
}

}  // namespace
}  // namespace sitesim::planning
