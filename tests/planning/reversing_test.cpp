// Reversing box bodies and their zone (docs/spacetime.md, "Reversing"):
// the zone's region against its closed form worked by hand, exact plans
// against the dense-sampling and fine-grid oracles on random reversing
// instances, the periodic route form against the full expansion, and the
// safety measures (the part, PET for boxes) against closed forms.
#include "sitesim/planning/forbidden_region.h"
#include "sitesim/planning/route_timeline.h"
#include "sitesim/planning/safety.h"
#include "sitesim/planning/velocity_plan.h"

#include "box_oracle.h"
#include "region_index.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <tuple>

namespace sitesim::planning {
namespace {

/// A box truck whose reference point passes `through` at time tc with
/// velocity vel, driven backwards when `reverse` (it then faces -vel), with a
/// reversing zone `zone` long.
MovingBody truck(const Vec2& through, const Vec2& vel, double tc, double L, double W, bool reverse,
                 double zone) {
  MovingBody b{
      "truck",
      0.0,
      {{{tc - 100.0, through - vel * 100.0, reverse}, {tc + 100.0, through + vel * 100.0}}}};
  b.box = BoxFootprint{L, W};
  b.reversing_zone = zone;
  return b;
}

const RegionPiece* find_part(const std::vector<RegionPiece>& pieces, BodyPart part) {
  for (const auto& p : pieces)
    if (p.part == part && !p.parked()) return &p;
  return nullptr;
}

// A worker on the x axis; the truck (L x W) reverses along +y through
// (100, 0) at t = 50 with speed V, so it faces -y and its zone (D long) lies
// on the +y side, centred L/2 + D/2 ahead of the reference point in the
// direction of motion. In the zone's frame the worker's offset across is
// (s - 100) and along V (t - 50) + L/2 + D/2: the zone forbids
// |s - 100| < W/2 + r and |t - 50 + (L/2 + D/2) / V| < (D/2 + r) / V, with
// quarter-ellipse corners: at |s - 100| = W/2 + x the blocked time is
// (D + 2 sqrt(r^2 - x^2)) / V. The body's own region is the forward truck's.
TEST(ReversingZone, ItsRegionIsTheRoundedRectangleAheadOfTheMotion) {
  const double L = 10.0, W = 3.0, V = 2.0, D = 6.0, r = 0.8;
  const WorkerPath path({Vec2(0, 0), Vec2(200, 0)});
  const auto pieces = forbidden_regions(
      path, {truck(Vec2(100, 0), Vec2(0, V), 50.0, L, W, true, D)}, {0.5, 0.3, 1.0, -1e9, 1e9});
  const RegionPiece* zone = find_part(pieces, BodyPart::reversing_zone);
  const RegionPiece* body = find_part(pieces, BodyPart::body);
  ASSERT_NE(zone, nullptr);
  ASSERT_NE(body, nullptr);
  const double centre = 50.0 - (L / 2 + D / 2) / V;
  EXPECT_NEAR(zone->box.s_min, 100.0 - W / 2 - r, 1e-9);
  EXPECT_NEAR(zone->box.s_max, 100.0 + W / 2 + r, 1e-9);
  EXPECT_NEAR(zone->box.t_min, centre - (D / 2 + r) / V, 1e-9);
  EXPECT_NEAR(zone->box.t_max, centre + (D / 2 + r) / V, 1e-9);
  EXPECT_NEAR(body->box.t_min, 50.0 - (L / 2 + r) / V, 1e-9);
  EXPECT_NEAR(body->box.t_max, 50.0 + (L / 2 + r) / V, 1e-9);
  for (double x : {0.0, 0.7, 1.5, 1.6, 1.9, 2.2, 2.29}) {
    auto iv = zone->t_interval(100.0 + x);
    ASSERT_TRUE(iv) << x;
    const double over = std::max(0.0, x - W / 2);
    const double half = (D / 2 + std::sqrt(r * r - over * over)) / V;
    EXPECT_NEAR(iv->lo, centre - half, 1e-9) << x;
    EXPECT_NEAR(iv->hi, centre + half, 1e-9) << x;
  }
  // Driven forwards the same truck has no zone; a disk never has one.
  const auto forward = forbidden_regions(
      path, {truck(Vec2(100, 0), Vec2(0, V), 50.0, L, W, false, D)}, {0.5, 0.3, 1.0, -1e9, 1e9});
  EXPECT_EQ(find_part(forward, BodyPart::reversing_zone), nullptr);
  EXPECT_NE(find_part(forward, BodyPart::body), nullptr);
}

// The worker walks the x axis from s = 0 at t = 0 at speed v. The region of
// the body with its zone is the union of two rounded rectangles stacked in
// t. The worker passes in front when the lowest point of t - s / v over the
// region is positive: at the zone's lower-right corner arc that is
// tc - 100/v - (L/2 + D)/V - W/(2v) - r sqrt(V^2 + v^2) / (V v). Otherwise
// it waits for the body's upper-left arc to pass: it arrives at
// 200/v + tc - 100/v + L/(2V) + W/(2v) + r sqrt(V^2 + v^2) / (V v).
TEST(ReversingZone, AReversingTruckDelaysAWorkerThatPassesInFrontOfItDrivenForwards) {
  const double L = 10.0, W = 3.0, V = 2.0, D = 6.0, rw = 0.5, buffer = 0.3, v = 1.5,
               r = rw + buffer;
  const double k = r * std::hypot(V, v) / (V * v);
  // Forward: the gap in front is 1 s; with the zone it is (1 - D / V) s < 0.
  const double tc = 1.0 + 100.0 / v + L / (2 * V) + W / (2 * v) + k;
  const WorkerPath path({Vec2(0, 0), Vec2(200, 0)});
  const VelocityPlan fwd =
      plan_velocity(path, {truck(Vec2(100, 0), Vec2(0, V), tc, L, W, false, D)}, rw, v, 0.0,
                    {PlanMode::exact, buffer});
  ASSERT_EQ(fwd.status, PlanStatus::safe);
  EXPECT_NEAR(fwd.arrive, 200.0 / v, 1e-6);
  EXPECT_NEAR(fwd.wait, 0.0, 1e-9);
  const VelocityPlan rev = plan_velocity(path, {truck(Vec2(100, 0), Vec2(0, V), tc, L, W, true, D)},
                                         rw, v, 0.0, {PlanMode::exact, buffer});
  ASSERT_EQ(rev.status, PlanStatus::safe);
  EXPECT_NEAR(rev.arrive, 200.0 / v + tc - 100.0 / v + L / (2 * V) + W / (2 * v) + k, 1e-6);
  // Without its zone the reversing truck is the forward one turned round: the same gap in front.
  const VelocityPlan bare =
      plan_velocity(path, {truck(Vec2(100, 0), Vec2(0, V), tc, L, W, true, 0.0)}, rw, v, 0.0,
                    {PlanMode::exact, buffer});
  EXPECT_NEAR(bare.arrive, 200.0 / v, 1e-6);
  // The naive walk meets the zone, not the body: one conflict, part reversing_zone.
  const SafetyReport naive =
      evaluate_safety(naive_trajectory(path, v, 0.0), rw,
                      {truck(Vec2(100, 0), Vec2(0, V), tc, L, W, true, D)}, buffer);
  ASSERT_EQ(naive.conflicts.size(), 1u);
  EXPECT_EQ(naive.conflicts[0].part, BodyPart::reversing_zone);
  EXPECT_EQ(part_name(naive.conflicts[0].part), "reversing_zone");
}

// Post-encroachment time for a box: the worker (speed v on the x axis)
// crosses the lane x in [100 - W/2, 100 + W/2] ahead of a forward truck (+y,
// speed V, reference through (100, 0) at tc). Its footprint covers the
// worker's points from tc - L/(2V); the worker leaves the lane at
// 100/v + W/(2v): PET = tc - L/(2V) - 100/v - W/(2v). The reference paths
// cross at x = 100, where the centre-crossing rule would give tc - 100/v.
TEST(BoxSafety, PostEncroachmentTimeIsFromTheFootprintLeavingOrEntering) {
  const double L = 10.0, W = 3.0, V = 2.0, v = 1.5, rw = 0.5, buffer = 0.3, gap = 0.2;
  const double tc = gap + L / (2 * V) + 100.0 / v + W / (2 * v);
  const WorkerPath path({Vec2(0, 0), Vec2(200, 0)});
  const Trajectory w = naive_trajectory(path, v, 0.0);
  const SafetyReport rep =
      evaluate_safety(w, rw, {truck(Vec2(100, 0), Vec2(0, V), tc, L, W, false, 0.0)}, buffer);
  ASSERT_EQ(rep.conflicts.size(), 1u);
  ASSERT_TRUE(rep.conflicts[0].pet);
  EXPECT_NEAR(*rep.conflicts[0].pet, gap, 1e-9);
  EXPECT_EQ(rep.conflicts[0].part, BodyPart::body);
  // The worker behind the truck: its tail leaves x = 100 +- W/2 at tc + L/(2V);
  // the worker enters at (100 - W/2)/v: PET = that minus the tail's passing.
  const double late = tc + L / (2 * V) + gap - (100.0 - W / 2) / v;
  const Trajectory behind = naive_trajectory(path, v, late);
  const SafetyReport after =
      evaluate_safety(behind, rw, {truck(Vec2(100, 0), Vec2(0, V), tc, L, W, false, 0.0)}, buffer);
  ASSERT_EQ(after.conflicts.size(), 1u);
  ASSERT_TRUE(after.conflicts[0].pet);
  EXPECT_NEAR(*after.conflicts[0].pet, gap, 1e-9);
  // Walking into the footprint: 0.
  const Trajectory hit = naive_trajectory(path, v, tc - 100.0 / v);
  const SafetyReport struck =
      evaluate_safety(hit, rw, {truck(Vec2(100, 0), Vec2(0, V), tc, L, W, false, 0.0)}, buffer);
  ASSERT_FALSE(struck.conflicts.empty());
  ASSERT_TRUE(struck.conflicts[0].pet);
  EXPECT_EQ(*struck.conflicts[0].pet, 0.0);
}

// The same PET rule against a brute-force oracle on random box crossings:
// sample the worker's conflict times and the truck's times on a grid and
// take the smallest gap where the rectangle covers the worker's point.
TEST(BoxSafety, PostEncroachmentTimeMatchesBruteForceOnRandomCrossings) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> ang(0.4, 2.7), sp(0.8, 2.5), len(3.0, 10.0), wid(1.0, 3.0),
      u(0.0, 1.0);
  int checked = 0;
  for (int i = 0; i < 40; ++i) {
    const double th = ang(rng), V = sp(rng), L = len(rng), W = wid(rng), v = 1.0 + u(rng);
    const bool back = u(rng) < 0.5;
    const MovingBody b =
        truck(Vec2(50, 0), Vec2(std::cos(th), std::sin(th)) * V, 30.0 + 6.0 * (u(rng) - 0.5), L, W,
              back, back ? 1.0 + 4.0 * u(rng) : 0.0);
    const WorkerPath path({Vec2(0, 0), Vec2(100, 0)});
    const Trajectory w = naive_trajectory(path, v, 30.0 - 50.0 / v);
    const SafetyReport rep = evaluate_safety(w, 0.5, {b}, 0.2);
    for (const Conflict& c : rep.conflicts) {
      double best = INFINITY;
      const double step = 0.02;
      for (double tau = c.begin; tau <= c.end; tau += step) {
        const Vec2 p = w.position(tau);
        for (double t = w.start_time(); t <= w.end_time(); t += step) {
          const double d = c.part == BodyPart::body ? box_oracle::separation(b, p, t)
                                                    : box_oracle::zone_separation(b, p, t);
          if (d <= 0.0) best = std::min(best, std::abs(t - tau));
        }
      }
      if (!std::isfinite(best)) continue;
      ASSERT_TRUE(c.pet) << i;
      // The grid finds covered points up to a step in each time (the rectangle moves at V).
      EXPECT_LE(*c.pet, best + 1e-9) << i;
      EXPECT_GE(*c.pet, best - 3.0 * step * (1.0 + V / v)) << i;
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);
}

// >= 500 random reversing instances: every safe exact plan keeps the worker
// at least r_worker + buffer from every rectangle and every reversing zone
// (sampled every 0.01 s), and its arrival equals the fine-grid oracle's
// within the grid's bound (a zone appears and vanishes at once, like a
// turn: a full step of relative motion keeps the conservative grid
// conservative across it).
TEST(ReversingPlanOracle, ExactPlansAreSafeFromBodyAndZoneAndAsEarlyAsTheGrid) {
  std::mt19937 rng(9090);
  const double dt = 0.1;
  oracle::PlanTally tally;
  int zoned = 0;
  for (int i = 0; i < 500; ++i) {
    const oracle::Instance in = box_oracle::random_reversing_instance(rng);
    const VelocityPlan e =
        plan_velocity(in.path, in.bodies, in.rw, in.v, in.depart, {PlanMode::exact, in.buffer});
    const double until = in.depart + in.path.length() / in.v + 40.0;
    const double vrel = in.v + oracle::max_body_speed(in.bodies);
    const auto cons = box_oracle::grid_arrival(in, dt, vrel * dt + 1e-6, true, until);
    const auto opt = box_oracle::grid_arrival(in, dt, -(in.v * dt + 1e-6), false, until + dt);
    const SafetyReport naive =
        evaluate_safety(naive_trajectory(in.path, in.v, in.depart), in.rw, in.bodies, in.buffer);
    for (const Conflict& c : naive.conflicts) zoned += c.part == BodyPart::reversing_zone;
    oracle::expect_between_grids(
        e, cons, opt, until, dt, [&] { return box_oracle::sampled_clearance(in, e); },
        "instance " + std::to_string(i), tally);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(tally.safe, 250);
  EXPECT_GT(tally.waited, 50);
  EXPECT_GT(zoned, 50);  // the zone is met often enough to matter
}

// The per-trip region index gives forbidden_regions' pieces, zones
// included, and its covered-goal test is sound against sampling body and
// zone (it may say "not covered" at a piece's end, where spans only touch).
TEST(ReversingZone, TheRegionIndexGivesTheZonePiecesOfForbiddenRegions) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> xy(0.0, 20.0), u(0.0, 1.0);
  int zones = 0, covered = 0;
  for (int i = 0; i < 200; ++i) {
    const auto in = box_oracle::random_reversing_instance(rng);
    const RegionQuery q{in.rw, in.buffer, in.v, in.depart, 200.0};
    const detail::RegionIndex index(in.bodies, q);
    const auto want = forbidden_regions(in.path, in.bodies, q);
    // The index gives forbidden_regions' pieces (the same values, in order)
    // but only those the worker can meet: one entirely before the worker can
    // reach its segment, or after the horizon, is left out (docs/spacetime.md,
    // "The roadmap search").
    const auto got = index.regions(in.path, in.depart);
    std::size_t k = 0;
    for (const RegionPiece& w : want) {
      const double reach = in.depart + in.path.cum()[w.segment] / in.v;
      const bool meets = w.box.t_max >= reach && w.box.t_min <= q.horizon && reach <= q.horizon;
      if (k < got.size() && std::tie(got[k].body, got[k].segment, got[k].piece) ==
                                std::tie(w.body, w.segment, w.piece)) {
        EXPECT_EQ(got[k].part, w.part) << i;
        EXPECT_EQ(got[k].box.t_min, w.box.t_min) << i;
        zones += got[k].part == BodyPart::reversing_zone;
        ++k;
      } else {
        EXPECT_FALSE(meets) << i << ": a piece the worker can meet is missing";
      }
    }
    EXPECT_EQ(k, got.size()) << i << ": a piece forbidden_regions does not give";
    for (int j = 0; j < 20; ++j) {
      const Vec2 p(xy(rng), xy(rng));
      const double t0 = 100.0 * u(rng), t1 = t0 + 3.0 * u(rng);
      double worst = -INFINITY;  // the largest, over samples, of the least clearance to any body
      for (double t = t0; t <= t1; t += 0.01) {
        double best = INFINITY;
        for (const auto& b : in.bodies)
          best = std::min(best, box_oracle::nearest(b, p, t) - in.rw - in.buffer);
        worst = std::max(worst, best);
      }
      // Sound: covered throughout means no sample is clear of every body and zone.
      if (index.blocked_throughout(p, t0, t1)) {
        EXPECT_LT(worst, 1e-9) << i << " " << j;
        ++covered;
      }
    }
  }
  EXPECT_GT(zones, 50);
  EXPECT_GT(covered, 20);
}

// Conflicts with the zone against sampling of the exact distance to the
// zone's rectangle, and the body's own against the body's.
TEST(ReversingSafety, ConflictsOfEachPartMatchSampling) {
  std::mt19937 rng(31);
  int zone_conflicts = 0;
  for (int i = 0; i < 200; ++i) {
    const oracle::Instance in = box_oracle::random_reversing_instance(rng);
    const Trajectory w = naive_trajectory(in.path, in.v, in.depart);
    const SafetyReport rep = evaluate_safety(w, in.rw, in.bodies, in.buffer);
    for (std::size_t b = 0; b < in.bodies.size(); ++b) {
      const double thr = box_oracle::threshold(in.bodies[b], in.rw, in.buffer);
      for (double t = w.start_time(); t <= w.end_time(); t += 0.005) {
        for (const BodyPart part : {BodyPart::body, BodyPart::reversing_zone}) {
          const double d = part == BodyPart::body
                               ? box_oracle::separation(in.bodies[b], w.position(t), t)
                               : box_oracle::zone_separation(in.bodies[b], w.position(t), t);
          bool reported = false;
          for (const Conflict& c : rep.conflicts)
            if (c.body == b && c.part == part && t >= c.begin - 1e-9 && t <= c.end + 1e-9)
              reported = true;
          if (d < thr * (1.0 - 1e-6)) {
            EXPECT_TRUE(reported) << "instance " << i << " t " << t;
          }
          if (d > thr + 0.05) {
            EXPECT_FALSE(reported) << "instance " << i << " t " << t;
          }
        }
      }
    }
    for (const Conflict& c : rep.conflicts) zone_conflicts += c.part == BodyPart::reversing_zone;
  }
  EXPECT_GT(zone_conflicts, 20);
}

// The periodic form carries the reverse flags of the full expansion, and
// headings follow them (opposite to the motion on a reversed leg, kept
// while standing after it).
TEST(ReversingRoute, RouteTimelineCarriesTheFlagsOfTheFullExpansion) {
  std::mt19937_64 rng(5150);
  std::uniform_real_distribution<double> coord(0.0, 100.0), unit(0.0, 1.0);
  int flagged = 0;
  for (int c = 0; c < 300; ++c) {
    RouteMotion m;
    const int points = 2 + static_cast<int>(rng() % 4);
    for (int i = 0; i < points; ++i) m.route.emplace_back(coord(rng), coord(rng));
    m.speed = 0.5 + 5.0 * unit(rng);
    m.pattern = static_cast<MotionPattern>(rng() % 3);
    m.start = unit(rng) < 0.5 ? 0.0 : 100.0 * unit(rng);
    if (unit(rng) < 0.3) m.until = m.start + 1.0 + 1000.0 * unit(rng);
    m.dwell = unit(rng) < 0.5 ? 0.0 : 5.0 * unit(rng);
    for (int i = 0; i < points; ++i) m.reverse.push_back(unit(rng) < 0.5);
    const double horizon = 2000.0;
    const Trajectory full = route_trajectory(m, horizon);
    const RouteTimeline periodic(m, horizon);
    for (int w = 0; w < 5; ++w) {
      const double t0 = horizon * unit(rng), t1 = t0 + 300.0 * unit(rng);
      const Trajectory got = periodic.window(t0, t1);
      const auto& k = full.knots;
      auto lo =
          std::lower_bound(k.begin(), k.end(), t0, [](const Knot& x, double t) { return x.t < t; });
      if (lo != k.begin()) --lo;
      ASSERT_LE(got.knots.size(), static_cast<std::size_t>(k.end() - lo));
      for (std::size_t i = 0; i < got.knots.size(); ++i) {
        EXPECT_NEAR(got.knots[i].t, lo[static_cast<std::ptrdiff_t>(i)].t, 1e-6) << c;
        EXPECT_EQ(got.knots[i].reverse, lo[static_cast<std::ptrdiff_t>(i)].reverse)
            << c << " knot " << i;
      }
    }
    // Flags against the rule: the knot leaving towards route[i] is flagged
    // when reverse[i] (for the way out; back-and-forth returns forwards).
    const std::size_t n = m.route.size();
    for (std::size_t i = 0; i + 1 < full.knots.size(); ++i) {
      const Knot& a = full.knots[i];
      const Knot& b = full.knots[i + 1];
      if (a.p == b.p) continue;  // standing: the flag has no motion to turn
      std::size_t target = n;
      for (std::size_t j = 0; j < n; ++j)
        if ((m.route[j] - b.p).norm() < 1e-9) target = j;
      if (target == n) continue;  // cut while driving
      const bool way_back = m.pattern == MotionPattern::back_and_forth &&
                            (m.route[(target + 1) % n] - a.p).norm() < 1e-9 && target + 1 < n;
      const bool want = !way_back && m.reverse[target];
      EXPECT_EQ(a.reverse, want) << c << " knot " << i;
      flagged += a.reverse;
      MovingBody body{"b", 0.0, full, BoxFootprint{4.0, 2.0}};
      const Vec2 d = (b.p - a.p).normalized();
      const Vec2 h = body_heading(body, 0.5 * (a.t + b.t));
      EXPECT_NEAR((h - (want ? Vec2(-d) : d)).norm(), 0.0, 1e-9) << c;
    }
  }
  EXPECT_GT(flagged, 300);
}

}  // namespace
}  // namespace sitesim::planning
