#include "sitesim/planning/safety.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace sitesim::planning {
namespace {

TEST(Safety, WorkerPassingAParkedBodyHasTheClosedFormConflict) {
  const WorkerPath path({Vec2(0, 0), Vec2(100, 0)});
  const Trajectory worker = naive_trajectory(path, 2.0, 0.0);
  const MovingBody body{"parked", 2.0, {{{0.0, Vec2(50, 1.5)}}}};
  const SafetyReport r = evaluate_safety(worker, 0.5, {body}, 0.5);
  ASSERT_EQ(r.conflicts.size(), 1u);
  const Conflict& c = r.conflicts[0];
  const double half = std::sqrt(9.0 - 2.25);  // R = 3, offset 1.5
  EXPECT_NEAR(c.begin, (50.0 - half) / 2.0, 1e-6);
  EXPECT_NEAR(c.end, (50.0 + half) / 2.0, 1e-6);
  EXPECT_NEAR(c.min_separation, 1.5, 1e-9);
  EXPECT_NEAR(c.at.x(), 50.0, 1e-9);
  // TTC: from separation 3 to contact 2.5 along x at 2 u/s.
  ASSERT_TRUE(c.ttc);
  EXPECT_NEAR(*c.ttc, (half - std::sqrt(2.5 * 2.5 - 2.25)) / 2.0, 1e-6);
  EXPECT_FALSE(c.pet);  // a parked body has no path to cross
  EXPECT_NEAR(r.exposure, half, 1e-6);
}

TEST(Safety, CrossingPathsGivePostEncroachmentTime) {
  const WorkerPath path({Vec2(0, 0), Vec2(100, 0)});
  const Trajectory worker = naive_trajectory(path, 1.0, 0.0);  // at x = 50 at t = 50
  const MovingBody body{
      "truck", 2.0, {{{0.0, Vec2(50, -51)}, {102.0, Vec2(50, 51)}}}};  // at y = 0 at t = 51
  const SafetyReport r = evaluate_safety(worker, 0.5, {body}, 0.0);
  ASSERT_EQ(r.conflicts.size(), 1u);
  ASSERT_TRUE(r.conflicts[0].pet);
  EXPECT_NEAR(*r.conflicts[0].pet, 1.0, 1e-9);
}

TEST(Safety, SeparatingBodiesHaveNoTimeToCollision) {
  const WorkerPath path({Vec2(0, 0), Vec2(10, 0)});
  const Trajectory worker = naive_trajectory(path, 1.0, 0.0);
  const MovingBody body{
      "away", 1.0, {{{0.0, Vec2(0, 1)}, {10.0, Vec2(0, 11)}}}};  // starts in conflict, leaves
  const SafetyReport r = evaluate_safety(worker, 0.5, {body}, 1.0);
  ASSERT_EQ(r.conflicts.size(), 1u);
  EXPECT_NEAR(r.conflicts[0].begin, 0.0, 1e-12);
  ASSERT_TRUE(r.conflicts[0].ttc);
  EXPECT_EQ(*r.conflicts[0].ttc, 0.0);  // already touching at onset (separation 1 < 1.5)
}

TEST(Safety, AgreesWithBruteForceSamplingOnRandomTrajectories) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> xy(0.0, 20.0), sp(0.5, 2.5), rad(0.5, 2.0);
  int with_conflicts = 0;
  for (int i = 0; i < 200; ++i) {
    const WorkerPath path({Vec2(xy(rng), xy(rng)), Vec2(xy(rng), xy(rng)), Vec2(xy(rng), xy(rng))});
    const Trajectory worker = naive_trajectory(path, sp(rng), 0.0);
    RouteMotion m{{Vec2(xy(rng), xy(rng)), Vec2(xy(rng), xy(rng))},
                  sp(rng),
                  MotionPattern::back_and_forth,
                  0.0,
                  std::nullopt,
                  0.0};
    const MovingBody body{"b", rad(rng), route_trajectory(m, 100.0)};
    const SafetyReport r = evaluate_safety(worker, 0.5, {body}, 0.0);
    const double R = 0.5 + body.radius;
    const double dt = 1e-3;
    double exposure = 0.0, dmin = INFINITY;
    for (double t = worker.start_time(); t + dt / 2 < worker.end_time(); t += dt) {
      const double d = (worker.position(t + dt / 2) - body.trajectory.position(t + dt / 2)).norm();
      exposure += d < R ? dt : 0.0;
      dmin = std::min(dmin, d);
    }
    EXPECT_NEAR(r.exposure, exposure, 0.01 + 2e-3 * static_cast<double>(r.conflicts.size()))
        << "case " << i;
    EXPECT_LE(r.bodies[0].min_separation, dmin + 1e-9);
    EXPECT_GE(r.bodies[0].min_separation, dmin - 5e-3);
    with_conflicts += !r.conflicts.empty();
  }
  EXPECT_GT(with_conflicts, 20);
}

// evaluate_conflicts skips bodies by bounding box; its conflicts and exposure
// must be those of the full evaluation, on scenes where most bodies are far
// away and some pass close (several bodies, the culling's both outcomes).
TEST(Safety, ConflictsOnlyEvaluationEqualsTheFullOne) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> xy(0.0, 60.0), sp(0.5, 2.5), rad(0.5, 2.0);
  int culled_scenes = 0, conflicts = 0;
  for (int i = 0; i < 200; ++i) {
    const WorkerPath path({Vec2(xy(rng), xy(rng)), Vec2(xy(rng), xy(rng)), Vec2(xy(rng), xy(rng))});
    const Trajectory worker = naive_trajectory(path, sp(rng), 3.0);
    std::vector<MovingBody> bodies;
    for (int b = 0; b < 6; ++b) {
      RouteMotion m{{Vec2(xy(rng), xy(rng)), Vec2(xy(rng), xy(rng))},
                    sp(rng),
                    MotionPattern::back_and_forth,
                    0.0,
                    std::nullopt,
                    0.0};
      bodies.push_back({"b" + std::to_string(b), rad(rng), route_trajectory(m, 200.0)});
    }
    const SafetyReport full = evaluate_safety(worker, 0.5, bodies, 0.2);
    const SafetyReport fast = evaluate_conflicts(worker, 0.5, bodies, 0.2);
    ASSERT_EQ(fast.conflicts.size(), full.conflicts.size()) << "case " << i;
    for (std::size_t k = 0; k < full.conflicts.size(); ++k) {
      EXPECT_EQ(fast.conflicts[k].body, full.conflicts[k].body);
      EXPECT_EQ(fast.conflicts[k].begin, full.conflicts[k].begin);
      EXPECT_EQ(fast.conflicts[k].end, full.conflicts[k].end);
    }
    EXPECT_EQ(fast.exposure, full.exposure) << "case " << i;
    EXPECT_TRUE(fast.bodies.empty());
    std::size_t touched = 0;
    for (const BodySafety& b : full.bodies) touched += b.conflicts > 0;
    culled_scenes += touched < bodies.size();
    conflicts += static_cast<int>(full.conflicts.size());
  }
  EXPECT_GT(conflicts, 30);
  EXPECT_GT(culled_scenes, 100);
}

// The screen per time slice: long trips through traffic that crosses the
// worker's area at other times (whole-trip boxes overlap, slices do not),
// disks and boxes, bodies that jump (two knots at one time, also on a slice
// cut): the conflicts and exposure stay those of the full evaluation.
TEST(Safety, SliceScreenKeepsEveryConflict) {
  std::mt19937 rng(1313);
  std::uniform_real_distribution<double> xy(0.0, 80.0), sp(1.0, 4.0), rad(0.5, 2.0);
  int conflicts = 0, near_but_clear = 0;
  for (int i = 0; i < 60; ++i) {
    const WorkerPath path({Vec2(xy(rng), xy(rng)), Vec2(xy(rng), xy(rng)), Vec2(xy(rng), xy(rng)),
                           Vec2(xy(rng), xy(rng))});
    const Trajectory worker = naive_trajectory(path, 1.3, 4.0 * (i % 3));
    std::vector<MovingBody> bodies;
    for (int b = 0; b < 12; ++b) {
      RouteMotion m{{Vec2(xy(rng), xy(rng)), Vec2(xy(rng), xy(rng))},
                    sp(rng),
                    MotionPattern::back_and_forth,
                    20.0 * (b % 4),
                    std::nullopt,
                    0.0};
      MovingBody body{"b" + std::to_string(b), rad(rng), route_trajectory(m, 400.0)};
      if (b % 3 == 1) body.box = BoxFootprint{3.0, 1.5};
      if (b % 4 == 2) {
        // A jump at a time the worker walks (a slice cut falls on some).
        const double t = worker.start_time() + 4.0 * (1 + b % 5);
        // Cut there, jump to another place, drive on from it.
        auto& k = body.trajectory.knots;
        const Vec2 p = body.trajectory.position(t), q(xy(rng), xy(rng));
        while (!k.empty() && k.back().t >= t) k.pop_back();
        k.push_back({t, p});
        k.push_back({t, q});
        k.push_back({t + 30.0, q + Vec2(40.0, -20.0)});
      }
      bodies.push_back(std::move(body));
    }
    const SafetyReport full = evaluate_safety(worker, 0.5, bodies, 0.3);
    const SafetyReport fast = evaluate_conflicts(worker, 0.5, bodies, 0.3);
    ASSERT_EQ(fast.conflicts.size(), full.conflicts.size()) << "case " << i;
    for (std::size_t k = 0; k < full.conflicts.size(); ++k) {
      EXPECT_EQ(fast.conflicts[k].body, full.conflicts[k].body);
      EXPECT_EQ(fast.conflicts[k].begin, full.conflicts[k].begin);
      EXPECT_EQ(fast.conflicts[k].end, full.conflicts[k].end);
    }
    EXPECT_EQ(fast.exposure, full.exposure) << "case " << i;
    for (const BodySafety& b : full.bodies)
      near_but_clear += b.conflicts == 0 && b.min_separation < 10.0;
    conflicts += static_cast<int>(full.conflicts.size());
  }
  EXPECT_GT(conflicts, 30);
  EXPECT_GT(near_but_clear, 30);
}

// A body that jumps (two knots at one time): the motion up to the jump is that
// of the piece before it, and the evaluator agrees with sampling. Here the
// body walks beside the worker (separation 1 < R = 2) until t = 5, then jumps
// far away, then jumps back onto the path at t = 8, in the worker's way.
TEST(Safety, JumpsSplitTheMotionAtTheirTime) {
  const WorkerPath path({Vec2(0, 4), Vec2(12, 4)});
  const Trajectory worker = naive_trajectory(path, 1.0, 0.0);
  const MovingBody body{"jumper",
                        1.5,
                        {{{0.0, Vec2(0, 5)},
                          {5.0, Vec2(5, 5)},
                          {5.0, Vec2(50, -20)},
                          {8.0, Vec2(50, -20)},
                          {8.0, Vec2(9, 4)},
                          {20.0, Vec2(9, 4)}}}};
  const SafetyReport r = evaluate_safety(worker, 0.5, {body}, 0.0);
  ASSERT_EQ(r.conflicts.size(), 2u);
  EXPECT_NEAR(r.conflicts[0].begin, 0.0, 1e-9);
  EXPECT_NEAR(r.conflicts[0].end, 5.0, 1e-9);
  EXPECT_NEAR(r.conflicts[1].begin, 8.0, 1e-9);  // it lands 1 m ahead of the worker
  EXPECT_NEAR(r.conflicts[1].end, 11.0, 1e-6);   // and the worker walks through: |x - 9| < 2
  EXPECT_NEAR(r.exposure, 8.0, 1e-6);
  double sampled = 0.0;
  for (double t = 0.0005; t < 12.0; t += 0.001) {
    sampled += (worker.position(t) - body.trajectory.position(t)).norm() < 2.0 ? 0.001 : 0.0;
  }
  EXPECT_NEAR(r.exposure, sampled, 0.01);
}

}  // namespace
}  // namespace sitesim::planning
