// Layout changes during a trip: an obstacle put up after departure is never
// walked through while it stands (the plan waits or goes round), one taken
// down opens its way from then on; checked by sampling the executed plans
// every 0.01 s against the obstacles present at each instant.
#include "layout_oracle.h"
#include "plan_position.h"
#include "scenario_text.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"

namespace sitesim::activities {
namespace {

using test::load_text;
using test::Rect;
using test::rect_distance;

// The smallest margin (distance from the rectangle - worker radius) of the
// executed plan over every obstacle present at each sampled instant.
double min_margin(const ReplicationResult& rep, const TripRecord& trip,
                  const std::vector<Rect>& rects, double rw) {
  double worst = 1e300;
  for (double t = trip.depart; t <= trip.arrive; t += 0.01) {
    const Vec2 p = test::worker_at(trip, t);
    for (std::size_t j = 0; j < rects.size(); ++j)
      if (test::present_at(rep.epochs, static_cast<int>(j), t))
        worst = std::min(worst, rect_distance(p, rects[j]) - rw);
  }
  return worst;
}

// A fence at x in [48, 52] from y = 10 to the top goes up at `up` (an
// activity's start) and comes down at `down` (its finish); the worker walks
// west (20, 50) -> east (80, 50) at 1 m/s from `depart`.
std::string fence_site(const std::string& search, bool initially, double up, double down,
                       double depart) {
  std::ostringstream o;
  o << "sitesim: 2\nsite:\n  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]\n"
    << "  points: {west: [20, 50], east: [80, 50]}\n  obstacles:\n"
    << "    - {id: fence, rect: {min: [48, 10], max: [52, 100]}"
    << (initially ? "" : ", initially: absent") << "}\n"
    << "workers:\n  - {id: crew, radius: 0.5, speed: 1.0, trips: [{from: west, to: east, depart: "
    << depart << "}]}\n"
    << "activities:\n  - {id: before, duration: " << up << "}\n"
    << "  - {id: fence-up, after: [before], duration: " << down - up
    << ", layout: {add: [fence]}, on_finish: {remove: [fence]}}\n"
    << "planning: {search: " << search << "}\nrun: {horizon: 1h}\n";
  return o.str();
}

const std::vector<Rect> kFence{{48, 10, 52, 100}};

TEST(TripLayoutChange, AFencePutUpMidTripIsNeverWalkedThrough) {
  for (const char* search : {"roadmap", "paths"}) {
    SCOPED_TRACE(search);
    // Fence up at 20 s, the naive walk reaches it at about 27.5 s.
    const RunResult r = run_scenario(load_text(fence_site(search, false, 20, 2000, 0)), {});
    const ReplicationResult& rep = r.replications.at(0);
    const TripRecord& t = rep.trips.at(0);
    EXPECT_EQ(t.epoch, 0);  // departs before the fence
    ASSERT_NE(t.status, planning::PlanStatus::unreachable);
    ASSERT_EQ(t.status, planning::PlanStatus::safe);
    EXPECT_GT(t.arrive, 60.0 + 1.0);  // not the straight walk through the fence
    EXPECT_GE(min_margin(rep, t, kFence, 0.5), -1e-6);
  }
}

TEST(TripLayoutChange, AWayOpensWhenTheFenceIsTakenDown) {
  // The fence stands at departure and comes down at 40 s: the route through
  // its place (the union layout's roadmap, 84.9 m via the site's centre,
  // waiting for the fence) beats the departure layout's way round (126.5 m).
  const RunResult r = run_scenario(load_text(fence_site("roadmap", true, 0, 40, 0)), {});
  const ReplicationResult& rep = r.replications.at(0);
  const TripRecord& t = rep.trips.at(0);
  ASSERT_EQ(t.status, planning::PlanStatus::safe);
  EXPECT_GT(t.shortest_length, 120.0);  // the departure layout's shortest route
  EXPECT_LT(t.length, 90.0);
  EXPECT_LT(t.detour, -30.0);  // negative: the opened way is shorter
  EXPECT_GT(t.wait, 0.0);
  EXPECT_LT(t.arrive, 95.0);
  EXPECT_GE(min_margin(rep, t, kFence, 0.5), -1e-6);
}

TEST(TripLayoutChange, AGoalCutOffAtDepartureIsReachedWhenTheWallIsRemoved) {
  // A corridor 20 m wide (its roadmap: the centre line y = 50) closed by a
  // wall at x in [48, 52] until an activity removes it at 40 s. The worker
  // (radius 0.5, 1 m/s, buffer 0) walks from x = 20 to x = 80 at departure 0:
  // unreachable at departure, it walks to the wall, waits until it goes and
  // walks the 60 m straight route. While the wall stands its ring of stand-in
  // disks (radius 0.15, centres every 20 / 67 m on its edges, the nearest
  // 0.149 m off the centre line) keeps the worker sqrt(0.65^2 - 0.149^2) =
  // 0.633 m off its west face, so the arrival is 40 s + (32 + 0.633) m / 1 m/s.
  const std::string text = R"(sitesim: 2
site:
  boundary: [[0, 40], [100, 40], [100, 60], [0, 60]]
  points: {west: [20, 50], east: [80, 50]}
  obstacles:
    - {id: wall, rect: {min: [48, 40], max: [52, 60]}}
workers:
  - {id: crew, radius: 0.5, speed: 1.0, trips: [{from: west, to: east, depart: 0}]}
activities:
  - {id: strip, duration: 40, on_finish: {remove: [wall]}}
planning: {search: roadmap, safety_buffer: 0}
run: {horizon: 1h}
)";
  const RunResult r = run_scenario(load_text(text), {});
  const ReplicationResult& rep = r.replications.at(0);
  ASSERT_EQ(rep.trips.size(), 1u);
  const TripRecord& t = rep.trips.at(0);
  ASSERT_EQ(t.status, planning::PlanStatus::safe) << t.reason;
  EXPECT_EQ(t.epoch, 0);
  EXPECT_NEAR(t.length, 60.0, 1e-6);
  EXPECT_NEAR(t.arrive, 40.0 + 32.0 + std::sqrt(0.65 * 0.65 - 0.149 * 0.149), 2e-3);
  EXPECT_NEAR(t.wait, t.arrive - 60.0, 1e-9);
  EXPECT_GE(min_margin(rep, t, {{48, 40, 52, 60}}, 0.5), -1e-6);
  // Removed after the long window (max(10 x 60 s, 60 s + 1 h) = 3660 s): unreachable as before.
  std::string late = text;
  late.replace(late.find("duration: 40"), 12, "duration: 3700");
  late.replace(late.find("horizon: 1h"), 11, "horizon: 2h");
  const TripRecord& u = run_scenario(load_text(late), {}).replications.at(0).trips.at(0);
  EXPECT_EQ(u.status, planning::PlanStatus::unreachable);
}

TEST(TripLayoutChange, PathsModeKeepsARemovedObstacleUntilArrival) {
  // The documented conservative rule of `paths` mode: the way round.
  const RunResult r = run_scenario(load_text(fence_site("paths", true, 0, 40, 0)), {});
  const TripRecord& t = r.replications.at(0).trips.at(0);
  ASSERT_EQ(t.status, planning::PlanStatus::safe);
  EXPECT_GT(t.arrive, 95.0);
}

TEST(TripLayoutChange, TheWayRoundABlockPutUpMidTripIsFound) {
  // A block fills the middle of the site from 5 s: the roadmap without it
  // (the site's diagonals) runs through it, so the way round comes from the
  // roadmap of every obstacle of the window.
  const std::string text = R"(sitesim: 2
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {a: [5, 50], b: [95, 50]}
  obstacles:
    - {id: block, rect: {min: [10, 10], max: [90, 90]}, initially: absent}
workers:
  - {id: crew, radius: 0.5, speed: 1.0, trips: [{from: a, to: b, depart: 0}]}
activities:
  - {id: before, duration: 5}
  - {id: up, after: [before], duration: 1h, layout: {add: [block]}}
run: {horizon: 3h}
)";
  const RunResult r = run_scenario(load_text(text), {});
  const ReplicationResult& rep = r.replications.at(0);
  const TripRecord& t = rep.trips.at(0);
  ASSERT_EQ(t.status, planning::PlanStatus::safe);
  EXPECT_GT(t.length, 90.0 + 40.0);  // round the block
  EXPECT_GE(min_margin(rep, t, {{10, 10, 90, 90}}, 0.5), -1e-6);
}

TEST(TripLayoutChange, AGoalUnderAnObstaclePutUpBeforeArrivalHasNoSafePlan) {
  // The goal lies where a block appears: the worker can be inside it only if
  // it is already there when the block appears, which is never safe.
  auto text = [](double up) {
    return R"(sitesim: 2
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {a: [10, 50], b: [70, 50]}
  obstacles:
    - {id: block, rect: {min: [60, 40], max: [80, 60]}, initially: absent}
workers:
  - {id: crew, radius: 0.5, speed: 1.0, trips: [{from: a, to: b, depart: 0}]}
activities:
  - {id: before, duration: )" +
           std::to_string(up) + R"(}
  - {id: up, after: [before], duration: 1h, layout: {add: [block]}}
run: {horizon: 3h}
)";
  };
  const RunResult late = run_scenario(load_text(text(100)), {});
  EXPECT_EQ(late.replications.at(0).trips.at(0).status,
            planning::PlanStatus::safe);  // arrives at 60 s, before the block
  const RunResult early = run_scenario(load_text(text(30)), {});
  const TripRecord& t = early.replications.at(0).trips.at(0);
  EXPECT_EQ(t.status, planning::PlanStatus::unavoidable);
  EXPECT_GE(t.residual_conflicts, 1);
}

// Random sites: a 3 x 3 grid of cells with corridors between them, a
// rectangle in some cells, some absent at first and put up at a random time,
// some taken down at a random time; trips between corridor points.
std::string random_site(std::mt19937& rng, std::vector<Rect>& rects, const std::string& search) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::ostringstream o, acts;
  o << "sitesim: 2\nsite:\n  boundary: [[0, 0], [60, 0], [60, 60], [0, 60]]\n  obstacles:\n";
  int id = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (u(rng) < 0.3) continue;
      const double x0 = 20 * i + 4 + 4 * u(rng), y0 = 20 * j + 4 + 4 * u(rng);
      const Rect r{x0, y0, x0 + 2 + 6 * u(rng), y0 + 2 + 6 * u(rng)};
      rects.push_back(r);
      const double kind = u(rng), t0 = 40 * u(rng), t1 = t0 + 1 + 40 * u(rng);
      o << "    - {id: o" << id << ", rect: {min: [" << r.x0 << ", " << r.y0 << "], max: [" << r.x1
        << ", " << r.y1 << "]}" << (kind < 0.6 ? ", initially: absent" : "") << "}\n";
      if (kind < 0.6)  // put up at t0, taken down at t1 half the time
        acts << "  - {id: a" << id << ", after: [{id: root, lag: " << t0
             << "}], duration: " << t1 - t0 << ", layout: {add: [o" << id << "]}"
             << (kind < 0.3 ? ", on_finish: {remove: [o" + std::to_string(id) + "]}" : "") << "}\n";
      else if (kind < 0.8)  // taken down at t0
        acts << "  - {id: a" << id << ", after: [{id: root, lag: " << t0
             << "}], duration: 1, layout: {remove: [o" << id << "]}}\n";
      ++id;
    }
  // Points on the corridor lines x or y in {20, 40}: at least 4 m from every rectangle.
  auto point = [&] {
    const std::string line = std::to_string(20 * (1 + rng() % 2)),
                      along = std::to_string(1 + 58 * u(rng));
    return rng() % 2 ? "[" + line + ", " + along + "]" : "[" + along + ", " + line + "]";
  };
  const std::string a = point(), b = point();
  o << "workers:\n  - {id: w, radius: 0.5, speed: 1.0, trips: [{from: " << a << ", to: " << b
    << ", every: 9, start: 0, until: 40}]}\n";
  o << "activities:\n  - {id: root, duration: 0.5}\n" << acts.str();
  o << "planning: {search: " << search << "}\nrun: {horizon: 1h}\n";
  return o.str();
}

TEST(TripLayoutChange, RandomSitesNeverPlanThroughAPresentObstacle) {
  std::mt19937 rng(2026);
  int trips = 0, spanning = 0;
  for (int k = 0; k < 100; ++k) {
    std::vector<Rect> rects;
    const std::string text = random_site(rng, rects, k % 4 == 0 ? "paths" : "roadmap");
    SCOPED_TRACE(text);
    const RunResult r = run_scenario(load_text(text), {});
    const ReplicationResult& rep = r.replications.at(0);
    for (const TripRecord& t : rep.trips) {
      if (t.status != planning::PlanStatus::safe) continue;
      ++trips;
      bool spans = false;
      for (const auto& e : rep.epochs) spans = spans || (e.start > t.depart && e.start < t.arrive);
      spanning += spans;
      ASSERT_GE(min_margin(rep, t, rects, 0.5), -1e-6) << "trip " << t.index;
    }
  }
  EXPECT_GT(trips, 300) << spanning;
  EXPECT_GT(spanning, 100);  // the instances do exercise changes during trips
}

// Paths mode with alternatives: the candidates' windows differ, and with them
// the obstacle stand-ins that follow the timeline's bodies. A conflict with an
// obstacle must name that obstacle: where it happened lies within the
// worker's radius + buffer (+ the stand-in disks' size) of its rectangle.
TEST(TripLayoutChange, ConflictsWithAnObstacleNameThatObstacleWhateverTheCandidateChosen) {
  std::mt19937 rng(77);
  int named = 0;
  for (int k = 0; k < 60; ++k) {
    std::vector<Rect> rects;
    std::string text = random_site(rng, rects, "paths");
    const std::string key = "search: paths}";
    text.replace(text.find(key), key.size(), "search: paths, alternatives: 3}");
    SCOPED_TRACE(text);
    const RunResult r = run_scenario(load_text(text), {});
    for (const ConflictRecord& c : r.replications.at(0).conflicts) {
      if (c.body.size() < 2 || c.body[0] != 'o')
        continue;  // equipment has none here: every body is an obstacle
      const std::size_t i = std::stoul(c.body.substr(1));
      ASSERT_LT(i, rects.size()) << c.body;
      EXPECT_LE(rect_distance(c.at, rects[i]), 0.5 + 1.0 + 1.0)
          << "trip " << c.trip << " names " << c.body;
      ++named;
    }
  }
  EXPECT_GT(named, 20);  // the instances do produce obstacle conflicts
}

}  // namespace
}  // namespace sitesim::activities
