#include "sitesim/planning/moving_body.h"
#include "sitesim/planning/trajectory_window.h"

#include <gtest/gtest.h>

#include <random>

namespace sitesim::planning {
namespace {

constexpr double kTol = 1e-9;

TEST(Trajectory, InterpolatesBetweenKnotsAndClampsOutside) {
  Trajectory tr{{{2.0, Vec2(0, 0)}, {4.0, Vec2(10, 0)}}};
  EXPECT_NEAR(tr.position(3.0).x(), 5.0, kTol);
  EXPECT_NEAR(tr.position(-5.0).x(), 0.0, kTol);
  EXPECT_NEAR(tr.position(100.0).x(), 10.0, kTol);
  EXPECT_NEAR(tr.velocity(3.0).x(), 5.0, kTol);
  EXPECT_NEAR(tr.velocity(5.0).norm(), 0.0, kTol);
}

TEST(Trajectory, AJumpHasHappenedAtItsOwnTimeAlsoAtTheFirstKnot) {
  // Two knots at one time are a jump; at that time the later position holds,
  // at the first knot's time as at any other, and the motion leading up to a
  // jump is that of the piece before it.
  const Trajectory tr{{{0.0, Vec2(0, 0)},
                       {0.0, Vec2(5, 5)},
                       {2.0, Vec2(7, 5)},
                       {2.0, Vec2(0, 9)},
                       {4.0, Vec2(0, 9)}}};
  EXPECT_EQ(tr.position(-1.0), Vec2(0, 0));
  EXPECT_EQ(tr.position(0.0), Vec2(5, 5));
  EXPECT_EQ(tr.position(1.0), Vec2(6, 5));
  EXPECT_EQ(tr.position(2.0), Vec2(0, 9));
  EXPECT_EQ(tr.velocity(1.999), Vec2(1, 0));
  EXPECT_EQ(tr.velocity(2.0), Vec2(0, 0));
}

TEST(WorkerPath, DropsRepeatedPointsAndMeasuresArcLength) {
  WorkerPath path({Vec2(0, 0), Vec2(3, 0), Vec2(3, 0), Vec2(3, 4)});
  ASSERT_EQ(path.segment_count(), 2u);
  EXPECT_NEAR(path.length(), 7.0, kTol);
  EXPECT_NEAR(path.position(5.0).y(), 2.0, kTol);
  EXPECT_EQ(path.segment_at(5.0), 1u);
  EXPECT_NEAR(path.position(99.0).y(), 4.0, kTol);
}

TEST(RouteTrajectory, BackAndForthStandsAtStartUntilItDeparts) {
  RouteMotion m{
      {Vec2(0, 0), Vec2(10, 0)}, 2.0, MotionPattern::back_and_forth, 3.0, std::nullopt, 0.0};
  const Trajectory tr = route_trajectory(m, 100.0);
  EXPECT_NEAR(tr.position(1.0).x(), 0.0, kTol);
  EXPECT_NEAR(tr.position(3.0 + 2.5).x(), 5.0, kTol);   // out
  EXPECT_NEAR(tr.position(3.0 + 7.5).x(), 5.0, kTol);   // back
  EXPECT_NEAR(tr.position(3.0 + 10.0).x(), 0.0, kTol);  // home again
  EXPECT_NEAR(tr.position(3.0 + 12.5).x(), 5.0, kTol);  // and out again
  EXPECT_NEAR(tr.end_time(), 100.0, kTol);
}

TEST(RouteTrajectory, DwellsAtEveryWaypointAndStopsAtUntil) {
  RouteMotion m{{Vec2(0, 0), Vec2(4, 0), Vec2(4, 4)}, 1.0, MotionPattern::once, 0.0, 6.0, 1.0};
  const Trajectory tr = route_trajectory(m, 100.0);
  EXPECT_NEAR(tr.position(4.5).x(), 4.0, kTol);  // dwelling at (4, 0)
  EXPECT_NEAR(tr.position(5.5).y(), 0.5, kTol);
  EXPECT_NEAR(tr.position(50.0).y(), 1.0, kTol);  // stopped where it was at until = 6
}

TEST(RouteTrajectory, LoopClosesTheRouteAndSkipsZeroLengthLegs) {
  RouteMotion m{{Vec2(0, 0), Vec2(0, 0), Vec2(3, 0), Vec2(3, 4)},
                1.0,
                MotionPattern::loop,
                0.0,
                std::nullopt,
                0.0};
  const Trajectory tr = route_trajectory(m, 30.0);
  EXPECT_NEAR(tr.position(3.0).x(), 3.0, kTol);
  EXPECT_NEAR(tr.position(12.0).norm(), 0.0, kTol);  // 3 + 4 + 5: back at the start
  EXPECT_NEAR(tr.position(13.0).x(), 1.0, kTol);
}

TEST(RouteTrajectory, ASinglePointRouteStandsStill) {
  RouteMotion m{
      {Vec2(1, 2), Vec2(1, 2)}, 1.0, MotionPattern::back_and_forth, 0.0, std::nullopt, 0.0};
  const Trajectory tr = route_trajectory(m, 30.0);
  EXPECT_NEAR((tr.position(17.0) - Vec2(1, 2)).norm(), 0.0, kTol);
}

// window() against its definition by a linear scan (the knots in [t0, t1],
// the last before t0, the first after t1) on seeded random trajectories with
// repeated times, and the same motion to the bit inside the window.
TEST(Trajectory, WindowKeepsTheKnotsInsideAndOneEitherSide) {
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int c = 0; c < 500; ++c) {
    Trajectory tr;
    double t = 100.0 * unit(rng);
    const int n = static_cast<int>(rng() % 12);
    for (int i = 0; i < n; ++i) {
      if (unit(rng) > 0.2) t += 50.0 * unit(rng);  // some knots share a time (a jump)
      tr.knots.push_back({t, Vec2(100.0 * unit(rng), 100.0 * unit(rng))});
    }
    const double t0 = 700.0 * unit(rng) - 50.0, t1 = t0 + 200.0 * unit(rng);
    std::size_t first = tr.knots.size(), last = 0;
    for (std::size_t i = 0; i < tr.knots.size(); ++i) {
      const bool before = tr.knots[i].t<t0, after = tr.knots[i].t> t1;
      const bool next_in = i + 1 < tr.knots.size() && tr.knots[i + 1].t >= t0;
      const bool prev_in = i > 0 && tr.knots[i - 1].t <= t1;
      const bool keep = (!before && !after) || (before && (next_in || i + 1 == tr.knots.size())) ||
                        (after && (prev_in || i == 0));
      if (keep) first = std::min(first, i), last = std::max(last, i);
    }
    const Trajectory w = window(tr, t0, t1);
    const std::size_t want = first <= last && first < tr.knots.size() ? last - first + 1 : 0;
    ASSERT_EQ(w.knots.size(), want) << "case " << c;
    for (std::size_t i = 0; i < w.knots.size(); ++i) {
      EXPECT_EQ(w.knots[i].t, tr.knots[first + i].t);
      EXPECT_EQ(w.knots[i].p, tr.knots[first + i].p);
    }
    for (int k = 0; k <= 20; ++k) {
      const double at = t0 + (t1 - t0) * k / 20.0;
      EXPECT_EQ(w.position(at), tr.position(at)) << "case " << c << " t " << at;
    }
  }
}

TEST(MovingBody, WindowTakesTheBoxHeadingFromTheWholeMotion) {
  // Driving +y until 10, standing after: a window from 20 on holds only
  // standing knots, yet its heading is the last travel's.
  MovingBody b{"b",
               0.0,
               {{{0.0, Vec2(0, 0)}, {10.0, Vec2(0, 10)}, {30.0, Vec2(0, 10)}, {40.0, Vec2(0, 10)}}},
               BoxFootprint{4.0, 2.0}};
  const MovingBody w = window(b, 35.0, 36.0);
  ASSERT_TRUE(w.initial_heading);
  EXPECT_NEAR((*w.initial_heading - body_heading(b, 35.0)).norm(), 0.0, kTol);
  EXPECT_EQ(w.trajectory.knots.size(), 2u);
}

}  // namespace
}  // namespace sitesim::planning
