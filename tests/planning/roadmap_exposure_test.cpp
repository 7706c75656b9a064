// The least-exposure plan over the roadmap (roadmap_exposure.cpp) against a
// brute force: every loopless route of small random roadmaps (Yen's k
// shortest paths, k large enough to list them all), each planned by the
// single-path fallback, scored by the independent safety evaluator.
#include "sitesim/planning/path_search.h"
#include "sitesim/planning/roadmap.h"
#include "sitesim/planning/roadmap_search.h"
#include "sitesim/planning/safety.h"
#include "sitesim/planning/velocity_plan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace sitesim::planning {
namespace {

Polygon box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

std::vector<Polygon> random_obstacles(std::mt19937& rng) {
  std::uniform_real_distribution<double> c(6.0, 24.0), half(1.5, 4.0);
  std::vector<Polygon> out;
  for (int k = 2 + static_cast<int>(rng() % 3); k > 0; --k) {
    const double x = c(rng), y = c(rng), w = half(rng), h = half(rng);
    out.push_back(box(x - w, y - h, x + w, y + h));
  }
  return out;
}

// Busy traffic, and sometimes a body parked on the goal or near the start:
// many trips without a safe plan in a short window.
std::vector<MovingBody> random_bodies(std::mt19937& rng, const Vec2& start, const Vec2& goal) {
  std::uniform_real_distribution<double> xy(0.0, 30.0), sp(0.5, 2.5), rad(0.5, 1.5), u(0.0, 1.0);
  std::vector<MovingBody> out;
  for (int b = 3 + static_cast<int>(rng() % 5); b > 0; --b) {
    RouteMotion m;
    for (int k = 2 + static_cast<int>(rng() % 2); k > 0; --k)
      m.route.emplace_back(xy(rng), xy(rng));
    m.speed = sp(rng);
    m.pattern = MotionPattern::back_and_forth;
    m.start = 10.0 * u(rng);
    out.push_back({"m" + std::to_string(out.size()), rad(rng), route_trajectory(m, 300.0)});
  }
  const double pick = u(rng);
  if (pick < 0.3)
    out.push_back({"on_goal", rad(rng), {{{0.0, goal + Vec2(u(rng) - 0.5, u(rng) - 0.5)}}}});
  if (pick > 0.8)
    out.push_back(
        {"near_start", rad(rng), {{{0.0, start + Vec2(2.0 * u(rng) - 1.0, 2.0 * u(rng) - 1.0)}}}});
  return out;
}

// The polyline without the points where it goes straight on (as
// k_shortest_paths returns it).
std::vector<Vec2> straight_dropped(const std::vector<Vec2>& pts) {
  std::vector<Vec2> out;
  for (const Vec2& p : pts) {
    if (!out.empty() && out.back() == p) continue;
    if (out.size() >= 2) {
      const Vec2 a = out.back() - out[out.size() - 2], b = p - out.back();
      if (std::abs(a.x() * b.y() - a.y() * b.x()) <= 1e-12 * a.norm() * b.norm() &&
          a.dot(b) > 0.0) {
        out.back() = p;
        continue;
      }
    }
    out.push_back(p);
  }
  return out;
}

double exposure_of(const WorkerPath& path, const VelocityPlan& plan,
                   const std::vector<MovingBody>& bodies, double rw, double buffer) {
  if (path.empty()) return 0.0;
  return evaluate_conflicts(plan_trajectory(path, plan), rw, bodies, buffer).exposure;
}

TEST(RoadmapLeastExposure, MatchesTheBruteForceOverEveryLooplessRoute) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> xy(1.0, 29.0), u(0.0, 1.0);
  int instances = 0, off_shortest = 0, attempts = 0;
  std::size_t pruned = 0;
  while (instances < 300) {
    ASSERT_LT(++attempts, 20000) << "too few unavoidable instances";
    const Roadmap roadmap = build_roadmap(box(0, 0, 30, 30), random_obstacles(rng), {2.0, false});
    const double rw = 0.3 + 0.3 * u(rng), v = 1.0 + u(rng), buffer = 0.3 * u(rng),
                 depart = 5.0 * u(rng);
    const Vec2 start(xy(rng), xy(rng)), goal(xy(rng), xy(rng));
    const PathQuery q{start, goal, rw, false};
    const auto all = k_shortest_paths(roadmap, q, 300);
    if (all.front().status != PathStatus::found || all.size() >= 300 || all.size() < 2) continue;
    const auto bodies = random_bodies(rng, start, goal);
    const double horizon = depart + 1.1 * all.front().length / v + 4.0;
    const RoadmapTrip trip{rw, v, buffer, depart, horizon};
    RoadmapSearch search(roadmap, q);
    ASSERT_EQ(search.status(), PathStatus::found);
    if (search.earliest(bodies, trip)) continue;  // a safe plan: not this test's case
    ++instances;
    // The routes: the search's (walked as it walks arcs) are Yen's loopless
    // paths on the same roadmap, the same polylines once points where the
    // walk goes straight on are dropped (they matter: the single-path
    // fallback's candidates depend on the segments), in the same order.
    const auto routes = search.routes(1000);
    ASSERT_EQ(routes.size(), all.size()) << instances;
    for (std::size_t k = 0; k < all.size(); ++k) {
      EXPECT_EQ(straight_dropped(routes[k].points), all[k].points) << instances << " route " << k;
      EXPECT_NEAR(routes[k].length, all[k].length, 1e-9 * all[k].length)
          << instances << " route " << k;
    }
    // The brute force: every loopless route (the shortest, and every other
    // one walkable by the horizon), its single-path least-exposure plan, the
    // least exposure; ties by arrival, then length.
    PlanOptions o;
    o.safety_buffer = buffer;
    o.horizon = horizon;
    double best = std::numeric_limits<double>::infinity(), best_arrive = 0.0,
           shortest_exposure = 0.0;
    std::size_t walkable = 0;
    for (std::size_t k = 0; k < routes.size(); ++k) {
      if (k > 0 && depart + routes[k].length / v > horizon) continue;
      ++walkable;
      const WorkerPath path(routes[k].points);
      const VelocityPlan plan = least_exposure_plan(path, bodies, rw, v, depart, o);
      const double e = exposure_of(path, plan, bodies, rw, buffer);
      if (k == 0) shortest_exposure = e;
      if (walkable == 1 || e < best - 1e-9 * (1 + best) ||
          (std::abs(e - best) <= 1e-9 * (1 + best) && plan.arrive < best_arrive)) {
        best = e;
        best_arrive = plan.arrive;
      }
    }
    ExposureRoute got = least_exposure_route(search, bodies, trip, 1000);
    if (walkable == 1) {
      EXPECT_TRUE(std::isnan(got.exposure)) << instances;  // nothing to compare: not measured
      got.exposure = exposure_of(WorkerPath(got.route.points), got.route.plan, bodies, rw, buffer);
    }
    ASSERT_TRUE(got.complete) << instances;
    EXPECT_EQ(got.routes + got.pruned, walkable) << instances;
    pruned += got.pruned;
    EXPECT_EQ(got.route.plan.status, PlanStatus::unavoidable) << instances;
    // Its exposure is the plan's, as the safety evaluator measures it.
    EXPECT_NEAR(exposure_of(WorkerPath(got.route.points), got.route.plan, bodies, rw, buffer),
                got.exposure, 1e-9)
        << instances;
    EXPECT_NEAR(got.exposure, best, 1e-6 * (1 + best)) << instances;
    if (std::abs(got.exposure - best) <= 1e-9 * (1 + best)) {
      EXPECT_NEAR(got.route.plan.arrive, best_arrive, 1e-6) << instances;
    }
    // Never worse than the shortest route's fallback (what was executed before).
    EXPECT_LE(got.exposure, shortest_exposure + 1e-9) << instances;
    off_shortest += got.exposure < shortest_exposure - 1e-6;
    // The plan arrives by the horizon unless it is a walk without waiting.
    if (got.route.plan.wait > 0.0) {
      EXPECT_LE(got.route.plan.arrive, horizon + 1e-9) << instances;
    }
  }
  EXPECT_GT(off_shortest, 10);  // routes other than the shortest do win
  EXPECT_GT(pruned, 0u);        // the exposure floor is exercised
}

TEST(RoadmapLeastExposure, TakesTheRouteRoundATruckParkedOnTheShortestOne) {
  // A block off-centre: two ways round, the southern one shorter; a truck
  // parks on it for good and another body stands on the goal, so no route
  // has a safe plan: the executed plan goes round the parked truck (it pays
  // only the goal's exposure, which every route pays).
  const Roadmap roadmap = build_roadmap(box(0, 0, 40, 30), {box(10, 8, 30, 22)}, {2.0, false});
  RoadmapSearch search(roadmap, {{2, 14}, {38, 14}, 0.5});
  ASSERT_EQ(search.status(), PathStatus::found);
  ASSERT_LT(search.shortest().points[2].y(), 14.0);  // the southern way
  const std::vector<MovingBody> bodies{{"parked", 1.5, {{{0.0, Vec2(20, 4)}}}},
                                       {"on_goal", 1.0, {{{0.0, Vec2(38.5, 14)}}}}};
  const RoadmapTrip trip{0.5, 1.5, 0.0, 0.0, 100.0};
  ASSERT_FALSE(search.earliest(bodies, trip));
  const ExposureRoute got = least_exposure_route(search, bodies, trip, 8);
  double y = 0.0;
  for (const Vec2& p : got.route.points) y += p.y() - 14.0;
  EXPECT_GT(y, 0.0);  // the northern way
  PlanOptions o;
  o.horizon = trip.horizon;
  const WorkerPath shortest(search.shortest().points);
  const double before = exposure_of(
      shortest, least_exposure_plan(shortest, bodies, 0.5, 1.5, 0.0, o), bodies, 0.5, 0.0);
  EXPECT_LT(got.exposure, before);
  EXPECT_GT(got.routes, 1u);
}

}  // namespace
}  // namespace sitesim::planning
