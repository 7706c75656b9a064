// Thinning of report.html's replay data against brute-force oracles, and the
// (s, t) outlines against the closed form and brute-force distances.
#include "report_st.h"
#include "report_thin.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace sitesim::cli::report {
namespace {

using activities::TripRecord;
using planning::Knot;
using planning::MovingBody;
using planning::Trajectory;
using planning::Vec2;

// A random walk with stops, turns and straight runs of several knots.
Trajectory random_trajectory(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> step(-5.0, 5.0), dt(0.1, 4.0), coin(0.0, 1.0);
  Trajectory tr;
  Knot k{0.0, {0.0, 0.0}};
  Vec2 v{1.0, 0.0};
  for (int i = 0; i < n; ++i) {
    tr.knots.push_back(k);
    const double c = coin(rng);
    if (c < 0.3) v = Vec2(step(rng), step(rng));  // turn
    const double d = dt(rng);
    k.t += d;
    if (c > 0.85) continue;  // stand still
    k.p += v * d;
  }
  return tr;
}

double max_deviation(const Trajectory& a, const Trajectory& b, double t0, double t1) {
  double worst = 0.0;
  for (int i = 0; i <= 4000; ++i) {
    const double t = t0 + (t1 - t0) * i / 4000.0;
    worst = std::max(worst, (a.position(t) - b.position(t)).norm());
  }
  return worst;
}

TEST(ReportThin, DecimatedMotionStaysWithinToleranceOnRandomTrajectories) {
  std::mt19937 rng(8);
  for (int c = 0; c < 60; ++c) {
    const Trajectory tr = random_trajectory(rng, 200);
    const double tol = 0.05 + 0.1 * (c % 5);
    const Trajectory thin{decimate_knots(tr.knots, tol)};
    EXPECT_LE(thin.knots.size(), tr.knots.size());
    EXPECT_EQ(thin.knots.front().t, tr.knots.front().t);
    EXPECT_EQ(thin.knots.back().t, tr.knots.back().t);
    EXPECT_LE(max_deviation(tr, thin, tr.start_time(), tr.end_time()), tol + 1e-9) << "case " << c;
  }
}

// A zigzag of growing amplitude: every split of Douglas-Peucker peels off
// the last knot, which would cost n^2 / 2 deviations; the work budget keeps
// the rest and the result is still within the tolerance.
TEST(ReportThin, DecimationOfAGrowingZigzagIsBoundedAndExact) {
  Trajectory tr;
  const int n = 20000;
  for (int i = 0; i < n; ++i)
    tr.knots.push_back({double(i), Vec2(0.0, (i % 2 ? 1.0 : -1.0) * i * 0.01)});
  const Trajectory thin{decimate_knots(tr.knots, 0.5)};
  EXPECT_EQ(thin.knots.front().t, 0.0);
  EXPECT_EQ(thin.knots.back().t, double(n - 1));
  EXPECT_LE(max_deviation(tr, thin, 0.0, n - 1.0), 0.5 + 1e-9);
  for (const Knot& k : tr.knots) {  // at every original knot, not only at 4001 samples
    ASSERT_LE((thin.position(k.t) - k.p).norm(), 0.5 + 1e-9) << k.t;
  }
}

TEST(ReportThin, DecimationDropsKnotsOfAConstantVelocityRun) {
  Trajectory tr;
  for (int i = 0; i <= 100; ++i) tr.knots.push_back({i * 0.5, Vec2(i * 1.0, i * 2.0)});
  EXPECT_EQ(decimate_knots(tr.knots, 1e-6).size(), 2u);
}

TEST(ReportThin, DecimationKeepsTheStartOfAStop) {
  // Driving then standing: dropping the middle knot would be 5 units off at t = 10.
  const std::vector<Knot> ks{{0.0, {0.0, 0.0}}, {10.0, {10.0, 0.0}}, {20.0, {10.0, 0.0}}};
  EXPECT_EQ(decimate_knots(ks, 1.0).size(), 3u);
  EXPECT_EQ(decimate_knots(ks, 5.0).size(), 2u);
}

TEST(ReportThin, MergedWindowsCoverExactlyTheUnion) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> start(0.0, 100.0), len(0.0, 8.0);
  for (int c = 0; c < 50; ++c) {
    std::vector<Window> ws;
    for (int i = 0; i < 20; ++i) {
      const double a = start(rng);
      ws.push_back({a, a + len(rng)});
    }
    const std::vector<Window> merged = merge_windows(ws);
    for (std::size_t i = 1; i < merged.size(); ++i) EXPECT_LT(merged[i - 1].t1, merged[i].t0);
    for (double t = 0.0; t <= 110.0; t += 0.137) {
      const auto in = [t](const Window& w) { return w.t0 <= t && t <= w.t1; };
      EXPECT_EQ(std::any_of(ws.begin(), ws.end(), in),
                std::any_of(merged.begin(), merged.end(), in))
          << t;
    }
  }
}

TEST(ReportThin, ReplayKnotsFollowTheBodyInsideEveryWindow) {
  std::mt19937 rng(5);
  const Trajectory tr = random_trajectory(rng, 400);
  const std::vector<Window> ws = merge_windows({{10.0, 60.0}, {200.0, 260.5}, {500.0, 501.0}});
  const Trajectory replay{replay_knots(tr, ws, 0.2)};
  for (const Knot& k : replay.knots)
    EXPECT_TRUE(std::any_of(ws.begin(), ws.end(),
                            [&](const Window& w) { return w.t0 <= k.t && k.t <= w.t1; }));
  for (const Window& w : ws) EXPECT_LE(max_deviation(tr, replay, w.t0, w.t1), 0.2 + 1e-9);
}

std::vector<TripRecord> trips_with_notable(std::size_t n, const std::vector<std::size_t>& notable) {
  std::vector<TripRecord> trips(n);
  for (std::size_t i = 0; i < n; ++i) {
    trips[i].index = static_cast<std::int64_t>(i);
    trips[i].status = planning::PlanStatus::safe;
  }
  for (std::size_t i : notable) trips[i].naive_conflicts = 1;
  return trips;
}

TEST(ReportThin, SelectsEveryTripUnderTheCap) {
  const auto chosen = select_trips(trips_with_notable(40, {}), 40);
  ASSERT_EQ(chosen.size(), 40u);
  for (std::size_t i = 0; i < 40; ++i) EXPECT_EQ(chosen[i], i);
}

TEST(ReportThin, SelectionKeepsNotableTripsAndSpreadsTheRest) {
  const auto trips = trips_with_notable(5000, {17, 2500, 4999});
  const auto chosen = select_trips(trips, 100);
  ASSERT_EQ(chosen.size(), 100u);
  EXPECT_TRUE(std::is_sorted(chosen.begin(), chosen.end()));
  EXPECT_EQ(std::adjacent_find(chosen.begin(), chosen.end()), chosen.end());
  for (std::size_t i : {17u, 2500u, 4999u})
    EXPECT_TRUE(std::binary_search(chosen.begin(), chosen.end(), i)) << i;
  // Evenly spread: no gap between picks much larger than 5000 / 100.
  for (std::size_t i = 1; i < chosen.size(); ++i) EXPECT_LE(chosen[i] - chosen[i - 1], 60u);
  EXPECT_EQ(chosen, select_trips(trips, 100));
}

TEST(ReportThin, NotableTripsTakeAtMostHalfTheCap) {
  std::vector<std::size_t> many(300);
  for (std::size_t i = 0; i < many.size(); ++i) many[i] = i;
  const auto trips = trips_with_notable(1000, many);
  const auto chosen = select_trips(trips, 100);
  ASSERT_EQ(chosen.size(), 100u);
  const auto notable =
      std::count_if(chosen.begin(), chosen.end(), [](std::size_t i) { return i < 300; });
  EXPECT_GE(notable, 50);
  EXPECT_LT(notable, 100);
}

// Distance between the worker at arc length s and the body at time t.
double separation(const planning::WorkerPath& path, const MovingBody& body, double s, double t) {
  return (path.position(s) - body.trajectory.position(t)).norm();
}

TEST(ReportSt, PerpendicularCrossingBlocksTwoRadiiOverSpeedClosedForm) {
  // Worker along x; a body crossing x = 50 upwards at speed V (docs/spacetime.md:
  // the blocked window at the crossing point is 2R/V, the extent along the path 2R/sin 90).
  const double V = 2.0, R = 0.5 + 1.5 + 1.0;
  MovingBody body{"truck", 1.5, {{{0.0, Vec2(50.0, -100.0)}, {100.0, Vec2(50.0, 100.0)}}}};
  StQuery q{0.5, 1.0, 1.0, 0.0, 100.0, 400, 41};
  const auto outlines = trip_region_outlines({Vec2(0, 0), Vec2(100, 0)}, {body}, q);
  ASSERT_EQ(outlines.size(), 1u);
  double s_lo = 1e9, s_hi = -1e9, t_lo = 1e9, t_hi = -1e9;
  for (const auto& v : outlines[0].st) {
    s_lo = std::min(s_lo, v[0]), s_hi = std::max(s_hi, v[0]);
    if (std::abs(v[0] - 50.0) < 1e-9 + 2 * R / 40)
      t_lo = std::min(t_lo, v[1]), t_hi = std::max(t_hi, v[1]);
  }
  EXPECT_NEAR(s_hi - s_lo, 2 * R, 1e-6);
  EXPECT_NEAR(t_hi - t_lo, 2 * R / V, 1e-6);
  EXPECT_NEAR(0.5 * (t_lo + t_hi), 50.0, 1e-6);
}

TEST(ReportSt, OutlinesLieInTheForbiddenSetAndCoverItsCoreOnRandomCases) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> xy(0.0, 60.0);
  int inside_checks = 0, core_checks = 0;
  for (int c = 0; c < 25; ++c) {
    const std::vector<Vec2> pts{Vec2(xy(rng), xy(rng)), Vec2(xy(rng), xy(rng)),
                                Vec2(xy(rng), xy(rng))};
    std::vector<MovingBody> bodies;
    for (int b = 0; b < 2; ++b) {
      Trajectory tr;
      for (int k = 0; k < 6; ++k) tr.knots.push_back({k * 15.0, Vec2(xy(rng), xy(rng))});
      bodies.push_back({"b" + std::to_string(b), 2.0, tr});
    }
    const StQuery q{0.5, 1.5, 0.5, 0.0, 90.0, 4000, 16};
    const double R = q.worker_radius + 2.0 + q.safety_buffer;
    const planning::WorkerPath wp(pts);
    const auto outlines = trip_region_outlines(pts, bodies, q);
    for (const auto& o : outlines) {
      const std::size_t n = o.st.size() / 2;  // bottom chain then top chain reversed
      for (std::size_t i = 0; i < n; ++i) {
        const auto& lo = o.st[i];
        const auto& hi = o.st[o.st.size() - 1 - i];
        EXPECT_LE(separation(wp, bodies[o.body], lo[0], 0.5 * (lo[1] + hi[1])), R + 1e-6);
        ++inside_checks;
      }
    }
    // Brute force: a grid point well inside some body's forbidden set lies in an outline.
    for (double s = 0.0; s <= wp.length(); s += wp.length() / 60.0) {
      for (double t = 0.0; t <= 90.0; t += 0.75) {
        for (std::size_t b = 0; b < bodies.size(); ++b) {
          // Pieces a worker cannot reach yet are pruned (RegionQuery::depart): skip t < s / speed.
          if (t < s / q.worker_speed || separation(wp, bodies[b], s, t) >= 0.9 * R) continue;
          const bool covered =
              std::any_of(outlines.begin(), outlines.end(), [&](const RegionOutline& o) {
                planning::Polygon poly;
                for (const auto& v : o.st) poly.emplace_back(v[0], v[1]);
                return o.body == b &&
                       planning::locate(Vec2(s, t), poly, 1e-6) != planning::Side::outside;
              });
          EXPECT_TRUE(covered) << "case " << c << " s " << s << " t " << t;
          ++core_checks;
        }
      }
    }
  }
  EXPECT_GT(inside_checks, 100);
  EXPECT_GT(core_checks, 100);
}

TEST(ReportSt, KeepsAtMostTheCapOfPieces) {
  MovingBody body{"truck",
                  1.0,
                  {{{0.0, Vec2(50.0, -10.0)},
                    {10.0, Vec2(50.0, 10.0)},
                    {20.0, Vec2(50.0, -10.0)},
                    {30.0, Vec2(50.0, 10.0)}}}};
  StQuery q{0.5, 1.0, 0.0, 0.0, 40.0, 2, 8};
  EXPECT_EQ(trip_region_outlines({Vec2(0, 0), Vec2(100, 0)}, {body}, q).size(), 2u);
}

// A square traced through many collinear points thins to its four corners:
// every other vertex lies on a chord (height 0).
TEST(ReportThin, OutlineOfASquareWithCollinearPointsIsItsCorners) {
  planning::Polygon sq;
  for (int i = 0; i < 1000; ++i) sq.emplace_back(i * 0.1, 0.0);
  for (int i = 0; i < 1000; ++i) sq.emplace_back(100.0, i * 0.1);
  for (int i = 0; i < 1000; ++i) sq.emplace_back(100.0 - i * 0.1, 100.0);
  for (int i = 0; i < 1000; ++i) sq.emplace_back(0.0, 100.0 - i * 0.1);
  const planning::Polygon out = thin_outline(sq, 1e-9, kMaxOutlineVertices);
  EXPECT_EQ(out, (planning::Polygon{{0, 0}, {100, 0}, {100, 100}, {0, 100}}));
}

// A 100,000-vertex star keeps at most the cap, as an in-order subsequence of
// its vertices, and no thinned vertex moves: the outline stays between the
// star's inner and outer radius.
TEST(ReportThin, OutlineOfAHugeStarIsCappedSubsequence) {
  planning::Polygon star;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n, r = i % 2 == 0 ? 300.0 : 250.0;
    star.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  const planning::Polygon out = thin_outline(star, 0.5, kMaxOutlineVertices);
  EXPECT_LE(out.size(), kMaxOutlineVertices);
  EXPECT_GE(out.size(), kMaxOutlineVertices / 2);
  std::size_t k = 0;
  for (const Vec2& p : out) {
    while (k < star.size() && star[k] != p) ++k;
    ASSERT_LT(k, star.size()) << "not an in-order subsequence";
  }
  EXPECT_EQ(thin_outline(star, 0.5, kMaxOutlineVertices), out);  // deterministic
  EXPECT_EQ(thin_outline(star, 0.0, n), star);                   // nothing within 0 of a chord
}

TEST(ReportThin, OutlineNeverDropsBelowATriangle) {
  const planning::Polygon tri{{0, 0}, {1, 0}, {0, 1}};
  EXPECT_EQ(thin_outline(tri, 10.0, 3), tri);
  const planning::Polygon quad{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_EQ(thin_outline(quad, 10.0, 3).size(), 3u);
}

}  // namespace
}  // namespace sitesim::cli::report
