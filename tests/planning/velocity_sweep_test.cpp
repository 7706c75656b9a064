// The exact s-sweep planner (sweep_levels) against the grid oracles and
// closed-form hand-made cases.
#include "sitesim/planning/forbidden_region.h"
#include "sitesim/planning/safety.h"
#include "sitesim/planning/velocity_plan.h"
#include "velocity_internal.h"

#include "box_oracle.h"
#include "velocity_oracle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <random>
#include <utility>
#include <vector>

namespace sitesim::planning {
namespace {

using namespace oracle;

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Planned {
  std::optional<VelocityPlan> sweep;
};

Planned plan_sweep(const WorkerPath& path, const std::vector<MovingBody>& bodies, double rw,
                   double v, double depart, double buffer, double horizon = kInf) {
  const std::vector<RegionPiece> pieces =
      forbidden_regions(path, bodies, {rw, buffer, v, depart, horizon});
  Planned out;
  if (const auto s = detail::sweep_levels(pieces, path.length(), v, depart, horizon)) {
    out.sweep = plan_from_levels(path, v, s->levels, s->stops);
  }
  return out;
}

bool evaluator_clean(const WorkerPath& path, const VelocityPlan& p, double rw,
                     const std::vector<MovingBody>& bodies, double buffer) {
  return evaluate_safety(plan_trajectory(path, p), rw, bodies, buffer).conflicts.empty();
}

struct Tally {
  int instances = 0, planned = 0, waited = 0;
};

void run_oracle(unsigned seed, int count, Tally& tally) {
  std::mt19937 rng(seed);
  const double dt = 0.1;
  for (int i = 0; i < count; ++i) {
    const Instance in = random_instance(rng);
    const Planned r = plan_sweep(in.path, in.bodies, in.rw, in.v, in.depart, in.buffer);
    ++tally.instances;
    const double until = in.depart + in.path.length() / in.v + 40.0;
    const double vrel = in.v + max_body_speed(in.bodies);
    const auto cons = grid_arrival(in, dt, vrel * dt / 2 + 1e-6, true, until);
    const auto opt = grid_arrival(in, dt, -(in.v * dt + 1e-6), false, until + dt);
    if (r.sweep) {
      ++tally.planned;
      const VelocityPlan& p = *r.sweep;
      EXPECT_GE(sampled_clearance(in, p), -1e-6) << "seed " << seed << " instance " << i;
      EXPECT_TRUE(evaluator_clean(in.path, p, in.rw, in.bodies, in.buffer))
          << "seed " << seed << " instance " << i;
      // Every STOP/MOVE plan maps onto the optimistic grid: it cannot be earlier.
      if (p.arrive <= until) {
        ASSERT_TRUE(opt) << "seed " << seed << " instance " << i;
        EXPECT_LE(*opt, p.arrive + dt + 1e-9) << "seed " << seed << " instance " << i;
      }
      tally.waited += p.wait > 0.0;
    }
    // A conservative grid path is a collision-free plan: the sweep has one at
    // least as early (no exception, instance 472 of seed 2024 included).
    if (cons) {
      ASSERT_TRUE(r.sweep) << "seed " << seed << " instance " << i;
      EXPECT_LE(r.sweep->arrive, *cons + 1e-6) << "seed " << seed << " instance " << i;
    }
  }
}

TEST(VelocitySweepOracle, OptimalOnTheOracleInstances) {
  Tally a, b;
  run_oracle(2024, 500, a);
  run_oracle(99, 1000, b);
  std::printf("seed 2024: %d of %d planned (%d wait); seed 99: %d of %d planned (%d wait)\n",
              a.planned, a.instances, a.waited, b.planned, b.instances, b.waited);
  EXPECT_GT(a.planned, 200);
  EXPECT_GT(a.waited, 50);
  EXPECT_GT(b.planned, 400);
}

TEST(VelocitySweepOracle, Instance472ArrivesAsEarlyAsTheGrid) {
  std::mt19937 rng(2024);
  Instance in = random_instance(rng);
  for (int i = 1; i <= 472; ++i) in = random_instance(rng);
  const Planned r = plan_sweep(in.path, in.bodies, in.rw, in.v, in.depart, in.buffer);
  const double until = in.depart + in.path.length() / in.v + 40.0;
  const double vrel = in.v + max_body_speed(in.bodies);
  const auto cons = grid_arrival(in, 0.1, vrel * 0.1 / 2 + 1e-6, true, until);
  ASSERT_TRUE(cons);
  ASSERT_TRUE(r.sweep);
  EXPECT_LE(r.sweep->arrive, *cons + 1e-6);
  EXPECT_GE(sampled_clearance(in, *r.sweep), -1e-6);
  // The level search this sweep replaced arrived at 37.26 s here.
  EXPECT_LT(r.sweep->arrive, 37.0);
  std::printf("instance 472: sweep %.4f, conservative grid %.4f\n", r.sweep->arrive, *cons);
}

/// A body crossing the x axis at (50, 0) at t = 50, driving +y at speed V.
MovingBody crossing(double V, double radius, double at = 50.0, double x = 50.0) {
  return {"truck", radius, {{{0.0, Vec2(x, -at * V)}, {2.0 * at, Vec2(x, at * V)}}}};
}

TEST(VelocitySweep, SingleCrossingEllipseWaitsForItsTop) {
  for (double V : {0.5, 1.0, 2.0, 4.0}) {
    const WorkerPath path({Vec2(0, 0), Vec2(100, 0)});
    const double R = 2.5;
    const Planned r = plan_sweep(path, {crossing(V, 2.0)}, 0.5, 1.0, 0.0, 0.0);
    ASSERT_TRUE(r.sweep);
    // The top of (s-50)^2 + V^2 (t-50)^2 < R^2 in tau = t - s is R sqrt(1 + 1/V^2):
    // the wait (the box's 2R/V height would be the paper's bound, not the optimum).
    EXPECT_NEAR(r.sweep->arrive, 100.0 + R * std::sqrt(1.0 + 1.0 / (V * V)), 1e-6) << "V=" << V;
    EXPECT_NEAR(r.sweep->wait, r.sweep->arrive - 100.0, 1e-9);
    EXPECT_LT(r.sweep->wait, 2.0 * R / V + R + 1e-9);
    EXPECT_TRUE(evaluator_clean(path, *r.sweep, 0.5, {crossing(V, 2.0)}, 0.0));
  }
}

TEST(VelocitySweep, ParkedBandWaitsUntilTheBodyLeaves) {
  const WorkerPath path({Vec2(0, 0), Vec2(100, 0)});
  // Parked on the path until t = 80, then gone upwards almost at once.
  const MovingBody truck{
      "truck", 2.0, {{{0.0, Vec2(50, 0)}, {80.0, Vec2(50, 0)}, {80.001, Vec2(50, 1000)}}}};
  const Planned r = plan_sweep(path, {truck}, 0.5, 1.0, 0.0, 0.0);
  ASSERT_TRUE(r.sweep);
  // Reach s = 50 - R at t = 80 (within the 1 ms it takes the truck to clear).
  EXPECT_NEAR(r.sweep->arrive, 80.0 - 47.5 + 100.0, 2e-3);
  EXPECT_GE(r.sweep->arrive, 132.5 - 1e-9);
  EXPECT_TRUE(evaluator_clean(path, *r.sweep, 0.5, {truck}, 0.0));
  // Parked on the path for good: no plan.
  const MovingBody parked{"parked", 2.0, {{{0.0, Vec2(50, 1)}}}};
  EXPECT_FALSE(plan_sweep(path, {parked}, 0.5, 1.0, 0.0, 0.0).sweep);
  // With a horizon before the truck leaves: no plan either.
  EXPECT_FALSE(plan_sweep(path, {truck}, 0.5, 1.0, 0.0, 0.0, 130.0).sweep);
}

TEST(VelocitySweep, WorkerStartingInsideARegionHasNoPlan) {
  const WorkerPath path({Vec2(0, 0), Vec2(50, 0)});
  const MovingBody body{"truck", 2.0, {{{0.0, Vec2(0, 1)}, {20.0, Vec2(0, 41)}}}};
  EXPECT_FALSE(plan_sweep(path, {body}, 0.5, 1.0, 0.0, 0.0).sweep);
  // Departing after it has gone is fine.
  const Planned later = plan_sweep(path, {body}, 0.5, 1.0, 5.0, 0.0);
  ASSERT_TRUE(later.sweep);
  EXPECT_NEAR(later.sweep->arrive, 55.0, 1e-9);
}

/// The instance as an oracle Instance (for the grid and the sampled clearance).
Instance instance(const WorkerPath& path, std::vector<MovingBody> bodies, double rw, double v,
                  double depart) {
  return Instance{path, std::move(bodies), rw, v, depart, 0.0};
}

void expect_optimal(const Instance& in, const char* what) {
  const Planned r = plan_sweep(in.path, in.bodies, in.rw, in.v, in.depart, in.buffer);
  const double until = in.depart + in.path.length() / in.v + 80.0;
  const double vrel = in.v + max_body_speed(in.bodies);
  const double dt = 0.05;
  const auto cons = grid_arrival(in, dt, vrel * dt / 2 + 1e-6, true, until);
  const auto opt = grid_arrival(in, dt, -(in.v * dt + 1e-6), false, until + dt);
  ASSERT_TRUE(cons) << what;
  ASSERT_TRUE(r.sweep) << what;
  EXPECT_LE(r.sweep->arrive, *cons + 1e-6) << what;
  ASSERT_TRUE(opt) << what;
  EXPECT_LE(*opt, r.sweep->arrive + dt + 1e-9) << what;
  EXPECT_GE(sampled_clearance(in, *r.sweep), -1e-6) << what;
  EXPECT_TRUE(evaluator_clean(in.path, *r.sweep, in.rw, in.bodies, in.buffer)) << what;
  std::printf("%s: sweep %.4f, grid [%.4f, %.4f]\n", what, r.sweep->arrive, *opt, *cons);
}

TEST(VelocitySweep, TwoOverlappingEllipsesFormingAPinch) {
  const WorkerPath path({Vec2(0, 0), Vec2(100, 0)});
  // Two trucks crossing near s = 50, the second a little later and further on:
  // their regions overlap and leave a narrowing channel between them.
  for (double shift : {3.0, 4.5, 6.0}) {
    const Instance in = instance(
        path, {crossing(1.0, 2.0, 50.0, 50.0), crossing(1.5, 2.0, 50.0 + shift, 50.0 + shift)}, 0.5,
        1.0, 0.0);
    char what[64];
    std::snprintf(what, sizeof what, "pinch shift %.1f", shift);
    expect_optimal(in, what);
  }
}

TEST(VelocitySweep, SlidesBehindABodyDrivingAheadAlongThePath) {
  // A body drives along the path at 0.8 (the worker walks at 1), 10 m behind
  // the start at t = 0; the worker departs at 20, when the body is 6 m ahead.
  // Catching up is forbidden, so the floor climbs along the band's upper edge
  // tau = (s + 10 + R) / 0.8 - s and the arrival is (L + 10 + R) / 0.8.
  const WorkerPath path({Vec2(0, 0), Vec2(100, 0)});
  const MovingBody body{"follower", 2.0, {{{0.0, Vec2(-10, 0)}, {262.5, Vec2(200, 0)}}}};
  const Planned r = plan_sweep(path, {body}, 0.5, 1.0, 20.0, 0.0);
  ASSERT_TRUE(r.sweep);
  EXPECT_NEAR(r.sweep->arrive, (100.0 + 12.5) / 0.8, 1e-6);
  EXPECT_TRUE(evaluator_clean(path, *r.sweep, 0.5, {body}, 0.0));
  // The same with a second body crossing in front: the climb is capped by a ceiling.
  expect_optimal(instance(path, {body, crossing(1.0, 1.0, 90.0, 70.0)}, 0.5, 1.0, 20.0),
                 "slide under a crossing");
}

TEST(VelocitySweep, GluedPiecesAcrossPathVertices) {
  // The region of one crossing spans two and three path segments.
  const WorkerPath bend({Vec2(0, 0), Vec2(50, 0), Vec2(50, 50)});
  const MovingBody diag{"diag", 2.0, {{{0.0, Vec2(0, 50)}, {100.0, Vec2(100, -50)}}}};
  expect_optimal(instance(bend, {diag}, 0.5, 1.0, 0.0), "bend");
  const WorkerPath zig({Vec2(0, 0), Vec2(48, 0), Vec2(50, 1), Vec2(52, 0), Vec2(100, 0)});
  expect_optimal(instance(zig, {crossing(1.0, 2.0)}, 0.5, 1.0, 0.0), "zigzag");
  // Collinear segments: the pieces meet at the vertices with identical chords.
  const WorkerPath straight({Vec2(0, 0), Vec2(49, 0), Vec2(50, 0), Vec2(51, 0), Vec2(100, 0)});
  const Planned r = plan_sweep(straight, {crossing(1.0, 2.0)}, 0.5, 1.0, 0.0, 0.0);
  ASSERT_TRUE(r.sweep);
  EXPECT_NEAR(r.sweep->arrive, 100.0 + 2.5 * std::sqrt(2.0), 1e-6);
}

/// Degenerate scenes on an integer grid: worker paths with repeated and
/// collinear points, axis-parallel motion (bodies driving along the path,
/// parallel bands), bodies parked exactly on path vertices, zero-duration
/// knots (jumps), dwells, and integer radii so that separations equal the
/// threshold exactly.
Instance degenerate_instance(std::mt19937& rng) {
  std::uniform_int_distribution<int> grid(0, 12), nseg(1, 4), nbody(1, 4), coin(0, 3);
  std::vector<Vec2> pts{Vec2(grid(rng), grid(rng))};
  for (int k = nseg(rng); k > 0; --k) {
    const Vec2& last = pts.back();
    switch (coin(rng)) {
      case 0:
        pts.push_back(last);
        break;  // repeated point
      case 1:
        pts.emplace_back(last.x() + grid(rng) % 4 + 1, last.y());
        break;  // collinear runs
      default:
        pts.emplace_back(grid(rng), grid(rng));
    }
  }
  if ((pts.back() - pts.front()).norm() == 0.0)
    pts.emplace_back(pts.front().x() + 5.0, pts.front().y());
  Instance in{WorkerPath(pts), {}, 0.5, 1.0, static_cast<double>(grid(rng) % 3), 0.0};
  const int n = nbody(rng);
  for (int b = 0; b < n; ++b) {
    Trajectory tr;
    double t = 0.0;
    Vec2 at = coin(rng) == 0 ? pts[static_cast<std::size_t>(grid(rng)) % pts.size()]
                             : Vec2(grid(rng), grid(rng));
    for (int k = 0; k < 6; ++k) {
      tr.knots.push_back({t, at});
      switch (coin(rng)) {
        case 0:
          t += 2.0;
          break;  // dwell
        case 1:
          tr.knots.push_back({t, Vec2(grid(rng), grid(rng))});
          at = tr.knots.back().p;
          t += 1.0;
          break;  // jump
        case 2:
          at = Vec2(at.x() + grid(rng) % 5 - 2, at.y());
          t += 1.0 + grid(rng) % 4;
          break;  // along x
        default:
          at = Vec2(grid(rng), grid(rng));
          t += 1.0 + grid(rng) % 6;
      }
    }
    tr.knots.push_back({t, at});
    in.bodies.push_back(
        {"d" + std::to_string(b), static_cast<double>(1 + coin(rng) % 2) - 0.5, tr});
  }
  return in;
}

// The planner on degenerate scenes: never a plan that the independent
// evaluator or dense sampling finds in conflict, never later than the
// conservative grid, never earlier than the optimistic one.
TEST(VelocitySweepOracle, DegenerateScenesAreHandled) {
  std::mt19937 rng(7);
  const double dt = 0.05;
  int planned = 0, waited = 0, none = 0;
  for (int i = 0; i < 400; ++i) {
    const Instance in = degenerate_instance(rng);
    const VelocityPlan p =
        plan_velocity(in.path, in.bodies, in.rw, in.v, in.depart, {PlanMode::exact, in.buffer});
    const double until = in.depart + in.path.length() / in.v + 40.0;
    const double vrel = in.v + max_body_speed(in.bodies);
    const auto cons = grid_arrival(in, dt, vrel * dt / 2 + 1e-6, true, until);
    const auto opt = grid_arrival(in, dt, -(in.v * dt + 1e-6), false, until + dt);
    if (p.status == PlanStatus::safe) {
      ++planned;
      waited += p.wait > 0.0;
      EXPECT_GE(sampled_clearance(in, p), -1e-6) << "instance " << i;
      EXPECT_TRUE(evaluator_clean(in.path, p, in.rw, in.bodies, in.buffer)) << "instance " << i;
      if (p.arrive <= until) {
        ASSERT_TRUE(opt) << "instance " << i;
        EXPECT_LE(*opt, p.arrive + dt + 1e-9) << "instance " << i;
      }
    } else {
      ++none;
      EXPECT_EQ(p.status, PlanStatus::unavoidable) << "instance " << i;
    }
    if (cons) {
      ASSERT_EQ(p.status, PlanStatus::safe) << "instance " << i;
      EXPECT_LE(p.arrive, *cons + 1e-6) << "instance " << i;
    }
  }
  std::printf("degenerate: %d safe (%d wait), %d unavoidable\n", planned, waited, none);
  EXPECT_GT(planned, 100);
  EXPECT_GT(waited, 20);
  EXPECT_GT(none, 10);
}

}  // namespace
}  // namespace sitesim::planning

namespace sitesim::planning {
namespace {

// plan_velocity deepens twice (regions up to depart + L/v + 30, 60, ... s,
// and the sweep's level cutoff 30, 60, ... s): neither may change a plan. On
// 600 seeded disk and box instances with a finite horizon, every plan has
// the arrival, to the bit, and the segments (to 1e-9) of one sweep over the
// whole window's regions without any cutoff (the same safety check
// deciding), and the unavoidable ones are those where that sweep has no
// checked plan either.
TEST(SweepDeepening, PlansAreThoseOfOneSweepOverTheWholeWindow) {
  std::mt19937 rng(31337);
  int safe = 0, waited = 0, bits = 0;
  for (int i = 0; i < 600; ++i) {
    const oracle::Instance in =
        i % 2 ? oracle::random_instance(rng) : box_oracle::random_box_instance(rng);
    PlanOptions opt;
    opt.safety_buffer = in.buffer;
    opt.horizon = in.depart + in.path.length() / in.v + (i % 3 ? 300.0 : 90.0);
    const VelocityPlan a = plan_velocity(in.path, in.bodies, in.rw, in.v, in.depart, opt);
    const RegionQuery q{in.rw, in.buffer, in.v, in.depart, opt.horizon};
    const auto whole = forbidden_regions(in.path, in.bodies, q);
    const auto lv =
        detail::sweep_levels(whole, in.path.length(), in.v, in.depart, opt.horizon, {}, 1e300);
    std::optional<VelocityPlan> b;
    if (lv && std::isfinite(lv->levels.back())) {
      const VelocityPlan p = plan_from_levels(in.path, in.v, lv->levels, lv->stops);
      if (evaluate_conflicts(plan_trajectory(in.path, p), in.rw, in.bodies, in.buffer)
              .conflicts.empty() &&
          p.arrive <= opt.horizon)
        b = p;
    }
    ASSERT_EQ(a.status == PlanStatus::safe, b.has_value()) << "instance " << i;
    if (!b) continue;
    ++safe;
    waited += a.wait > 0.0;
    ASSERT_EQ(a.segments.size(), b->segments.size()) << "instance " << i;
    EXPECT_EQ(a.arrive, b->arrive) << "instance " << i;
    bool same = true;
    for (std::size_t k = 0; k < a.segments.size(); ++k) {
      const PlanSegment &x = a.segments[k], &y = b->segments[k];
      EXPECT_EQ(x.action, y.action) << "instance " << i;
      // A stop place and its times may differ in the last bits: the
      // staircase's bisection sees the pieces a cutoff keeps.
      EXPECT_NEAR(x.t0, y.t0, 1e-9) << "instance " << i;
      EXPECT_NEAR(x.t1, y.t1, 1e-9) << "instance " << i;
      EXPECT_NEAR(x.s0, y.s0, 1e-9) << "instance " << i;
      EXPECT_NEAR(x.s1, y.s1, 1e-9) << "instance " << i;
      same = same && x.t0 == y.t0 && x.t1 == y.t1 && x.s0 == y.s0 && x.s1 == y.s1;
    }
    bits += !same;
  }
  EXPECT_GT(safe, 300);
  EXPECT_GT(waited, 100);
  EXPECT_LT(bits, 30);  // (12 of the 600 when written)
}

// The least-exposure fallback skips the paper plan when a piece reaching the
// goal is there from the departure on and never ends (velocity_fallback.cpp,
// paper_never_ends): the premise is that paper_levels then waits until +inf.
// Random paths and traffic with a body parked on the goal for good, checked
// against paper_levels itself; the same scenes without that body give finite
// paper plans (so the premise is not vacuous).
TEST(PaperLevels, APieceParkedOnTheGoalForGoodMakesThePaperPlanWaitForEver) {
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> xy(0.0, 40.0), u(0.0, 1.0);
  int covered = 0, finite_without = 0;
  for (int c = 0; c < 200; ++c) {
    std::vector<Vec2> pts;
    for (int k = 2 + static_cast<int>(rng() % 4); k > 0; --k) pts.emplace_back(xy(rng), xy(rng));
    const WorkerPath path(pts);
    if (path.segment_count() == 0) continue;
    std::vector<MovingBody> bodies;
    for (int b = 1 + static_cast<int>(rng() % 4); b > 0; --b) {
      RouteMotion m;
      m.route = {Vec2(xy(rng), xy(rng)), Vec2(xy(rng), xy(rng))};
      m.speed = 0.5 + 2.0 * u(rng);
      m.pattern = MotionPattern::back_and_forth;
      m.start = 10.0 * u(rng);
      bodies.push_back({"m", 0.5 + u(rng), route_trajectory(m, 100.0)});
    }
    const double v = 1.0 + u(rng), depart = 1.0 + 5.0 * u(rng);
    const RegionQuery q{0.5, 0.0, v, depart, 1e9};
    const auto plan_end = [&](const std::vector<MovingBody>& bs) {
      const auto pieces = forbidden_regions(path, bs, q);
      bool never_ends = false;
      for (const RegionPiece& p : pieces)
        never_ends = never_ends || (p.box.t_max == kInf && p.box.t_min <= depart &&
                                    p.box.s_max >= path.length() && p.box.s_min < path.length());
      return std::pair(never_ends,
                       detail::paper_levels(pieces, path.length(), v, depart).levels.back());
    };
    const auto [without_flag, without] = plan_end(bodies);
    finite_without += !without_flag && std::isfinite(without);
    bodies.push_back(
        {"on_goal", 0.5 + u(rng), {{{0.0, pts.back() + Vec2(u(rng) - 0.5, u(rng) - 0.5)}}}});
    const auto [flag, end] = plan_end(bodies);
    ASSERT_TRUE(flag) << c;  // the goal's body gives such a piece
    ++covered;
    EXPECT_EQ(end, kInf) << c;
  }
  EXPECT_GT(covered, 150);
  EXPECT_GT(finite_without, 100);
}

}  // namespace
}  // namespace sitesim::planning
