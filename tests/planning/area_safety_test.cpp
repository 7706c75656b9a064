// Conflicts of bodies with a work area (evaluate_area) against a hand case
// and against a sampled oracle: the body centre's distance to the polygon
// from planning::locate and planning::boundary_distance every 1 ms.
#include "sitesim/planning/area_safety.h"
#include "sitesim/planning/machine.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace sitesim::planning {
namespace {

double area_distance(const Vec2& p, const Polygon& a) {
  return locate(p, a, 0.0) == Side::outside ? boundary_distance(p, a) : 0.0;
}

TEST(AreaSafety, ATruckPassingASquareZoneHasTheClosedFormConflict) {
  // Zone [40, 60] x [14, 20]; a truck of radius 2 along y = 10 at 5 m/s from
  // x = 10; worker radius 0.5, buffer 1: R = 3.5, the truck's centre is 4
  // below the zone, so it never conflicts; along y = 12 (2 below) it does
  // while x is in [40 - sqrt(3.5^2 - 2^2), 60 + sqrt(3.5^2 - 2^2)].
  const Polygon zone{{40, 14}, {60, 14}, {60, 20}, {40, 20}};
  const MovingBody far{"far", 2.0, {{{0.0, Vec2(10, 10)}, {16.0, Vec2(90, 10)}}}};
  EXPECT_TRUE(evaluate_area(zone, 0.5, {far}, 1.0, 0.0, 100.0).conflicts.empty());
  const MovingBody near{"near", 2.0, {{{0.0, Vec2(10, 12)}, {16.0, Vec2(90, 12)}}}};
  const SafetyReport r = evaluate_area(zone, 0.5, {near}, 1.0, 0.0, 100.0);
  ASSERT_EQ(r.conflicts.size(), 1u);
  const double h = std::sqrt(3.5 * 3.5 - 4.0);
  const Conflict& c = r.conflicts[0];
  EXPECT_NEAR(c.begin, (40.0 - h - 10.0) / 5.0, 1e-6);
  EXPECT_NEAR(c.end, (60.0 + h - 10.0) / 5.0, 1e-6);
  EXPECT_NEAR(c.min_separation, 2.0, 1e-9);
  EXPECT_NEAR(c.at.y(), 14.0, 1e-9);  // the zone's point closest to the truck
  ASSERT_TRUE(c.ttc);                 // until the centre is 2.5 from the corner (40, 14)
  EXPECT_NEAR(*c.ttc, ((40.0 - std::sqrt(2.5 * 2.5 - 4.0)) - (40.0 - h)) / 5.0, 1e-6);
  EXPECT_FALSE(c.pet);
  EXPECT_NEAR(r.exposure, c.end - c.begin, 1e-12);
}

TEST(AreaSafety, ABodyDrivingThroughTheZoneIsAtZeroSeparation) {
  const Polygon zone{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const MovingBody through{"x", 1.0, {{{0.0, Vec2(-20, 5)}, {40.0, Vec2(20, 5)}}}};
  const SafetyReport r = evaluate_area(zone, 0.5, {through}, 0.0, 0.0, 40.0);
  ASSERT_EQ(r.conflicts.size(), 1u);
  EXPECT_NEAR(r.conflicts[0].begin, 20.0 - 1.5, 1e-6);
  EXPECT_NEAR(r.conflicts[0].end, 30.0 + 1.5, 1e-6);
  EXPECT_EQ(r.conflicts[0].min_separation, 0.0);
  ASSERT_TRUE(r.conflicts[0].ttc);
  EXPECT_NEAR(*r.conflicts[0].ttc, 0.0,
              1e-6);  // the 1.5 threshold and contact coincide without a buffer
}

TEST(AreaSafety, AStandingBoxCountsAsItsCircumscribedDisk) {
  const Polygon zone{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  // A 6 x 8 box (circumscribed radius 5) standing 5.4 right of the zone: R = 0.5 + 5 = 5.5.
  MovingBody box{"box", 0.0, {{{0.0, Vec2(15.4, 5)}}}, BoxFootprint{6.0, 8.0}};
  const SafetyReport r = evaluate_area(zone, 0.5, {box}, 0.0, 2.0, 7.0);
  ASSERT_EQ(r.conflicts.size(), 1u);
  EXPECT_NEAR(r.conflicts[0].begin, 2.0, 1e-12);
  EXPECT_NEAR(r.conflicts[0].end, 7.0, 1e-12);
  EXPECT_NEAR(r.exposure, 5.0, 1e-12);
  box.trajectory.knots[0].p = Vec2(15.6, 5);
  EXPECT_TRUE(evaluate_area(zone, 0.5, {box}, 0.0, 2.0, 7.0).conflicts.empty());
}

// A star-shaped (so simple) polygon of n vertices round c.
Polygon star(std::mt19937_64& rng, const Vec2& c, int n) {
  std::uniform_real_distribution<double> rad(2.0, 9.0), jitter(0.0, 0.8);
  Polygon p;
  for (int i = 0; i < n; ++i) {
    const double a = (i + jitter(rng)) * 2.0 * std::numbers::pi / n;
    const double r = rad(rng);
    p.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
  }
  return p;
}

TEST(AreaSafety, RandomZonesAndBodiesAgreeWithTheSampledDistance) {
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> pos(-25.0, 25.0), rad(0.3, 3.0), dt(0.5, 6.0);
  constexpr double kStep = 1e-3;
  int with_conflicts = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Polygon zone = star(rng, Vec2(0, 0), 3 + trial % 8);
    MovingBody body{"b", rad(rng), {}};
    double t = 0.0;
    for (int k = 0; k < 5; ++k) {
      body.trajectory.knots.push_back({t, Vec2(pos(rng), pos(rng))});
      if (k == 2)
        body.trajectory.knots.push_back({t + 1.0, body.trajectory.knots.back().p});  // a stop
      t = body.trajectory.knots.back().t + dt(rng);
    }
    const double wr = 0.5, buffer = trial % 2 ? 1.0 : 0.0, t0 = 0.0, t1 = t;
    const double R = wr + body.radius + buffer;
    const SafetyReport r = evaluate_area(zone, wr, {body}, buffer, t0, t1);
    with_conflicts += r.conflicts.empty() ? 0 : 1;
    double sampled_exposure = 0.0;
    for (double s = t0; s < t1; s += kStep) {
      const double d = area_distance(body.trajectory.position(s), zone);
      bool in = false;
      for (const Conflict& c : r.conflicts) in = in || (s >= c.begin && s <= c.end);
      // Off by at most a step at the ends of a conflict (speeds are below 100 per s).
      if (std::abs(d - R) > 0.2) {
        EXPECT_EQ(in, d < R) << "trial " << trial << " t " << s << " d " << d << " R " << R;
      }
      if (d < R) sampled_exposure += kStep;
    }
    EXPECT_NEAR(r.exposure, sampled_exposure, 0.05 + 0.01 * sampled_exposure) << "trial " << trial;
    for (const Conflict& c : r.conflicts) {
      double least = 1e300;
      for (double s = c.begin; s <= c.end; s += kStep)
        least = std::min(least, area_distance(body.trajectory.position(s), zone));
      EXPECT_LE(c.min_separation, least + 1e-9) << "trial " << trial;
      EXPECT_GE(c.min_separation, least - 0.2) << "trial " << trial;
      EXPECT_NEAR(area_distance(body.trajectory.position(c.min_time), zone), c.min_separation,
                  1e-6);
      EXPECT_LE(c.min_separation, R);
    }
  }
  EXPECT_GT(with_conflicts, 15);  // the oracle is exercised
}

// An upper bound of the distance from a part's pose to the area: the least
// over points of its rectangle (a 9 x 3 grid), less its rounding radius.
double sampled_part_distance(const PartPose& p, const Polygon& a) {
  const Vec2 side(-p.heading.y(), p.heading.x());
  double best = 1e300;
  for (int i = 0; i <= 8; ++i)
    for (int j = 0; j <= 2; ++j) {
      const Vec2 q =
          p.centre + p.heading * (p.ha * (i / 4.0 - 1.0)) + side * (p.hb * (j / 1.0 - 1.0));
      best = std::min(best, area_distance(q, a));
    }
  return std::max(0.0, best - p.radius);
}

TEST(AreaSafety, AnExcavatorsBoomOverTheZoneIsAConflictNotItsPivotAlone) {
  // Standing at dig (boom along +x, reach 8) until its first cycle at 1000 s:
  // the boom lies over the zone [6, 10] x [-1, 1] although the pivot is 6 away.
  ExcavatorSpec e;
  e.dig = 0.0;
  e.dump = std::numbers::pi / 2;
  const auto m = std::make_shared<Machine>(e, CycleSchedule{1000.0, std::nullopt, {}}, 0.25);
  const Polygon zone{{6, -1}, {10, -1}, {10, 1}, {6, 1}};
  const SafetyReport r =
      evaluate_area(zone, 0.5, machine_bodies("ex", m, 0.0, 2000.0), 0.0, 0.0, 10.0);
  ASSERT_FALSE(r.conflicts.empty());
  EXPECT_NEAR(r.exposure, 10.0, 1e-9);  // the whole span, counted once for the machine
  // Beyond every point the machine can reach (extent + the worker's radius): none.
  double far = 0.0;
  for (MachinePart part : m->parts()) far = std::max(far, m->extent(part));
  const double x = far + 0.5 + 0.1;
  const Polygon beyond{{x, -1}, {x + 4, -1}, {x + 4, 1}, {x, 1}};
  EXPECT_TRUE(evaluate_area(beyond, 0.5, machine_bodies("ex", m, 0.0, 2000.0), 0.0, 0.0, 10.0)
                  .conflicts.empty());
}

TEST(AreaSafety, RandomExcavatorsNeverComeNearTheZoneOutsideAConflict) {
  // Whenever a sampled point of a part comes within r_w + buffer of the zone
  // (so the part truly does), that part's body is in a reported conflict.
  std::mt19937_64 rng(20261223);
  std::uniform_real_distribution<double> pos(-12.0, 12.0), ang(-3.1, 3.1), rate(0.2, 1.0);
  int near_samples = 0;
  for (int trial = 0; trial < 40; ++trial) {
    ExcavatorSpec e;
    e.base = Vec2(pos(rng), pos(rng));
    e.dig = ang(rng);
    e.dump = e.dig + (trial % 2 ? 1.0 : -1.0) * (0.5 + std::abs(ang(rng)) * 0.8);
    e.swing_rate = rate(rng);
    e.dwell_dig = 2.0;
    e.dwell_dump = 1.0;
    const auto m = std::make_shared<Machine>(e, CycleSchedule{5.0, std::nullopt, {}}, 0.25);
    const auto bodies = machine_bodies("ex", m, 0.0, 200.0);
    const Polygon zone = star(rng, Vec2(0, 0), 3 + trial % 6);
    const double wr = 0.5, buffer = trial % 2 ? 1.0 : 0.0, t0 = 0.0, t1 = 60.0;
    const SafetyReport r = evaluate_area(zone, wr, bodies, buffer, t0, t1);
    for (double s = t0; s < t1; s += 0.05)
      for (std::size_t b = 0; b < bodies.size(); ++b) {
        const auto pose = m->pose(bodies[b].part, s);
        if (!pose || sampled_part_distance(*pose, zone) >= wr + buffer) continue;
        ++near_samples;
        bool in = false;
        for (const Conflict& c : r.conflicts)
          in = in || (c.body == b && s >= c.begin && s <= c.end);
        EXPECT_TRUE(in) << "trial " << trial << " part " << part_name(bodies[b].part) << " t " << s;
      }
  }
  EXPECT_GT(near_samples, 1000);  // the check is exercised
}

}  // namespace
}  // namespace sitesim::planning
