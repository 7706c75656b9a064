// A trip sees every layout of its window: the roadmaps of the layouts in
// force during it chained at shared places (docs/runner.md, "Layout changes
// during a trip"). Hand cases whose arrival is derived by hand (a route that
// needs both the way a removal opens and the way round an obstacle put up in
// the same window), and seeded random sites against a brute-force
// time-expanded search on the chained (union) graph, every safe plan sampled
// every 0.01 s against every obstacle while present and every body.
#include "layout_oracle.h"
#include "plan_position.h"
#include "scenario_text.h"
#include "trip_layout.h"

#include "../planning/roadmap_search_oracle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"
#include "sitesim/planning/path_search.h"
#include "sitesim/planning/roadmap_cache.h"
#include "sitesim/planning/roadmap_search.h"
#include "sitesim/planning/velocity_plan.h"

namespace sitesim::activities {
namespace {

using test::load_text;
using test::present_at;
using test::Rect;
using test::rect_distance;

// A corridor 20 m wide (y in [40, 60], its roadmap the centre line y = 50)
// closed by a wall at x in [58, 62]; a fence at x in [26, 30] from the
// corridor's south side up to y = 54 (the way round it: the 6 m gap above).
// The worker (radius 0.5, 1 m/s, buffer 0) walks (10, 50) -> (90, 50) from 0.
std::string corridor(const std::string& fence, const std::string& activities) {
  return R"(sitesim: 2
site:
  boundary: [[0, 40], [100, 40], [100, 60], [0, 60]]
  points: {west: [10, 50], east: [90, 50]}
  obstacles:
    - {id: wall, rect: {min: [58, 40], max: [62, 60]}}
    - {id: fence, rect: {min: [26, 40], max: [30, 54]})" +
         fence + R"(}
workers:
  - {id: crew, radius: 0.5, speed: 1.0, trips: [{from: west, to: east, depart: 0}]}
activities:
)" + activities +
         R"(planning: {search: roadmap, safety_buffer: 0}
run: {horizon: 1h}
)";
}

const std::vector<Rect> kCorridor{{58, 40, 62, 60}, {26, 40, 30, 54}};

// The worker reaches the wall (round the fence) well before it goes at 80 s,
// stops where the wall's ring of stand-ins (radius 0.15, centres every
// 20 / 67 m on its west face, the nearest 0.149 m off the centre line) keeps
// it sqrt(0.65^2 - 0.149^2) = 0.633 m off the face, and walks the last
// 90 - 58 + 0.633 m on the centre line when the wall goes.
const double kHandArrival = 80.0 + 90.0 - 58.0 + std::sqrt(0.65 * 0.65 - 0.149 * 0.149);

TEST(TripEpochs, AWayOpenedByARemovalAndAWayRoundAFencePutUpInTheSameWindow) {
  // The wall stands until 80 s; the fence goes up at 5 s, before the worker
  // (at x = 15 then) can pass its place. No single roadmap of before has the
  // route: the one of the obstacles present all along (none) has only the
  // centre line, which the fence cuts for good; the one of every obstacle of
  // the window (both) has no way through the wall. The layout from 80 s on
  // (fence, no wall) has both.
  const std::string text =
      corridor(", initially: absent",
               "  - {id: strip, duration: 80, on_finish: {remove: [wall]}}\n"
               "  - {id: before, duration: 5}\n"
               "  - {id: up, after: [before], duration: 1h, layout: {add: [fence]}}\n");
  const RunResult r = run_scenario(load_text(text), {});
  const ReplicationResult& rep = r.replications.at(0);
  ASSERT_EQ(rep.trips.size(), 1u);
  const TripRecord& t = rep.trips.at(0);
  ASSERT_EQ(t.status, planning::PlanStatus::safe) << t.reason;
  EXPECT_NEAR(t.arrive, kHandArrival, 2e-3);
  EXPECT_NEAR(t.wait, t.arrive - t.length, 1e-6);  // one speed: what is not walking is waiting
  EXPECT_GT(t.length, 80.0 + 2.0);                 // round the fence
  EXPECT_LT(t.length, 80.0 + 12.0);
  for (double s = t.depart; s <= t.arrive; s += 0.01) {
    const Vec2 p = test::worker_at(t, s);
    for (int j = 0; j < 2; ++j)
      if (present_at(rep.epochs, j, s)) {
        ASSERT_GE(rect_distance(p, kCorridor[j]) - 0.5, -1e-6) << s;
      }
  }
}

TEST(TripEpochs, RoundAFenceOfOneLayoutThenThroughAWallOfTheNext) {
  // Wall and fence stand at departure and both go at 80 s. Round the fence
  // (a way of the departure layout only) and through the wall's place (a way
  // of the layout after 80 s only): the chained roadmaps join them where the
  // layouts share the centre line between the two. Searched on either
  // layout's roadmap alone (as before the chaining) the worker waits at the
  // fence until 80 s and arrives at 144.6 s.
  const std::string text =
      corridor("", "  - {id: strip, duration: 80, on_finish: {remove: [wall, fence]}}\n");
  const RunResult r = run_scenario(load_text(text), {});
  const ReplicationResult& rep = r.replications.at(0);
  const TripRecord& t = rep.trips.at(0);
  ASSERT_EQ(t.status, planning::PlanStatus::safe) << t.reason;
  EXPECT_NEAR(t.arrive, kHandArrival, 2e-3);
  EXPECT_GT(t.length, 80.0 + 2.0);
  for (double s = t.depart; s <= t.arrive; s += 0.01) {
    const Vec2 p = test::worker_at(t, s);
    for (int j = 0; j < 2; ++j)
      if (present_at(rep.epochs, j, s)) {
        ASSERT_GE(rect_distance(p, kCorridor[j]) - 0.5, -1e-6) << s;
      }
  }
}

// Random sites: a 45 m square with a 3 x 3 grid of blocks (corridors between
// them), some missing; gates across the corridors, each standing from 0 or
// put up at a random time, and taken down at a random time or never.
struct Instance {
  Site site;
  std::vector<Rect> rects;
  std::vector<std::vector<std::pair<double, double>>> presence;  // per obstacle: [from, to)
  std::vector<LayoutEpoch> epochs;
  std::vector<planning::MovingBody> bodies;
  Vec2 start, goal;
};

Instance random_instance(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Instance in;
  in.site.boundary = {{0, 0}, {45, 0}, {45, 45}, {0, 45}};
  auto add = [&](const Rect& r, std::vector<std::pair<double, double>> when) {
    Obstacle o;
    o.id = "o" + std::to_string(in.rects.size());
    o.polygon = {{r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}};
    in.site.obstacles.push_back(o);
    in.rects.push_back(r);
    in.presence.push_back(std::move(when));
  };
  const double kForever = 1e9;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (u(rng) < 0.8)
        add({15.0 * i + 3, 15.0 * j + 3, 15.0 * i + 12, 15.0 * j + 12}, {{0.0, kForever}});
  // Gates: across a corridor (x or y in [12, 18] or [27, 33]), between two
  // block rows, full width or leaving a 2.5 m side gap.
  const int gates = 2 + static_cast<int>(rng() % 4);
  for (int g = 0; g < gates; ++g) {
    const double c = rng() % 2 ? 12.0 : 27.0,
                 along = 15.0 * static_cast<double>(rng() % 3) + 6.0 + 3.0 * u(rng);
    const double gap = u(rng) < 0.4 ? 2.5 : 0.0;
    const bool left = rng() % 2;
    const double lo = c + (left ? gap : 0.0), hi = c + 6.0 - (left ? 0.0 : gap);
    const Rect r = rng() % 2 ? Rect{lo, along, hi, along + 1.0} : Rect{along, lo, along + 1.0, hi};
    const double a = 40.0 * u(rng), b = a + 5.0 + 50.0 * u(rng), kind = u(rng);
    if (kind < 0.3)
      add(r, {{0.0, a}});  // taken down at a
    else if (kind < 0.6)
      add(r, {{a, kForever}});  // put up at a
    else if (kind < 0.85)
      add(r, {{a, b}});  // put up, then taken down
    else
      add(r, {{0.0, a}, {b, kForever}});  // down for a while
  }
  // Epochs: a new layout at every change.
  std::vector<double> times{0.0};
  for (const auto& p : in.presence)
    for (const auto& [a, b] : p) {
      if (a > 0.0) times.push_back(a);
      if (b < kForever) times.push_back(b);
    }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  for (double t : times) {
    LayoutEpoch e{t, {}};
    for (std::size_t k = 0; k < in.presence.size(); ++k)
      for (const auto& [a, b] : in.presence[k])
        if (a <= t && t < b) e.present.push_back(static_cast<int>(k));
    in.epochs.push_back(std::move(e));
  }
  // Start and goal on corridor centre lines, away from every obstacle.
  auto point = [&] {
    for (;;) {
      const double line = 15.0 * static_cast<double>(1 + rng() % 2), along = 1.5 + 42.0 * u(rng);
      const Vec2 p = rng() % 2 ? Vec2(line, along) : Vec2(along, line);
      bool ok = true;
      for (const Rect& r : in.rects) ok = ok && rect_distance(p, r) > 2.0;
      if (ok) return p;
    }
  };
  in.start = point();
  in.goal = point();
  // Up to two disks shuttling along a corridor.
  const int n = static_cast<int>(rng() % 3);
  for (int b = 0; b < n; ++b) {
    const double line = 15.0 * static_cast<double>(1 + rng() % 2), a = 3 + 39 * u(rng),
                 c = 3 + 39 * u(rng);
    const bool vertical = rng() % 2;
    auto at = [&](double s) { return vertical ? Vec2(line, s) : Vec2(s, line); };
    const double speed = 0.5 + u(rng), leg = std::abs(c - a) / speed + 1.0;
    planning::Trajectory tr;
    for (int k = 0; k < 12; ++k) tr.knots.push_back({leg * k - 5.0, at(k % 2 ? c : a)});
    in.bodies.push_back({"b" + std::to_string(b), 0.5, tr});
  }
  return in;
}

// The ring's reach beyond an obstacle (half its spacing: 0.3 m for these
// small perimeters), and at an appearance the coarse cover's radius 1.21 G
// (docs/runner.md: G >= 0.3 m for about 200 grid points).
constexpr double kRingReach = 0.15;
double cover_reach(const Rect& r) {
  const double area = (r.x1 - r.x0) * (r.y1 - r.y0), perimeter = 2 * (r.x1 - r.x0 + r.y1 - r.y0);
  return 1.21 * std::max({detail::kRingSpacing, std::sqrt(area / 200.0), std::sqrt(area / 2000.0),
                          perimeter / 4000.0});
}

TEST(TripEpochs,
     RandomSitesNeverLaterThanTheTimeExpandedGridOnTheChainedGraphAndEverySafePlanIsClear) {
  std::mt19937 rng(2027);
  int instances = 0, planned = 0, grid_planned = 0, beats_single = 0;
  while (instances < 200) {
    Instance in = random_instance(rng);
    const double rw = 0.5, v = 1.0,
                 buffer = 0.3 * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    const double depart = 0.0;
    std::vector<Polygon> polys;
    for (const auto& o : in.site.obstacles) polys.push_back(o.polygon);
    planning::RoadmapCache cache(in.site.boundary, polys);
    const planning::RoadmapOptions options{2.0, false};
    const planning::PathQuery q{in.start, in.goal, rw, false};
    // The window: long enough for a detour and some waiting.
    const double horizon = depart + 150.0;
    const detail::TripLayout changes = detail::trip_layout(in.site, in.epochs, depart, horizon);
    if (changes.changing.empty()) continue;
    const auto chained = cache.get_chained(changes.layouts, options);
    const planning::PathResult sp = planning::shortest_path(*chained, q);
    if (sp.status != planning::PathStatus::found || sp.points.size() < 4) continue;
    const double dt = 0.2;
    const auto tg = planning::oracle::time_graph(*chained, in.start, sp.points[1], in.goal,
                                                 sp.points[sp.points.size() - 2], rw, v * dt);
    if (!tg) continue;
    ++instances;
    std::vector<planning::MovingBody> bodies = in.bodies;
    bodies.insert(bodies.end(), changes.changing.begin(), changes.changing.end());
    planning::RoadmapSearch search(*chained, q);
    ASSERT_EQ(search.status(), planning::PathStatus::found) << instances;
    const planning::RoadmapTrip trip{rw, v, buffer, depart, horizon};
    const auto route = search.earliest(bodies, trip);
    // The grid: the moving disks as bodies; each obstacle while present (any
    // time within a step of the sample) grown by the worker's radius, the
    // buffer, the stand-ins' reach and half a step's walk: every grid plan is
    // one the search may take.
    std::vector<std::vector<double>> dist;  // per grid state, per obstacle
    auto blocked = [&](std::size_t s, const Vec2& p, double t) {
      if (s >= dist.size()) dist.resize(s + 1);
      if (dist[s].empty())
        for (const Rect& r : in.rects) dist[s].push_back(rect_distance(p, r));
      for (std::size_t j = 0; j < in.rects.size(); ++j) {
        double reach = -1.0;
        for (const auto& [a, b] : in.presence[j]) {
          if (a > t + dt || b < t - dt) continue;
          reach = std::max(reach, kRingReach);
          if (a > depart && std::abs(a - t) <= dt + detail::kAppearInstant)
            reach = std::max(reach, cover_reach(in.rects[j]));
        }
        if (reach >= 0.0 && dist[s][j] < rw + buffer + reach + v * dt / 2 + 1e-9) return true;
      }
      return false;
    };
    double vmax = 0.0;
    for (const auto& b : in.bodies)
      for (std::size_t k = 0; k + 1 < b.trajectory.knots.size(); ++k) {
        const auto &x = b.trajectory.knots[k], &y = b.trajectory.knots[k + 1];
        vmax = std::max(vmax, (y.p - x.p).norm() / (y.t - x.t));
      }
    const auto grid = planning::oracle::time_expanded_arrival(*tg, in.bodies, rw, buffer, v, depart,
                                                              dt, horizon, vmax, nullptr, blocked);
    if (grid) {
      ++grid_planned;
      ASSERT_TRUE(route) << instances << ": the grid arrives at " << *grid;
      EXPECT_LE(route->arrive, *grid + 1e-6) << instances;
    }
    if (!route) continue;
    ++planned;
    // The best over the two single roadmaps searched before the chain: the
    // obstacles present all along (with the stand-ins) and every obstacle of
    // the window (static, against the moving disks only).
    double single = 1e300;
    {
      planning::RoadmapSearch plain(*cache.get(changes.present, options), q);
      if (plain.status() == planning::PathStatus::found)
        if (auto r = plain.earliest(bodies, trip)) single = std::min(single, r->arrive);
      planning::RoadmapSearch all(*cache.get(changes.every, options), q);
      if (all.status() == planning::PathStatus::found)
        if (auto r = all.earliest(in.bodies, trip)) single = std::min(single, r->arrive);
    }
    beats_single += route->arrive < single - 1e-3;
    // The executed plan, sampled every 0.01 s: clear of every disk by the
    // worker's radius + its radius + buffer, of every obstacle while present
    // by the worker's radius + buffer (the ring's guarantee).
    ASSERT_EQ(route->plan.status, planning::PlanStatus::safe) << instances;
    EXPECT_NEAR(route->plan.arrive, route->arrive, 1e-6) << instances;
    const planning::WorkerPath path(route->points);
    const planning::Trajectory walk = planning::plan_trajectory(path, route->plan);
    for (double t = depart; t <= route->plan.arrive; t += 0.01) {
      const Vec2 p = walk.position(t);
      for (const auto& b : in.bodies)
        ASSERT_GE((p - b.trajectory.position(t)).norm(), (rw + b.radius + buffer) * (1 - 1e-6))
            << instances << " body " << b.id << " t " << t;
      for (std::size_t j = 0; j < in.rects.size(); ++j)
        if (present_at(in.epochs, static_cast<int>(j), t)) {
          ASSERT_GE(rect_distance(p, in.rects[j]), rw + buffer - 1e-6)
              << instances << " obstacle " << j << " t " << t;
        }
    }
  }
  EXPECT_GT(planned, 150);
  EXPECT_GT(grid_planned, 100);
  EXPECT_GT(beats_single, 10);  // instances where only the chained roadmaps hold the earliest route
  RecordProperty("planned", planned);
  RecordProperty("grid_planned", grid_planned);
  RecordProperty("beats_single", beats_single);
}

}  // namespace
}  // namespace sitesim::activities
