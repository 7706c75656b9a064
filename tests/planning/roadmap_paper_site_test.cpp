// The reconstructed paper site (scenarios/paper/site.yaml; coordinates
// repeated here because planning_tests does not link the scenario loader):
// the shortest GVD path C -> D resembles the paper's printed trajectory.

#include "roadmap_test_sites.h"
#include "sitesim/planning/path_search.h"

#include <gtest/gtest.h>

namespace sitesim::planning {
namespace {

const std::vector<Vec2> kPrinted = {{71, 42},      {82.5, 42},     {82.5, 55},
                                    {72.5, 63.34}, {72.5, 115.88}, {80, 121.06},
                                    {90, 124.5},   {95, 124.5},    {95, 115}};

Roadmap paper_roadmap() {
  const std::vector<Polygon> obstacles = {test::rect(30, 60, 65, 109), test::rect(80, 70, 130, 109),
                                          test::rect(90, 20, 120, 55), test::rect(10, 10, 40, 35),
                                          test::rect(67, 42.5, 75, 48)};
  return build_roadmap(test::rect(0, 0, 140, 140), obstacles, {2.0, false});
}

double to_polyline(const Vec2& p, const std::vector<Vec2>& line) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < line.size(); ++i)
    best = std::min(best, test::point_segment(p, line[i], line[i + 1]));
  return best;
}

// Hausdorff distance between polylines, sampled every 0.1 along both.
double hausdorff(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double h = 0.0;
  for (const auto* pair : {&a, &b}) {
    const auto& from = *pair;
    const auto& to = pair == &a ? b : a;
    for (std::size_t i = 0; i + 1 < from.size(); ++i) {
      const int n = 1 + static_cast<int>((from[i + 1] - from[i]).norm() / 0.1);
      for (int k = 0; k <= n; ++k)
        h = std::max(h, to_polyline(from[i] + (k / double(n)) * (from[i + 1] - from[i]), to));
    }
  }
  return h;
}

TEST(PaperSite, ShortestPathFromCToDFollowsThePrintedTrajectory) {
  const PathResult p = shortest_path(paper_roadmap(), {{71, 42}, {95, 115}, 1.0});
  ASSERT_EQ(p.status, PathStatus::found);
  EXPECT_EQ(p.points.front(), Vec2(71, 42));
  EXPECT_EQ(p.points.back(), Vec2(95, 115));
  EXPECT_NEAR(p.length, 124.0, 0.15 * 124.0);
  EXPECT_LT(hausdorff(p.points, kPrinted), 7.0);  // measured 6.35 (docs/roadmap.md)
  EXPECT_GE(p.min_clearance, 1.0);
}

TEST(PaperSite, SimplifiedPathDropsTheMedialAxisZigZagButKeepsItsShape) {
  PathQuery q{{71, 42}, {95, 115}, 1.0};
  const PathResult simple = shortest_path(paper_roadmap(), q);
  q.simplify = false;
  const PathResult raw = shortest_path(paper_roadmap(), q);
  ASSERT_EQ(raw.status, PathStatus::found);
  EXPECT_LT(simple.points.size() * 4, raw.points.size());  // measured 66 -> 12 (docs/roadmap.md)
  EXPECT_LE(simple.length, raw.length);
  EXPECT_GT(simple.length, raw.length - 1.0);
  EXPECT_LT(hausdorff(simple.points, raw.points),
            0.5 + 1e-9);  // Douglas-Peucker tolerance = spacing / 4
  EXPECT_GE(simple.min_clearance, 1.0);
}

TEST(PaperSite, AlternativesAreLooplessAndOrderedByLength) {
  const auto paths = k_shortest_paths(paper_roadmap(), {{71, 42}, {95, 115}, 1.0}, 5);
  ASSERT_EQ(paths.size(), 5u);
  EXPECT_DOUBLE_EQ(paths[0].length,
                   shortest_path(paper_roadmap(), {{71, 42}, {95, 115}, 1.0}).length);
  for (std::size_t i = 0; i < paths.size(); ++i) {
    if (i > 0) {
      EXPECT_GE(paths[i].length, paths[i - 1].length);
    }
    for (std::size_t a = 0; a < paths[i].points.size(); ++a) {
      for (std::size_t b = a + 1; b < paths[i].points.size(); ++b) {
        ASSERT_NE(paths[i].points[a], paths[i].points[b]);
      }
    }
    EXPECT_EQ(paths[i].points.front(), Vec2(71, 42));
    EXPECT_EQ(paths[i].points.back(), Vec2(95, 115));
  }
}

TEST(PaperSite, AWiderBodyAvoidsTheCorridorBetweenTheBuildings) {
  // The corridor x = 72.5 has clearance 7.5: a body needing 7.6 goes around
  // (or cannot go at all); it never gets a path that uses an edge it cannot use.
  const PathResult p = shortest_path(paper_roadmap(), {{71, 42}, {95, 115}, 7.6});
  ASSERT_TRUE(p.status == PathStatus::found || p.status == PathStatus::unreachable ||
              p.status == PathStatus::start_unconnected);
  if (p.status == PathStatus::found) {
    EXPECT_GE(p.min_clearance, 7.6);
    EXPECT_GT(p.length, 140.0);
  }
}

}  // namespace
}  // namespace sitesim::planning
