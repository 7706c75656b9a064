// RouteTimeline (a scripted motion kept by its period) against the full
// expansion route_trajectory() sliced the way the runner slices it: on many
// seeded random routes, speeds, patterns, dwells and windows the windows must
// hold the same knots (times and points equal up to rounding).
#include "sitesim/planning/route_timeline.h"
#include "sitesim/planning/trajectory_window.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace sitesim::planning {
namespace {

RouteMotion random_motion(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> coord(0.0, 100.0), unit(0.0, 1.0);
  RouteMotion m;
  const int points = 2 + static_cast<int>(rng() % 4);
  for (int i = 0; i < points; ++i) {
    if (i > 0 && unit(rng) < 0.1)
      m.route.push_back(m.route.back());  // a zero-length leg
    else
      m.route.emplace_back(coord(rng), coord(rng));
  }
  m.speed = 0.2 + 20.0 * unit(rng);
  m.pattern = static_cast<MotionPattern>(rng() % 3);
  m.start = unit(rng) < 0.5 ? 0.0 : 200.0 * unit(rng);
  if (unit(rng) < 0.3) m.until = m.start + 1.0 + 3000.0 * unit(rng);
  m.dwell = unit(rng) < 0.5 ? 0.0 : 10.0 * unit(rng);
  return m;
}

void expect_same_knots(const Trajectory& got, const Trajectory& want, const std::string& what) {
  ASSERT_EQ(got.knots.size(), want.knots.size()) << what;
  for (std::size_t i = 0; i < got.knots.size(); ++i) {
    const Knot& a = got.knots[i];
    const Knot& b = want.knots[i];
    EXPECT_NEAR(a.t, b.t, 1e-9 * std::max(1.0, std::abs(b.t))) << what << " knot " << i;
    EXPECT_NEAR((a.p - b.p).norm(), 0.0, 1e-7) << what << " knot " << i;
  }
}

TEST(RouteTimeline, WindowsMatchTheSlicedFullExpansionOnRandomMotions) {
  std::mt19937_64 rng(20261216);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int c = 0; c < 400; ++c) {
    const RouteMotion m = random_motion(rng);
    const double horizon = 50.0 + 5000.0 * unit(rng);
    const Trajectory full = route_trajectory(m, horizon);
    const RouteTimeline periodic(m, horizon);
    for (int w = 0; w < 10; ++w) {
      const double t0 = -20.0 + (horizon + 40.0) * unit(rng);
      const double t1 = t0 + (unit(rng) < 0.2 ? 0.0 : 600.0 * unit(rng));
      // The reference slices the full expansion as the runner does (window(),
      // itself checked against a linear scan in trajectory_test.cpp);
      // RouteTimeline keeps only the period and never slices an expansion.
      expect_same_knots(periodic.window(t0, t1), window(full, t0, t1),
                        "case " + std::to_string(c) + " window [" + std::to_string(t0) + ", " +
                            std::to_string(t1) + "]");
      if (HasFatalFailure()) return;
    }
  }
}

TEST(RouteTimeline, TheWholeWindowIsTheFullExpansion) {
  std::mt19937_64 rng(7);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 200; ++c) {
    const RouteMotion m = random_motion(rng);
    expect_same_knots(RouteTimeline(m, 2000.0).window(-kInf, kInf), route_trajectory(m, 2000.0),
                      "case " + std::to_string(c));
    if (HasFatalFailure()) return;
  }
}

TEST(RouteTimeline, AWindowLateInALongHorizonHoldsOnlyItsOwnKnots) {
  // 1 s per pass over a 30-day horizon: 2.6 million knots expanded, a handful per window.
  const RouteMotion m{
      {Vec2(0, 0), Vec2(1, 0)}, 2.0, MotionPattern::back_and_forth, 0.0, std::nullopt, 0.0};
  const RouteTimeline periodic(m, 30.0 * 86400.0);
  EXPECT_DOUBLE_EQ(periodic.period(), 1.0);
  const Trajectory w = periodic.window(2'000'000.25, 2'000'010.25);
  ASSERT_EQ(w.knots.size(), 22u);  // the knot before, 20 half-passes inside, the knot after
  EXPECT_DOUBLE_EQ(w.knots.front().t, 2'000'000.0);
  EXPECT_NEAR(w.position(2'000'000.25).x(), 0.5, 1e-9);
  EXPECT_NEAR(w.position(2'000'000.75).x(), 0.5, 1e-9);
}

TEST(RouteTimeline, OnceDrivesItsRouteOnceAndStands) {
  const RouteMotion m{
      {Vec2(0, 0), Vec2(4, 0), Vec2(4, 3)}, 1.0, MotionPattern::once, 0.0, std::nullopt, 0.0};
  const Trajectory w = RouteTimeline(m, 1000.0).window(500.0, 600.0);
  ASSERT_EQ(w.knots.size(), 1u);  // only the last knot: standing at the end
  EXPECT_NEAR((w.knots[0].p - Vec2(4, 3)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace sitesim::planning
