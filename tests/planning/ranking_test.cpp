#include "sitesim/planning/ranking.h"

#include <gtest/gtest.h>

namespace sitesim::planning {
namespace {

TEST(Ranking, PutsConflictFreePathsFirstThenShorterOnes) {
  // A truck parked at (50, 0) sits on the direct path only.
  const MovingBody truck{"truck", 2.0, {{{0.0, Vec2(50, 0)}, {1000.0, Vec2(50, 0)}}}};
  const std::vector<WorkerPath> paths{
      WorkerPath({Vec2(0, 0), Vec2(100, 0)}),                              // blocked
      WorkerPath({Vec2(0, 0), Vec2(50, 30), Vec2(100, 0)}),                // free, longer
      WorkerPath({Vec2(0, 0), Vec2(0, 40), Vec2(100, 40), Vec2(100, 0)}),  // free, longest
  };
  const auto ranked = rank_paths(paths, {truck}, 0.5, 1.0, 0.0, {});
  ASSERT_EQ(ranked.size(), 3u);
  EXPECT_EQ(ranked[0].index, 1u);
  EXPECT_EQ(ranked[1].index, 2u);
  EXPECT_EQ(ranked[2].index, 0u);
  EXPECT_EQ(ranked[2].naive_conflicts, 1u);
  EXPECT_EQ(ranked[0].rank, 1u);
}

TEST(Ranking, ByLengthAloneIgnoresConflicts) {
  const MovingBody truck{"truck", 2.0, {{{0.0, Vec2(50, 0)}}}};
  const std::vector<WorkerPath> paths{WorkerPath({Vec2(0, 0), Vec2(50, 30), Vec2(100, 0)}),
                                      WorkerPath({Vec2(0, 0), Vec2(100, 0)})};
  const auto ranked = rank_paths(paths, {truck}, 0.5, 1.0, 0.0, {}, {RankKey::length});
  EXPECT_EQ(ranked[0].index, 1u);
}

}  // namespace
}  // namespace sitesim::planning
