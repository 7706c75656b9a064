#include "sitesim/planning/velocity_plan.h"

#include "sitesim/planning/moving_body.h"

#include "velocity_oracle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

namespace sitesim::planning {
namespace {

/// A body crossing the x axis at (50, 0) at t = 50, driving +y at speed V.
MovingBody crossing(double V, double radius) {
  return {"truck", radius, {{{0.0, Vec2(50, -50 * V)}, {100.0, Vec2(50, 50 * V)}}}};
}

TEST(VelocityPlan, WithoutBodiesWalksStraightThrough) {
  const WorkerPath path({Vec2(0, 0), Vec2(30, 0), Vec2(30, 40)});
  const VelocityPlan p = plan_velocity(path, {}, 0.5, 2.0, 5.0);
  EXPECT_EQ(p.status, PlanStatus::safe);
  EXPECT_DOUBLE_EQ(p.arrive, 5.0 + 35.0);
  EXPECT_DOUBLE_EQ(p.wait, 0.0);
  ASSERT_EQ(p.segments.size(), 1u);
}

TEST(VelocityPlan, ExactWaitsJustLongEnoughForACrossingBody) {
  for (double V : {0.5, 1.0, 2.0, 4.0}) {
    const WorkerPath path({Vec2(0, 0), Vec2(100, 0)});
    const double R = 0.5 + 2.0;
    const VelocityPlan p = plan_velocity(path, {crossing(V, 2.0)}, 0.5, 1.0, 0.0);
    ASSERT_EQ(p.status, PlanStatus::safe);
    // The top of the ellipse (s-50)^2 + V^2 (t-50)^2 < R^2 in t - s is R sqrt(1 + 1/V^2).
    EXPECT_NEAR(p.arrive, 100.0 + R * std::sqrt(1.0 + 1.0 / (V * V)), 1e-5) << "V=" << V;
    EXPECT_NEAR(p.wait, p.arrive - 100.0, 1e-9);
  }
}

TEST(VelocityPlan, PaperProcedureWaitsForTheWholeBoxAndArrivesNoEarlier) {
  for (double V : {0.5, 1.0, 2.0}) {
    const WorkerPath path({Vec2(0, 0), Vec2(100, 0)});
    const double R = 2.5;
    PlanOptions paper;
    paper.mode = PlanMode::paper;
    const VelocityPlan p = plan_velocity(path, {crossing(V, 2.0)}, 0.5, 1.0, 0.0, paper);
    const VelocityPlan e = plan_velocity(path, {crossing(V, 2.0)}, 0.5, 1.0, 0.0);
    ASSERT_EQ(p.status, PlanStatus::safe);
    EXPECT_NEAR(p.arrive, 100.0 + R + R / V, 1e-9);  // stop at s = 50 - R until t = 50 + R/V
    EXPECT_LE(e.arrive, p.arrive + 1e-9);
    ASSERT_EQ(p.segments.size(), 3u);
    EXPECT_EQ(p.segments[1].action, PlanAction::stop);
    EXPECT_NEAR(p.segments[1].s0, 50.0 - R, 1e-9);
  }
}

TEST(VelocityPlan, WorkerStartingInsideARegionIsUnavoidable) {
  const WorkerPath path({Vec2(0, 0), Vec2(50, 0)});
  const MovingBody body{
      "truck", 2.0, {{{0.0, Vec2(0, 1)}, {20.0, Vec2(0, 41)}}}};  // leaves upwards
  const VelocityPlan p = plan_velocity(path, {body}, 0.5, 1.0, 0.0);
  EXPECT_EQ(p.status, PlanStatus::unavoidable);
  // The least exposure: leave at once (walking away along x beats waiting in place).
  const SafetyReport r = evaluate_safety(plan_trajectory(path, p), 0.5, {body}, 0.0);
  EXPECT_GT(r.exposure, 0.0);
  EXPECT_LT(r.exposure, 2.0);
}

TEST(VelocityPlan, BodyParkedOnThePathForeverIsUnavoidable) {
  const WorkerPath path({Vec2(0, 0), Vec2(50, 0)});
  const MovingBody body{"parked", 2.0, {{{0.0, Vec2(25, 0)}}}};
  const VelocityPlan p = plan_velocity(path, {body}, 0.5, 1.0, 0.0);
  EXPECT_EQ(p.status, PlanStatus::unavoidable);
  // Waiting never helps, so the least exposure walks through: a finite plan
  // whose one residual conflict lasts the crossing of the disk, 2 R / v = 5 s.
  ASSERT_TRUE(std::isfinite(p.arrive));
  EXPECT_DOUBLE_EQ(p.arrive, 50.0);
  const SafetyReport r = evaluate_safety(plan_trajectory(path, p), 0.5, {body}, 0.0);
  ASSERT_EQ(r.conflicts.size(), 1u);
  EXPECT_NEAR(r.exposure, 5.0, 1e-6);  // the evaluator's threshold is R (1 - 1e-9)
}

// Without the fallback search (a caller that will plan again with a longer
// horizon) an unavoidable trip comes back as the naive walk. Here a truck
// crosses the path early (waiting for it lowers the exposure) and another is
// parked on it for good (no safe plan): the fallback waits, the option does not.
TEST(VelocityPlan, WithoutTheFallbackAnUnavoidableTripIsTheNaiveWalk) {
  const WorkerPath path({Vec2(0, 0), Vec2(100, 0)});
  const MovingBody crossing_truck{"crossing", 2.0, {{{0.0, Vec2(20, -20)}, {40.0, Vec2(20, 20)}}}};
  const MovingBody parked{"parked", 2.0, {{{0.0, Vec2(90, 0)}}}};
  PlanOptions no_fallback;
  no_fallback.least_exposure = false;
  const VelocityPlan p = plan_velocity(path, {crossing_truck, parked}, 0.5, 1.0, 0.0, no_fallback);
  EXPECT_EQ(p.status, PlanStatus::unavoidable);
  EXPECT_DOUBLE_EQ(p.wait, 0.0);
  EXPECT_DOUBLE_EQ(p.arrive, 100.0);
  const VelocityPlan f = plan_velocity(path, {crossing_truck, parked}, 0.5, 1.0, 0.0);
  EXPECT_EQ(f.status, PlanStatus::unavoidable);
  EXPECT_GT(f.wait, 0.0);
  // A safe trip is unaffected by the option.
  const VelocityPlan q = plan_velocity(path, {crossing_truck}, 0.5, 1.0, 0.0, no_fallback);
  EXPECT_EQ(q.status, PlanStatus::safe);
  EXPECT_GT(q.wait, 0.0);
}

// A truck parked on the path for good makes the trip unavoidable; two shuttles
// crossing the path at s = 10 and s = 80, out of phase, leave no single start
// wait that misses both. The least-exposure plan avoids both shuttles (it stops
// before each) and only walks past the parked truck: exposure 2 sqrt(R^2 - 0.5^2).
TEST(VelocityPlan, LeastExposurePlanStopsMidPathToAvoidAllButTheBlockingBody) {
  auto shuttle = [](double x, double start, const char* id) {
    RouteMotion m{
        {Vec2(x, -20), Vec2(x, 20)}, 10.0, MotionPattern::back_and_forth, start, std::nullopt, 0.0};
    return MovingBody{id, 1.0, route_trajectory(m, 600.0)};
  };
  const WorkerPath path({Vec2(0, 0), Vec2(100, 0)});
  const std::vector<MovingBody> bodies{
      {"parked", 1.0, {{{0.0, Vec2(50, 0.5)}}}}, shuttle(10.0, 0.0, "a"), shuttle(80.0, 0.5, "b")};
  const VelocityPlan p = plan_velocity(path, bodies, 0.5, 1.0, 0.0, {PlanMode::exact, 0.0, 200.0});
  EXPECT_EQ(p.status, PlanStatus::unavoidable);
  const SafetyReport r = evaluate_safety(plan_trajectory(path, p), 0.5, bodies, 0.0);
  ASSERT_EQ(r.conflicts.size(), 1u);
  EXPECT_EQ(r.conflicts[0].body, 0u);
  EXPECT_NEAR(r.exposure, 2.0 * std::sqrt(1.5 * 1.5 - 0.25), 1e-6);
  int mid_path_stops = 0;
  for (const PlanSegment& seg : p.segments)
    mid_path_stops += seg.action == PlanAction::stop && seg.s0 > 20.0;
  EXPECT_GE(mid_path_stops, 1);
  EXPECT_LE(p.arrive, 200.0);
}

TEST(VelocityPlan, TruckThatDrivesOntoThePathAndParksGivesAFiniteLeastExposurePlan) {
  // scenarios/suites/regression/parked_truck_unavoidable.yaml: (50, 10) -> (50, 12)
  // in 1 s, then parked 2 m off the path y = 10; R = 0.5 + 2.5 + 1 = 4, so every
  // pass is within R for |x - 50| < sqrt(12): exposure 2 sqrt(12) at 1 m/s.
  const WorkerPath path({Vec2(10, 10), Vec2(90, 10)});
  const MovingBody truck{"truck", 2.5, {{{0.0, Vec2(50, 10)}, {1.0, Vec2(50, 12)}}}};
  for (double horizon : {3680.0, std::numeric_limits<double>::infinity()}) {
    PlanOptions o;
    o.safety_buffer = 1.0;
    o.horizon = horizon;
    const VelocityPlan p = plan_velocity(path, {truck}, 0.5, 1.0, 0.0, o);
    EXPECT_EQ(p.status, PlanStatus::unavoidable);
    ASSERT_TRUE(std::isfinite(p.arrive)) << horizon;
    EXPECT_LE(p.arrive, 3680.0);
    const SafetyReport r = evaluate_safety(plan_trajectory(path, p), 0.5, {truck}, 1.0);
    ASSERT_EQ(r.conflicts.size(), 1u);
    EXPECT_NEAR(r.exposure, 2.0 * std::sqrt(12.0), 1e-6);
  }
}

TEST(VelocityPlan, BodyParkedOnThePathUntilLaterMakesTheWorkerWait) {
  const WorkerPath path({Vec2(0, 0), Vec2(50, 0)});
  // Parked across the path until t = 40, then drives off upwards at 1 u/s.
  const MovingBody body{"truck", 2.0, {{{40.0, Vec2(25, 0)}, {80.0, Vec2(25, 40)}}}};
  const VelocityPlan p = plan_velocity(path, {body}, 0.5, 1.0, 0.0);
  ASSERT_EQ(p.status, PlanStatus::safe);
  // In (s, t) the moving part is the disk (s-25)^2 + (t-40)^2 < 2.5^2 above the
  // band; the MOVE line t = c + s clears it for c >= 15 + 2.5 sqrt(2).
  EXPECT_NEAR(p.arrive, 50.0 + 15.0 + 2.5 * std::sqrt(2.0), 1e-5);
  EXPECT_GT(p.wait, 0.0);
}

TEST(VelocityPlan, PlanTrajectoryHasAKnotAtEveryPathVertex) {
  const WorkerPath path({Vec2(0, 0), Vec2(3, 0), Vec2(3, 4)});
  const VelocityPlan p = plan_from_levels(path, 1.0, {0.0, 5.0}, {1.0});
  const Trajectory tr = plan_trajectory(path, p);
  EXPECT_NEAR((tr.position(1.0) - Vec2(1, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((tr.position(4.0) - Vec2(1, 0)).norm(), 0.0, 1e-12);  // stopped
  EXPECT_NEAR((tr.position(8.0) - Vec2(3, 0)).norm(), 0.0, 1e-12);  // at the corner
  EXPECT_NEAR((tr.position(10.0) - Vec2(3, 2)).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(p.wait, 5.0);
  EXPECT_DOUBLE_EQ(p.arrive, 12.0);
}

// Found by fuzzing the planner: two stops 2e-14 apart late in a trip left a
// MOVE between them too short to take representable time (t0 + ds / v == t0),
// a segment without duration against the plan's contract. Each case: the
// sliver between two stops, and the sliver between the last stop and the goal.
TEST(VelocityPlan, MovesTooShortForTheClockAreNotSegments) {
  const WorkerPath path({Vec2(0, 0), Vec2(4, 0)});
  const double v = 3.0;
  const std::vector<std::vector<double>> stop_sets{
      {1.0, 1.0 + 2e-14}, {1.0, 4.0 - 2e-14}, {4.0 - 2e-14}};
  for (const auto& stops : stop_sets) {
    std::vector<double> levels{350.0};
    for (std::size_t i = 0; i < stops.size(); ++i) levels.push_back(levels.back() + 7.0);
    const VelocityPlan p = plan_from_levels(path, v, levels, stops);
    ASSERT_FALSE(p.segments.empty());
    double s = 0.0, t = p.depart;
    for (const PlanSegment& seg : p.segments) {
      EXPECT_GT(seg.t1, seg.t0) << stops.back();
      EXPECT_EQ(seg.s0, s);
      EXPECT_EQ(seg.t0, t);
      if (seg.action == PlanAction::move) {
        EXPECT_NEAR(seg.s1 - seg.s0, v * (seg.t1 - seg.t0), 1e-9);
      } else {
        EXPECT_EQ(seg.s1, seg.s0);
      }
      s = seg.s1;
      t = seg.t1;
    }
    EXPECT_EQ(s, path.length());
    EXPECT_NEAR(t, p.arrive, 1e-9);
    EXPECT_NEAR(p.arrive, levels.back() + path.length() / v, 1e-9);
  }
}

TEST(VelocityPlan, EmptyPathIsUnreachable) {
  EXPECT_EQ(plan_velocity(WorkerPath{}, {}, 0.5, 1.0, 0.0).status, PlanStatus::unreachable);
}

/// A dense random scene for the fallback tests: a 2-segment path among five
/// back-and-forth bodies on a 20 x 20 site, with a horizon only 15 s past
/// the naive arrival, so that most trips are unavoidable.
struct DenseScene {
  WorkerPath path;
  std::vector<MovingBody> bodies;
  double v = 1.2, depart = 1.0, horizon = 0.0;
};

DenseScene dense_scene(std::mt19937& rng) {
  std::uniform_real_distribution<double> xy(0.0, 20.0), sp(0.5, 2.5), u(0.0, 1.0);
  DenseScene sc{
      WorkerPath({Vec2(xy(rng), xy(rng)), Vec2(xy(rng), xy(rng)), Vec2(xy(rng), xy(rng))}), {}};
  for (int b = 0; b < 5; ++b) {
    RouteMotion m{{Vec2(xy(rng), xy(rng)), Vec2(xy(rng), xy(rng))},
                  sp(rng),
                  MotionPattern::back_and_forth,
                  2.0 * u(rng),
                  std::nullopt,
                  0.0};
    sc.bodies.push_back({"b" + std::to_string(b), 1.0 + u(rng), route_trajectory(m, 300.0)});
  }
  sc.horizon = sc.depart + sc.path.length() / sc.v + 15.0;
  return sc;
}

// Unavoidable trips: the least-exposure plan is scored on the exact regions;
// its exposure as the independent evaluator measures it must not exceed the
// naive walk's (always a candidate), and must often be lower (a scorer that
// got exposure wrong would keep the naive walk or pick a worse plan). Random
// dense scenes with a horizon so short that most trips are unavoidable.
TEST(VelocityPlan, LeastExposurePlanIsNoWorseThanTheNaiveWalk) {
  std::mt19937 rng(91);
  int unavoidable = 0, improved = 0;
  for (int i = 0; i < 150; ++i) {
    const DenseScene sc = dense_scene(rng);
    const WorkerPath& path = sc.path;
    const std::vector<MovingBody>& bodies = sc.bodies;
    const double v = sc.v, depart = sc.depart, horizon = sc.horizon;
    const VelocityPlan p =
        plan_velocity(path, bodies, 0.5, v, depart, {PlanMode::exact, 0.0, horizon});
    if (p.status != PlanStatus::unavoidable) continue;
    ++unavoidable;
    auto exposure = [&](const VelocityPlan& q) {
      return evaluate_safety(plan_trajectory(path, q), 0.5, bodies, 0.0).exposure;
    };
    const double got = exposure(p), naive = exposure(naive_plan(path, v, depart));
    EXPECT_LE(got, naive + 1e-6) << "instance " << i;
    improved += got < naive - 1e-6;
    EXPECT_LE(p.arrive, horizon + 1e-9) << "instance " << i;
  }
  EXPECT_GT(unavoidable, 30);
  EXPECT_GT(improved, 5);
}

// How far the fallback heuristic is from the least exposure over all plans
// (measured by the grid oracle, dt = 0.05 s) on the same kind of dense scenes:
// a quality guard, not an optimality proof. Measured when written: 92
// unavoidable trips, 51 within 0.1 s of the grid minimum, mean gap 0.32 s,
// worst 2.34 s.
TEST(VelocityPlan, LeastExposureHeuristicStaysNearTheGridMinimum) {
  std::mt19937 rng(91);
  int unavoidable = 0, close = 0;
  double worst = 0.0, total = 0.0;
  for (int i = 0; i < 150; ++i) {
    const DenseScene sc = dense_scene(rng);
    const WorkerPath& path = sc.path;
    const std::vector<MovingBody>& bodies = sc.bodies;
    const double v = sc.v, depart = sc.depart, horizon = sc.horizon;
    const VelocityPlan p =
        plan_velocity(path, bodies, 0.5, v, depart, {PlanMode::exact, 0.0, horizon});
    if (p.status != PlanStatus::unavoidable) continue;
    ++unavoidable;
    const double got = evaluate_safety(plan_trajectory(path, p), 0.5, bodies, 0.0).exposure;
    const double grid =
        oracle::grid_min_exposure({path, bodies, 0.5, v, depart, 0.0}, 0.05, horizon);
    const double gap = std::max(0.0, got - grid);
    worst = std::max(worst, gap);
    total += gap;
    close += gap <= 0.1;
  }
  std::printf(
      "least exposure vs grid minimum: %d trips, %d within 0.1 s, mean gap %.3f s, worst %.3f s\n",
      unavoidable, close, total / unavoidable, worst);
  ASSERT_GT(unavoidable, 50);
  EXPECT_LE(worst, 3.0);
  EXPECT_LE(total / unavoidable, 0.5);
  EXPECT_GE(close, unavoidable * 45 / 100);
}

}  // namespace
}  // namespace sitesim::planning
