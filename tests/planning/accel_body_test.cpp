// Accelerating bodies and boxes turning in place (docs/spacetime.md,
// "Accelerating bodies", "Turning in place", "Reversing"): drive_run against closed forms
// and an independent fine-grid fastest-profile oracle; exact plans against
// dense sampling of the TRUE motion (its closed-form trapezoids, dwells and
// rotating boxes, not the planner's chords) and against fine-grid oracles.
#include "sitesim/planning/drive_profile.h"
#include "sitesim/planning/forbidden_region.h"
#include "sitesim/planning/moving_body.h"
#include "sitesim/planning/safety.h"
#include "sitesim/planning/velocity_plan.h"

#include "box_oracle.h"
#include "velocity_oracle.h"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace sitesim::planning {
namespace {

constexpr double kPi = std::numbers::pi;

// ---- An independent model of the true motion ------------------------------

/// One leg from rest to rest: trapezoid, or triangle when too short (closed form).
struct Leg {
  double L, v, a, d;
  double peak() const { return std::min(v, std::sqrt(2.0 * a * d * L / (a + d))); }
  double ta() const { return peak() / a; }
  double td() const { return peak() / d; }
  double tc() const {
    const double p = peak();
    return std::max(0.0, L - p * p / (2.0 * a) - p * p / (2.0 * d)) / p;
  }
  double time() const { return ta() + tc() + td(); }
  double s(double tau) const {
    const double p = peak(), Ta = ta(), Tc = tc();
    if (tau <= 0.0) return 0.0;
    if (tau < Ta) return 0.5 * a * tau * tau;
    if (tau < Ta + Tc) return p * p / (2.0 * a) + p * (tau - Ta);
    const double u = std::min(tau - Ta - Tc, td());
    return std::min(L, p * p / (2.0 * a) + p * Tc + p * u - 0.5 * d * u * u);
  }
};

/// A body going back and forth between A and B from `start`: each leg from
/// rest to rest, then `dwell`, then (turn_rate > 0) a half turn at that rate.
/// `reversing`: the leg to B is driven backwards (route A, {reverse: B}), so
/// it faces A throughout and never turns; `zone` long behind it on that leg.
struct TrueBody {
  Vec2 A, B;
  double speed, accel, decel, dwell, start, turn_rate;  // turn_rate rad/s
  std::optional<BoxFootprint> box;
  double radius;
  bool reversing = false;
  double zone = 0.0;

  Leg leg() const { return {(B - A).norm(), speed, accel, decel}; }
  double turn() const { return turn_rate > 0.0 && !reversing ? kPi / turn_rate : 0.0; }
  struct State {
    Vec2 p;
    double heading;  // radians
    bool turning;
    bool zone = false;  // the reversing zone is behind it
  };
  State at(double t) const {
    const Vec2 d0 = (B - A).normalized();
    const double h0 = std::atan2(d0.y(), d0.x());
    if (t <= start) return {A, reversing ? h0 + kPi : h0, false};
    const Leg g = leg();
    const double half = g.time() + dwell + turn();
    const double tau = t - start;
    const auto k = static_cast<long>(std::floor(tau / half));
    const double r = tau - static_cast<double>(k) * half;
    const bool back = k % 2 == 1;
    const Vec2 P = back ? B : A, Q = back ? A : B, dir = back ? Vec2(-d0) : d0;
    const double h = back || reversing ? h0 + kPi : h0;
    if (r < g.time()) return {P + dir * g.s(r), h, false, reversing && !back && zone > 0.0};
    if (r < g.time() + dwell) return {Q, h, false};
    return {Q, h + turn_rate * (r - g.time() - dwell), true};
  }
  MovingBody planned() const {
    RouteMotion m;
    m.route = {A, B};
    m.speed = speed;
    m.pattern = MotionPattern::back_and_forth;
    m.start = start;
    m.dwell = dwell;
    m.dynamics = {accel, decel, turn_rate};
    if (reversing) m.reverse = {false, true};
    MovingBody b{"b", radius, route_trajectory(m, 400.0), box, first_leg_heading(m)};
    set_drive_allowances(b, m.dynamics);
    b.reversing_zone = zone;
    return b;
  }
};

/// The exact distance from p to the true body at t (to its rectangle for a
/// box, by Boost.Geometry; to its centre for a disk). `disk_while_turning`:
/// a turning box as the disk of its half-diagonal (the planner's model).
double true_separation(const TrueBody& b, const Vec2& p, double t,
                       bool disk_while_turning = false) {
  namespace bg = boost::geometry;
  using P = bg::model::d2::point_xy<double>;
  const TrueBody::State s = b.at(t);
  if (!b.box) return (p - s.p).norm();
  const double a = 0.5 * b.box->length, w = 0.5 * b.box->width;
  if (s.turning && disk_while_turning) return std::max(0.0, (p - s.p).norm() - std::hypot(a, w));
  const Vec2 h(std::cos(s.heading), std::sin(s.heading)), n(-h.y(), h.x());
  auto rectangle = [&](const Vec2& c, double ha) {
    bg::model::polygon<P, false> poly;
    for (const auto& [x, y] : {std::pair(ha, -w), std::pair(ha, w), std::pair(-ha, w),
                               std::pair(-ha, -w), std::pair(ha, -w)}) {
      const Vec2 q = c + h * x + n * y;
      bg::append(poly.outer(), P(q.x(), q.y()));
    }
    return bg::distance(P(p.x(), p.y()), poly);
  };
  const double body = rectangle(s.p, a);
  // Reversing: the zone's rectangle behind the rear (docs/spacetime.md, "Reversing").
  return s.zone ? std::min(body, rectangle(s.p - h * (a + 0.5 * b.zone), 0.5 * b.zone)) : body;
}

double threshold(const TrueBody& b, double rw, double buffer) {
  return rw + buffer + (b.box ? 0.0 : b.radius);
}

/// The fastest rest-to-rest motion over piecewise-constant limits on a grid
/// of `n` steps per span: forward and backward passes v^2 <= v_prev^2 + 2 a
/// dx (the lower limit of both sides at a span boundary), then within each
/// step the fastest motion between its end speeds under its limit (up at a,
/// cruise, down at d). Gives the time and the arc length at any time.
struct GridProfile {
  std::vector<double> x, t, v, dx, lim;  // per grid point / step
  double a, d;
  GridProfile(const std::vector<DriveSpan>& spans, double a_, double d_, int n) : a(a_), d(d_) {
    for (const DriveSpan& sp : spans) {
      const double L = (sp.to - sp.from).norm();
      for (int i = 0; i < n; ++i) dx.push_back(L / n), lim.push_back(sp.speed);
    }
    const std::size_t m = dx.size();
    v.assign(m + 1, 0.0);  // at rest at both ends
    for (std::size_t i = 1; i < m; ++i) v[i] = std::min(lim[i - 1], lim[i]);
    for (std::size_t i = 0; i < m; ++i)
      v[i + 1] = std::min(v[i + 1], std::sqrt(v[i] * v[i] + 2.0 * a * dx[i]));
    for (std::size_t i = m; i-- > 0;)
      v[i] = std::min(v[i], std::sqrt(v[i + 1] * v[i + 1] + 2.0 * d * dx[i]));
    x.assign(1, 0.0);
    t.assign(1, 0.0);
    for (std::size_t i = 0; i < m; ++i) {
      const Step st = step(i);
      x.push_back(x.back() + dx[i]);
      t.push_back(t.back() + st.ta + st.tc + st.td);
    }
  }
  struct Step {
    double p, ta, tc, td;
  };
  Step step(std::size_t i) const {
    const double v0 = v[i], v1 = v[i + 1];
    const double p = std::max(
        {std::min(lim[i], std::sqrt((2.0 * a * d * dx[i] + d * v0 * v0 + a * v1 * v1) / (a + d))),
         v0, v1});
    const double la = (p * p - v0 * v0) / (2.0 * a), ld = (p * p - v1 * v1) / (2.0 * d);
    return {p, (p - v0) / a, std::max(0.0, dx[i] - la - ld) / p, (p - v1) / d};
  }
  double time() const { return t.back(); }
  double s_at(double tt) const {
    if (tt <= 0.0) return 0.0;
    if (tt >= t.back()) return x.back();
    const std::size_t i =
        static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), tt) - t.begin()) - 1;
    const Step st = step(i);
    const double v0 = v[i];
    double tau = tt - t[i];
    if (tau < st.ta) return x[i] + v0 * tau + 0.5 * a * tau * tau;
    double s0 = x[i] + (st.p * st.p - v0 * v0) / (2.0 * a);
    tau -= st.ta;
    if (tau < st.tc) return s0 + st.p * tau;
    s0 += st.p * st.tc;
    tau = std::min(tau - st.tc, st.td);
    return std::min(x[i + 1], s0 + st.p * tau - 0.5 * d * tau * tau);
  }
};

/// The point at arc length s along the spans.
Vec2 along(const std::vector<DriveSpan>& spans, double s) {
  for (const DriveSpan& sp : spans) {
    const double L = (sp.to - sp.from).norm();
    if (s <= L) return sp.from + (sp.to - sp.from) * (s / L);
    s -= L;
  }
  return spans.back().to;
}

// ---- drive_run against closed forms ---------------------------------------

// A truck from rest (a = 1, v = 10) over 200 m: 10 s up to speed (50 m),
// 100 m at 10 m/s (10 s), 10 s down: 30 s; every knot of the first phase on
// x = t^2 / 2, sub-pieces at most sqrt(8 * 0.02 / 1) = 0.4 s long.
TEST(DriveRun, TrapezoidFollowsTheClosedForm) {
  const DriveDynamics dyn{1.0, 0.0, 0.0};
  const auto knots = drive_run(speed_spans({{0, 0}, {200, 0}}, 10.0, {}), dyn, 0.0);
  ASSERT_FALSE(knots.empty());
  EXPECT_NEAR(knots.back().t, 30.0, 1e-9);
  EXPECT_EQ(knots.back().p, Vec2(200, 0));
  double prev = 0.0;
  for (const Knot& k : knots) {
    if (k.t <= 10.0 + 1e-9 || prev >= 20.0 - 1e-9) {
      EXPECT_LE(k.t - prev, sub_piece_seconds(1.0) + 1e-9);
    }
    prev = k.t;
    if (k.t <= 10.0) {
      EXPECT_NEAR(k.p.x(), 0.5 * k.t * k.t, 1e-9) << k.t;
    }
    if (k.t >= 20.0) {
      EXPECT_NEAR(k.p.x(), 200.0 - 0.5 * (30.0 - k.t) * (30.0 - k.t), 1e-9) << k.t;
    }
  }
  EXPECT_NEAR(sub_piece_seconds(1.0), 0.4, 1e-12);
}

// A short leg never reaches the speed: a triangle. L = 20, a = 1, d = 2:
// peak sqrt(2 a d L / (a + d)) = sqrt(80 / 3), time peak (1/a + 1/d).
TEST(DriveRun, ShortLegIsATriangle) {
  const DriveDynamics dyn{1.0, 2.0, 0.0};
  const auto knots = drive_run(speed_spans({{0, 0}, {0, 20}}, 10.0, {}), dyn, 5.0);
  const double peak = std::sqrt(80.0 / 3.0);
  EXPECT_NEAR(knots.back().t, 5.0 + peak * 1.5, 1e-9);
  // The knot nearest the peak time is on the speed-up parabola.
  for (const Knot& k : knots)
    if (k.t - 5.0 <= peak) {
      EXPECT_NEAR(k.p.y(), 0.5 * (k.t - 5.0) * (k.t - 5.0), 1e-9);
    }
}

// A zone x in [40, 60] limited to 2 m/s on a 100 m leg at 10 m/s, no
// acceleration: 40/10 + 20/2 + 40/10 = 18 s, knots at the zone's edges.
TEST(DriveRun, SpeedZoneCutsTheLegAtItsBoundary) {
  const SpeedZone zone{{{40, -5}, {60, -5}, {60, 5}, {40, 5}}, 2.0};
  const auto spans = speed_spans({{0, 0}, {100, 0}}, 10.0, {zone});
  ASSERT_EQ(spans.size(), 3u);
  EXPECT_NEAR(spans[0].to.x(), 40.0, 1e-12);
  EXPECT_EQ(spans[1].speed, 2.0);
  const auto knots = drive_run(spans, {}, 0.0);
  ASSERT_EQ(knots.size(), 3u);
  EXPECT_NEAR(knots[0].t, 4.0, 1e-12);
  EXPECT_NEAR(knots[1].t, 14.0, 1e-12);
  EXPECT_NEAR(knots[2].t, 18.0, 1e-12);
  // With a = d = 1 it enters the zone at 2 m/s: on [0, 40] from rest up to
  // a peak p and down to 2 m/s, p^2 / 2 + (p^2 - 4) / 2 = 40 (10 m/s is
  // not reached), so p = sqrt(42) and it takes p + (p - 2) s.
  const auto slow = drive_run(spans, {1.0, 0.0, 0.0}, 0.0);
  const double p = std::sqrt(42.0);
  const double first = p + (p - 2.0);
  const double zone_time = 10.0;
  double t40 = -1.0, t60 = -1.0;
  for (const Knot& k : slow) {
    if (std::abs(k.p.x() - 40.0) < 1e-9) t40 = k.t;
    if (std::abs(k.p.x() - 60.0) < 1e-9) t60 = k.t;
  }
  EXPECT_NEAR(t40, first, 1e-9);
  EXPECT_NEAR(t60 - t40, zone_time, 1e-9);
  // After the zone: 2 -> peak q and down to 0 over 40 m: (q^2 - 4)/2 + q^2/2 = 40, q = sqrt(42).
  EXPECT_NEAR(slow.back().t - t60, (p - 2.0) + p, 1e-9);
}

// Random runs (1-4 spans, random limits, a != d): the total time equals the
// fine-grid fastest-profile oracle's; every knot is a point of the oracle's
// true motion; the chords between knots stay within kChordSlack of it
// (sampled at 20 points of every chord).
TEST(DriveRun, MatchesTheGridOracleAndStaysWithinTheChordSlack) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> xy(0.0, 60.0), sp(0.5, 12.0), acc(0.2, 3.0);
  std::uniform_int_distribution<int> nspan(1, 4);
  double worst = 0.0;
  for (int i = 0; i < 500; ++i) {
    std::vector<DriveSpan> spans;
    Vec2 at(xy(rng), xy(rng));
    for (int k = nspan(rng); k > 0; --k) {
      const Vec2 to(xy(rng), xy(rng));
      spans.push_back({at, to, sp(rng)});
      at = to;
    }
    const double a = acc(rng), d = acc(rng);
    const auto knots = drive_run(spans, {a, d, 0.0}, 0.0);
    const GridProfile truth(spans, a, d, 200);
    EXPECT_NEAR(knots.back().t, truth.time(), 1e-6 * (1.0 + truth.time())) << "instance " << i;
    Knot prev{0.0, spans.front().from};
    for (const Knot& k : knots) {
      EXPECT_LT((k.p - along(spans, truth.s_at(k.t))).norm(), 1e-6)
          << "instance " << i << " t " << k.t;
      for (int q = 1; q < 20; ++q) {
        const double tt = prev.t + (k.t - prev.t) * q / 20.0;
        const Vec2 chord = prev.p + (k.p - prev.p) * (q / 20.0);
        const double dev = (chord - along(spans, truth.s_at(tt))).norm();
        worst = std::max(worst, dev);
        EXPECT_LE(dev, kChordSlack + 1e-6) << "instance " << i << " t " << tt;
      }
      prev = k;
    }
  }
  EXPECT_GT(worst,
            0.5 * kChordSlack);  // the bound is nearly reached: sub-pieces are not needlessly short
}

// ---- Hand case: a truck accelerating from rest ----------------------------

// A disk truck (radius 1) at rest at (0, 0) drives up the y axis from t = 0
// at a = 1 (speed 100: it is still speeding up at y = 32, y = t^2 / 2). A
// worker walks the line y = 32 from x = -20 at 1 m/s from t = -12 (radius 0.5, buffer 0:
// R = 1.5). The truck's front reaches the line at sqrt(2 * 30.5) = 7.81 s
// and its back leaves it at sqrt(2 * 33.5) = 8.19 s. Crossing at x
// (|x| < R) the worker must pass after y(t) >= 32 + sqrt(R^2 - x^2), i.e.
// t >= sqrt(2 (32 + sqrt(R^2 - x^2))); with MOVE lines t = tau + s the
// earliest level is tau* = max over x of that less (x + 20), arrival tau* + 40.
TEST(AcceleratingTruck, WorkerCrossesBehindItAsTheClosedFormSays) {
  RouteMotion m;
  m.route = {{0, 0}, {0, 1000}};
  m.speed = 100.0;
  m.dynamics = {1.0, 0.0, 0.0};
  MovingBody truck{"truck", 1.0, route_trajectory(m, 200.0)};
  set_drive_allowances(truck, m.dynamics);
  EXPECT_EQ(truck.slack, kChordSlack);
  for (const Knot& k : truck.trajectory.knots)
    if (k.t <= 20.0) {
      EXPECT_NEAR(k.p.y(), 0.5 * k.t * k.t, 1e-9);
    }
  const WorkerPath path({{-20, 32}, {20, 32}});
  const auto earliest = [](double R) {
    double best = -1e9;
    for (double x = -R; x <= R; x += 1e-5)
      best = std::max(
          best, std::sqrt(2.0 * (32.0 + std::sqrt(std::max(0.0, R * R - x * x)))) - (x + 20.0));
    return best + 40.0;
  };
  const VelocityPlan p = plan_velocity(path, {truck}, 0.5, 1.0, -12.0, {PlanMode::exact, 0.0});
  ASSERT_EQ(p.status, PlanStatus::safe);
  EXPECT_GE(p.arrive, earliest(1.5) - 1e-6);  // never earlier than the true motion allows
  EXPECT_LE(p.arrive, earliest(1.5 + 2.0 * kChordSlack) + 1e-6);  // at most the slack's worth later
  EXPECT_NEAR(earliest(1.5), 29.5116, 1e-4);  // tau* = -10.4884: the worker waits 1.51 s
  EXPECT_GT(p.wait, 1.0);
  // The naive walk (departing at -12 s it meets the truck's centre line at
  // t = 8 where the truck is at y = 32) is a conflict.
  const SafetyReport naive = evaluate_safety(naive_trajectory(path, 1.0, -12.0), 0.5, {truck}, 0.0);
  EXPECT_EQ(naive.conflicts.size(), 1u);
  EXPECT_LT(naive.conflicts[0].min_separation, 0.05);
}

// ---- Turning in place -----------------------------------------------------

// A 6 x 2 box at (10, 0) that arrives from -x and turns to +y at 90 deg/s
// (1 s) before driving on: during the turn its region is the disk of the
// half-diagonal sqrt(10) (+ r), so a worker standing 2.5 m from its centre
// along the diagonal (outside the box at either heading) is in conflict.
TEST(TurningBox, TurnIsCoveredByTheHalfDiagonalDisk) {
  RouteMotion m;
  m.route = {{0, 0}, {10, 0}, {10, 20}};
  m.speed = 5.0;
  m.dynamics = {0.0, 0.0, kPi / 2.0};
  MovingBody b{"box", 0.0, route_trajectory(m, 100.0), BoxFootprint{6.0, 2.0}};
  set_drive_allowances(b, m.dynamics);
  ASSERT_TRUE(b.turns_in_place);
  // Arrives at 2 s, turns until 3 s, then 4 s to (10, 20).
  EXPECT_NEAR(b.trajectory.knots.back().t, 7.0, 1e-9);
  const Vec2 spot(10.0 + 1.8, 1.8);  // 2.55 m from the centre, 0.8 m off both headings' boxes
  const Trajectory stand{{{2.2, spot}, {2.8, spot}}};
  const SafetyReport r = evaluate_safety(stand, 0.3, {b}, 0.0);
  EXPECT_EQ(r.conflicts.size(), 1u);
  MovingBody instant = b;
  instant.turns_in_place = false;  // heading changes at once: the box at either heading misses it
  EXPECT_TRUE(evaluate_safety(stand, 0.3, {instant}, 0.0).conflicts.empty());
}

// ---- The oracle: >= 500 seeded instances ----------------------------------

struct AccelInstance {
  oracle::Instance in;
  std::vector<TrueBody> truth;
};

/// The worker of oracle::random_worker and 1-3 true bodies shuttling
/// between two random points (speed 0.5..3, accel 0.3..3 and a decel equal
/// to it half the time, start 0..10, a dwell 0..2 at the ends 30% of the
/// time); `kind` then gives each its footprint and manner (a box turning in
/// place, a disk, a reversing box) from the same generator.
template <class Kind>
AccelInstance random_true_instance(std::mt19937& rng, Kind&& kind) {
  std::uniform_real_distribution<double> xy(0.0, 20.0), sp(0.5, 3.0), acc(0.3, 3.0), u(0.0, 1.0);
  std::uniform_int_distribution<int> nbody(1, 3);
  AccelInstance out{oracle::random_worker(rng), {}};
  const int n = nbody(rng);
  for (int b = 0; b < n; ++b) {
    TrueBody t{{xy(rng), xy(rng)},
               {xy(rng), xy(rng)},
               sp(rng),
               acc(rng),
               0.0,
               0.0,
               10.0 * u(rng),
               0.0,
               std::nullopt,
               0.0};
    t.decel = u(rng) < 0.5 ? t.accel : acc(rng);
    t.dwell = u(rng) < 0.3 ? 2.0 * u(rng) : 0.0;
    kind(t);
    out.truth.push_back(t);
    out.in.bodies.push_back(t.planned());
  }
  return out;
}

AccelInstance random_accel_instance(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return random_true_instance(rng, [&](TrueBody& t) {
    if (u(rng) < 0.5) {
      t.box = BoxFootprint{2.0 + 5.0 * u(rng), 1.0 + 1.5 * u(rng)};
      if (u(rng) < 0.6) t.turn_rate = (30.0 + 90.0 * u(rng)) * kPi / 180.0;
    } else {
      t.radius = 0.5 + 1.5 * u(rng);
    }
  });
}

/// Earliest arrival on the (s, t) grid against the true bodies (cells free
/// when every body is at least threshold + margin away at the grid time).
std::optional<double> true_grid_arrival(const AccelInstance& ai, double dt, double margin,
                                        bool conservative, double until, bool disk_while_turning) {
  const oracle::Instance& in = ai.in;
  return oracle::grid_search(in, dt, conservative, until, [&](const Vec2& p, double t) {
    for (const TrueBody& b : ai.truth) {
      const double reach =
          threshold(b, in.rw, in.buffer) + margin +
          (b.box ? std::hypot(0.5 * b.box->length + b.zone, 0.5 * b.box->width) : 0.0);
      if ((p - b.at(t).p).norm() >= reach) continue;
      if (true_separation(b, p, t, disk_while_turning) < threshold(b, in.rw, in.buffer) + margin)
        return false;
    }
    return true;
  });
}

// >= 500 random instances with accelerating disks and boxes (some turning in
// place): every safe exact plan keeps the worker clear of the TRUE bodies
// (sampled every 0.01 s, exact point-to-box distance), it is never earlier
// than the optimistic grid on the true motion allows (- dt), and never later
// than the conservative grid (margin: a step of relative motion + the chord
// slack; a turning box as its half-diagonal disk, the planner's model).
TEST(AccelPlanOracle, SafePlansNeverTouchTheTrueBodyAndMatchTheGrid) {
  std::mt19937 rng(2027);
  const double dt = 0.1;
  oracle::PlanTally tally;
  int turning = 0;
  for (int i = 0; i < 500; ++i) {
    const AccelInstance ai = random_accel_instance(rng);
    const oracle::Instance& in = ai.in;
    for (const TrueBody& b : ai.truth) turning += b.turn_rate > 0.0;
    const VelocityPlan e =
        plan_velocity(in.path, in.bodies, in.rw, in.v, in.depart, {PlanMode::exact, in.buffer});
    const double until = in.depart + in.path.length() / in.v + 40.0;
    double vmax = 0.0;
    for (const TrueBody& b : ai.truth) vmax = std::max(vmax, b.speed);
    const double vrel = in.v + vmax;
    const auto cons = true_grid_arrival(ai, dt, vrel * dt + kChordSlack + 1e-6, true, until, true);
    const auto opt = true_grid_arrival(ai, dt, -(in.v * dt + 1e-6), false, until + dt, false);
    oracle::expect_between_grids(
        e, cons, opt, until, dt,
        [&] {
          return box_oracle::sampled_min(
              in.path, e, ai.truth, [&](const TrueBody& b, const Vec2& q, double t) {
                return true_separation(b, q, t) - threshold(b, in.rw, in.buffer);
              });
        },
        "instance " + std::to_string(i), tally);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(tally.safe, 250);
  EXPECT_GT(tally.waited, 50);
  EXPECT_GT(turning, 100);
}

// The route generator against the true model: every knot of an accelerating
// back-and-forth body (with dwell and a turn rate) is a point of the true
// motion, and between knots the chords stay within the slack.
TEST(AccelRoute, KnotsAreOnTheTrueMotionAndChordsWithinTheSlack) {
  std::mt19937 rng(5);
  for (int i = 0; i < 200; ++i) {
    const AccelInstance ai = random_accel_instance(rng);
    for (std::size_t b = 0; b < ai.truth.size(); ++b) {
      const TrueBody& t = ai.truth[b];
      const MovingBody& m = ai.in.bodies[b];
      for (const Knot& k : m.trajectory.knots) {
        if (k.t > 300.0) break;
        EXPECT_LT((k.p - t.at(k.t).p).norm(), 1e-6) << "instance " << i << " t " << k.t;
      }
      for (double s = 0.0; s < 120.0; s += 0.01)
        EXPECT_LE((m.trajectory.position(s) - t.at(s).p).norm(), m.slack + 1e-6)
            << "instance " << i << " t " << s;
    }
  }
}

// ---- Reversing with acceleration ------------------------------------------

/// Boxes only, most of them reversing to B with a zone behind; some turn in
/// place (those that do not reverse) and some dwell.
AccelInstance random_reversing_instance(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return random_true_instance(rng, [&](TrueBody& t) {
    t.box = BoxFootprint{2.0 + 5.0 * u(rng), 1.0 + 1.5 * u(rng)};
    t.reversing = u(rng) < 0.7;
    if (t.reversing) t.zone = 1.0 + 5.0 * u(rng);
    if (u(rng) < 0.4) t.turn_rate = (30.0 + 90.0 * u(rng)) * kPi / 180.0;
  });
}

// >= 500 random instances of accelerating boxes reversing with a zone: the
// zone follows the drive profile (every knot of a reversed run is flagged),
// grown by the same chord slack as the body. Every safe exact plan keeps
// the worker clear of the TRUE body and zone (sampled every 0.01 s, exact
// point-to-rectangle distance); it is never later than the conservative
// grid on the true motion allows, nor earlier than the optimistic one.
TEST(ReversingAccel, SafePlansNeverTouchTheTrueBodyOrZoneAndMatchTheGrid) {
  std::mt19937 rng(4242);
  const double dt = 0.1;
  oracle::PlanTally tally;
  int zoned = 0;
  for (int i = 0; i < 500; ++i) {
    const AccelInstance ai = random_reversing_instance(rng);
    const oracle::Instance& in = ai.in;
    const VelocityPlan e =
        plan_velocity(in.path, in.bodies, in.rw, in.v, in.depart, {PlanMode::exact, in.buffer});
    const double until = in.depart + in.path.length() / in.v + 40.0;
    double vmax = 0.0;
    for (const TrueBody& b : ai.truth) vmax = std::max(vmax, b.speed);
    const double vrel = in.v + vmax;
    const auto cons = true_grid_arrival(ai, dt, vrel * dt + kChordSlack + 1e-6, true, until, true);
    const auto opt = true_grid_arrival(ai, dt, -(in.v * dt + 1e-6), false, until + dt, false);
    const SafetyReport naive =
        evaluate_safety(naive_trajectory(in.path, in.v, in.depart), in.rw, in.bodies, in.buffer);
    for (const Conflict& c : naive.conflicts) zoned += c.part == BodyPart::reversing_zone;
    oracle::expect_between_grids(
        e, cons, opt, until, dt,
        [&] {
          // The planned bodies' motion is known up to 400 s (then they
          // stand): the body and its zone are sampled up to there.
          return box_oracle::sampled_min(
              in.path, e, ai.truth, [&](const TrueBody& b, const Vec2& q, double t) {
                return t > 399.0 ? INFINITY
                                 : true_separation(b, q, t) - threshold(b, in.rw, in.buffer);
              });
        },
        "instance " + std::to_string(i), tally);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(tally.safe, 250);
  EXPECT_GT(tally.waited, 50);
  EXPECT_GT(zoned, 50);  // the zones are met, not just carried
}

// The route generator with reversing: every knot is on the true motion, the
// chords stay within the slack, and the trajectory is flagged reversed (and
// faces A) exactly while it drives to B.
TEST(ReversingAccel, KnotsAreOnTheTrueMotionAndFlaggedWhileReversing) {
  std::mt19937 rng(6);
  int reversed = 0;
  for (int i = 0; i < 100; ++i) {
    const AccelInstance ai = random_reversing_instance(rng);
    for (std::size_t b = 0; b < ai.truth.size(); ++b) {
      const TrueBody& t = ai.truth[b];
      const MovingBody& m = ai.in.bodies[b];
      for (const Knot& k : m.trajectory.knots) {
        if (k.t > 300.0) break;
        EXPECT_LT((k.p - t.at(k.t).p).norm(), 1e-6) << "instance " << i << " t " << k.t;
      }
      for (double s = 0.005; s < 60.0; s += 0.05) {
        EXPECT_LE((m.trajectory.position(s) - t.at(s).p).norm(), m.slack + 1e-6)
            << "instance " << i << " t " << s;
        const TrueBody::State st = t.at(s);
        if (st.turning) continue;
        const bool moving = m.trajectory.velocity(s).norm() > 1e-9;
        if (!moving) continue;  // the zone exists on moving pieces only
        EXPECT_EQ(body_reversing(m, s), st.zone) << "instance " << i << " t " << s;
        reversed += body_reversing(m, s);
        const Vec2 h = body_heading(m, s);
        EXPECT_LT((h - Vec2(std::cos(st.heading), std::sin(st.heading))).norm(), 1e-6)
            << "instance " << i << " t " << s;
      }
    }
  }
  EXPECT_GT(reversed, 500);
}

}  // namespace
}  // namespace sitesim::planning
