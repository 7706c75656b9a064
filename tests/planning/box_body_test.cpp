// Box bodies (docs/spacetime.md, "Box bodies"): the rounded-rectangle
// forbidden regions against closed forms worked by hand and against dense
// sampling of the exact point-to-rectangle distance; exact plans against a
// fine-grid oracle and against the circumscribed-disk model; safety measures
// against sampling.
#include "sitesim/planning/forbidden_region.h"
#include "sitesim/planning/safety.h"
#include "sitesim/planning/velocity_plan.h"

#include "box_oracle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace sitesim::planning {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// A box truck driving straight through `through` at time tc with velocity vel.
MovingBody truck(const Vec2& through, const Vec2& vel, double tc, double length, double width) {
  MovingBody b{
      "truck", 0.0, {{{tc - 100.0, through - vel * 100.0}, {tc + 100.0, through + vel * 100.0}}}};
  b.box = BoxFootprint{length, width};
  return b;
}

// A worker on the x axis, a truck (L x W, heading +y) crossing it at x = 100
// at t = 50 with speed V. In the body frame the offset is (-V (t - 50),
// -(s - 100)): the region is |s - 100| < W/2 + r, |t - 50| < (L/2 + r)/V with
// quarter-ellipse corners: at |s - 100| = W/2 + x (0 < x < r) the blocked
// time is (L + 2 sqrt(r^2 - x^2)) / V.
TEST(BoxRegion, PerpendicularCrossingIsARoundedRectangle) {
  const double L = 10.0, W = 3.0, V = 2.0, r = 0.8;
  const WorkerPath path({Vec2(0, 0), Vec2(200, 0)});
  const auto pieces = forbidden_regions(path, {truck(Vec2(100, 0), Vec2(0, V), 50.0, L, W)},
                                        {0.5, 0.3, 1.0, -1e9, 1e9});
  ASSERT_EQ(pieces.size(), 1u);
  const RegionPiece& p = pieces[0];
  EXPECT_TRUE(p.boxed());
  EXPECT_NEAR(p.box.s_min, 100.0 - W / 2 - r, 1e-9);
  EXPECT_NEAR(p.box.s_max, 100.0 + W / 2 + r, 1e-9);
  EXPECT_NEAR(p.box.t_min, 50.0 - (L / 2 + r) / V, 1e-9);
  EXPECT_NEAR(p.box.t_max, 50.0 + (L / 2 + r) / V, 1e-9);
  for (double x : {0.0, 0.7, 1.5, 1.6, 1.9, 2.2, 2.29}) {
    auto iv = p.t_interval(100.0 + x);
    ASSERT_TRUE(iv) << x;
    const double over = std::max(0.0, x - W / 2);
    const double half = (L / 2 + std::sqrt(r * r - over * over)) / V;
    EXPECT_NEAR(iv->lo, 50.0 - half, 1e-9) << x;
    EXPECT_NEAR(iv->hi, 50.0 + half, 1e-9) << x;
  }
  EXPECT_FALSE(p.t_interval(100.0 + W / 2 + r + 1e-6));
  // At the s-range's end the closure chord is the vertical edge, not a point.
  auto edge = p.closure_t_interval(p.box.s_max);
  ASSERT_TRUE(edge);
  EXPECT_NEAR(edge->hi - edge->lo, L / V, 1e-3);  // grown by a hair: the corner arcs add ~1e-4
}

// The truck's heading at angle th to the worker's path: across = -(s - 100)
// sin th, so the s-range is 2 (W/2 + r) / sin th; at s the chord is centred on
// 50 + (s - 100) cos th / V with length (L + 2 sqrt(r^2 - (|across| - W/2)^2)) / V
// on the flat part); the time extent is the support of the rounded
// rectangle in direction (-1, -cot th): (L/2 + W/2 |cot th| + r / sin th) / V.
TEST(BoxRegion, ObliqueCrossingMatchesItsClosedForm) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ang(0.3, kPi - 0.3), sp(0.5, 3.0), len(2.0, 12.0),
      wid(1.0, 3.5), u(0, 1);
  for (int i = 0; i < 200; ++i) {
    const double th = ang(rng), V = sp(rng), L = len(rng), W = wid(rng), r = 0.5;
    const WorkerPath path({Vec2(0, 0), Vec2(200, 0)});
    const auto pieces = forbidden_regions(
        path, {truck(Vec2(100, 0), Vec2(std::cos(th), std::sin(th)) * V, 50.0, L, W)},
        {r, 0.0, 1.0, -1e9, 1e9});
    ASSERT_EQ(pieces.size(), 1u);
    const RegionPiece& p = pieces[0];
    const double sh = std::sin(th), cot = std::cos(th) / sh;
    EXPECT_NEAR(p.box.s_max - p.box.s_min, 2.0 * (W / 2 + r) / sh, 1e-7);
    const double tx = (L / 2 + W / 2 * std::abs(cot) + r / sh) / V;
    EXPECT_NEAR(p.box.t_max, 50.0 + tx, 1e-7);
    EXPECT_NEAR(p.box.t_min, 50.0 - tx, 1e-7);
    const double s = 100.0 + (2.0 * u(rng) - 1.0) * (W / 2 + r) / sh;
    const double across = std::abs((s - 100.0) * sh);
    const double over = std::max(0.0, across - W / 2);
    auto iv = p.t_interval(s);
    ASSERT_TRUE(iv);
    const double half = (L / 2 + std::sqrt(r * r - over * over)) / V,
                 mid = 50.0 + (s - 100.0) * std::cos(th) / V;
    EXPECT_NEAR(iv->lo, mid - half, 1e-7);
    EXPECT_NEAR(iv->hi, mid + half, 1e-7);
  }
}

// A standing box (it drove +x to (40, 2) and stopped): the band of s where
// the worker on the x axis is within r = 1 of the rectangle 10 x 3: the gap
// across is 2 - 1.5 = 0.5, so |s - 40| < 5 + sqrt(1 - 0.25).
TEST(BoxRegion, AStandingBoxIsAVerticalBandKeepingItsHeading) {
  MovingBody b{"b", 0.0, {{{0.0, Vec2(20, 2)}, {10.0, Vec2(40, 2)}}}};
  b.box = BoxFootprint{10.0, 3.0};
  const WorkerPath path({Vec2(0, 0), Vec2(100, 0)});
  const auto pieces = forbidden_regions(path, {b}, {1.0, 0.0, 1.0, 0.0, 1e9});
  const RegionPiece* parked = nullptr;
  for (const auto& p : pieces)
    if (p.parked() && p.t0 == 10.0) parked = &p;
  ASSERT_NE(parked, nullptr);
  EXPECT_NEAR(parked->box.s_min, 35.0 - std::sqrt(0.75), 1e-9);
  EXPECT_NEAR(parked->box.s_max, 45.0 + std::sqrt(0.75), 1e-9);
  EXPECT_TRUE(parked->contains(40.0, 1e6));
  // Parked after driving +y to (40, 8), its rectangle ends 3 above the path: no band.
  MovingBody across{"c", 0.0, {{{0.0, Vec2(40, -20)}, {10.0, Vec2(40, 8)}}}};
  across.box = BoxFootprint{10.0, 3.0};
  const auto none = forbidden_regions(path, {across}, {1.0, 0.0, 1.0, 20.0, 1e9});
  for (const auto& p : none) EXPECT_FALSE(p.parked() && p.t0 == 10.0);
}

// Dense sampling of the (s, t) rectangle of random box pieces: contains()
// agrees with the exact distance, every inside sample lies in the bounding
// box, the bounding box is tight to the sampling resolution, and t_interval
// holds exactly the inside samples of its vertical.
TEST(BoxRegion, PiecesAgreeWithTheExactDistanceOnRandomCases) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> xy(-6.0, 6.0), vel(-2.0, 2.0), len(1.0, 8.0),
      wid(0.5, 3.0), ang(0, 2 * kPi);
  int nonempty = 0;
  for (int i = 0; i < 500; ++i) {
    const WorkerPath path({Vec2(-10, 0), Vec2(10, 0)});
    const double ta = -3.0, tb = 4.0, R = 0.7;
    const Vec2 pa(xy(rng), xy(rng)), w(vel(rng), vel(rng));
    const double a = ang(rng), L = len(rng), W = wid(rng);
    const Vec2 h(std::cos(a), std::sin(a));
    auto p = make_piece(path, 0, pa, w, ta, tb, R, h, L / 2, W / 2);
    MovingBody b{"b", 0.0, {{{ta, pa}, {tb, Vec2(pa + w * (tb - ta))}}}};
    b.box = BoxFootprint{L, W};
    b.initial_heading = h;
    // The oracle body: heading h throughout (its trajectory's own direction may differ).
    auto dist = [&](double s, double t) {
      MovingBody still = b;
      still.trajectory.knots = {{t, b.trajectory.position(t)}};
      return box_oracle::separation(still, path.position(s), t);
    };
    StBox seen{1e9, -1e9, 1e9, -1e9};
    bool any = false;
    const int n = 120;
    for (int is = 0; is <= n; ++is) {
      const double s = 20.0 * is / n;
      for (int it = 0; it <= n; ++it) {
        const double t = ta + (tb - ta) * it / n;
        const double d = dist(s, t);
        const bool in = d < R;
        if (std::abs(d - R) > 1e-9) {
          ASSERT_EQ(p && p->contains(s, t), in) << i << " " << s << " " << t;
        }
        if (in) {
          any = true;
          seen = {std::min(seen.s_min, s), std::max(seen.s_max, s), std::min(seen.t_min, t),
                  std::max(seen.t_max, t)};
          auto iv = p->t_interval(s);
          ASSERT_TRUE(iv);
          EXPECT_GT(t, iv->lo - 1e-9);
          EXPECT_LT(t, iv->hi + 1e-9);
        }
      }
    }
    if (!any) continue;
    ++nonempty;
    ASSERT_TRUE(p);
    const double ds = 20.0 / n, dt = (tb - ta) / n, slope = 2.0 + w.norm();
    EXPECT_LE(p->box.s_min, seen.s_min + 1e-9);
    EXPECT_GE(p->box.s_max, seen.s_max - 1e-9);
    EXPECT_LE(p->box.t_min, seen.t_min + 1e-9);
    EXPECT_GE(p->box.t_max, seen.t_max - 1e-9);
    // Tight: within one grid step (the region's boundary moves at most `slope` per step).
    EXPECT_GE(p->box.s_min, seen.s_min - slope * (ds + dt) - 1e-9);
    EXPECT_LE(p->box.t_max, seen.t_max + slope * (ds + dt) + 1e-9);
  }
  EXPECT_GT(nonempty, 150);
}

// >= 500 random box instances: every safe exact plan keeps the worker at
// least r_worker + buffer from every rectangle (sampled every 0.01 s), its
// arrival lies between the optimistic and conservative fine-grid arrivals
// (so it equals the grid's to within its bound), and it is never later than
// the plan against the circumscribed disks.
TEST(BoxPlanOracle, ExactPlansAreSafeAsEarlyAsTheGridAndNoLaterThanDisks) {
  std::mt19937 rng(4242);
  const double dt = 0.1;
  oracle::PlanTally tally;
  int earlier_than_disk = 0, disk_unavoidable_box_safe = 0;
  for (int i = 0; i < 500; ++i) {
    const oracle::Instance in = box_oracle::random_box_instance(rng);
    const VelocityPlan e =
        plan_velocity(in.path, in.bodies, in.rw, in.v, in.depart, {PlanMode::exact, in.buffer});
    const VelocityPlan d = plan_velocity(in.path, box_oracle::circumscribed(in.bodies), in.rw, in.v,
                                         in.depart, {PlanMode::exact, in.buffer});
    const double until = in.depart + in.path.length() / in.v + 40.0;
    const double vrel = in.v + oracle::max_body_speed(in.bodies);
    // A box turns at once at a waypoint: a full step of relative motion keeps
    // the conservative grid conservative across the turn.
    const auto cons = box_oracle::grid_arrival(in, dt, vrel * dt + 1e-6, true, until);
    const auto opt = box_oracle::grid_arrival(in, dt, -(in.v * dt + 1e-6), false, until + dt);
    oracle::expect_between_grids(
        e, cons, opt, until, dt, [&] { return box_oracle::sampled_clearance(in, e); },
        "instance " + std::to_string(i), tally);
    if (HasFatalFailure()) return;
    if (d.status == PlanStatus::safe) {
      ASSERT_EQ(e.status, PlanStatus::safe) << "instance " << i;
      EXPECT_LE(e.arrive, d.arrive + 1e-6) << "instance " << i;
      earlier_than_disk += e.arrive < d.arrive - 1e-3;
    } else if (e.status == PlanStatus::safe) {
      ++disk_unavoidable_box_safe;
    }
  }
  EXPECT_GT(tally.safe, 250);
  EXPECT_GT(tally.waited, 50);
  EXPECT_GT(earlier_than_disk + disk_unavoidable_box_safe,
            20);  // the box model frees workers the disk blocks
}

// Safety measures of a box body against sampling: the conflicts' spans and
// the minimum separation (worker centre to rectangle).
TEST(BoxSafety, ConflictsAndSeparationMatchSampling) {
  std::mt19937 rng(99);
  int conflicts = 0;
  for (int i = 0; i < 300; ++i) {
    const oracle::Instance in = box_oracle::random_box_instance(rng);
    const Trajectory w = naive_trajectory(in.path, in.v, in.depart);
    const SafetyReport rep = evaluate_safety(w, in.rw, in.bodies, in.buffer);
    for (std::size_t b = 0; b < in.bodies.size(); ++b) {
      double best = INFINITY;
      for (double t = w.start_time(); t <= w.end_time(); t += 0.005) {
        const double d = box_oracle::separation(in.bodies[b], w.position(t), t);
        best = std::min(best, d);
        const bool in_conflict =
            d < box_oracle::threshold(in.bodies[b], in.rw, in.buffer) * (1.0 - 1e-6);
        bool reported = false;
        for (const Conflict& c : rep.conflicts)
          if (c.body == b && t >= c.begin - 1e-9 && t <= c.end + 1e-9) reported = true;
        if (in_conflict) {
          EXPECT_TRUE(reported) << "instance " << i << " t " << t;
        }
        if (std::abs(d - box_oracle::threshold(in.bodies[b], in.rw, in.buffer)) > 0.05 &&
            !in_conflict) {
          EXPECT_FALSE(reported) << "instance " << i << " t " << t;
        }
      }
      // Reported minimum is exact: no larger than the sampled one, and close to it.
      EXPECT_LE(rep.bodies[b].min_separation, best + 1e-9) << "instance " << i;
      EXPECT_GE(rep.bodies[b].min_separation, best - 0.005 * (in.v + 2.5) - 1e-9)
          << "instance " << i;
    }
    conflicts += static_cast<int>(rep.conflicts.size());
  }
  EXPECT_GT(conflicts, 50);
}

}  // namespace
}  // namespace sitesim::planning
