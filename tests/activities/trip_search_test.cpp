// Trips under planning.search: roadmap (format 2's default) against hand
// figures: a short wait beats a long detour by default while the paper's
// ranking still picks the detour, the format version decides the defaults,
// the new trips.csv figures say why, and a given path is planned as before.
#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"
#include "sitesim/planning/geometry.h"

#include "scenario_text.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

namespace sitesim::activities {
namespace {

using test::load_text;

// A wall with a door at y in [40, 44] and a gap at the top (y > 90): the
// door route A -> B is about 80 m, the way over the top about 175 m. A truck
// shuttles along x = 60 across the door route and never reaches the top.
std::string door_site(int version, const std::string& planning) {
  return "sitesim: " + std::to_string(version) + R"(
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 42], B: [90, 42], N: [60, 5], S: [60, 80]}
  obstacles:
    - {id: wall-south, rect: {min: [45, 0], max: [55, 40]}}
    - {id: wall-north, rect: {min: [45, 44], max: [55, 90]}}
equipment:
  - {id: truck, radius: 1.5, speed: 3, route: [N, S], pattern: back-and-forth, start: 0}
workers:
  - id: rigger
    radius: 0.5
    speed: 1.5
    trips: [{from: A, to: B, depart: 3}]
)" + planning +
         "run: {horizon: 1h}\n";
}

TEST(TripSearch, AShortWaitBeatsALongDetourByDefault) {
  const RunResult r = run_scenario(load_text(door_site(2, "")), {});
  const TripRecord& t = r.replications.at(0).trips.at(0);
  ASSERT_EQ(t.status, planning::PlanStatus::safe);
  EXPECT_LT(t.length, 100.0);  // the door route
  EXPECT_GT(t.wait, 0.0);
  EXPECT_GE(t.naive_conflicts, 1);
  EXPECT_NEAR(t.shortest_length, t.length, 1e-9);
  EXPECT_EQ(t.detour, 0.0);
  ASSERT_TRUE(t.shortest_arrive);
  EXPECT_EQ(*t.shortest_arrive, t.arrive);
  EXPECT_LT(t.arrive, t.depart + 175.0 / 1.5);  // earlier than any way over the top
}

TEST(TripSearch, ThePapersRankingStillPicksTheDetour) {
  const RunResult r =
      run_scenario(load_text(door_site(2, "planning: {rank: [conflicts, length]}\n")), {});
  const TripRecord& t = r.replications.at(0).trips.at(0);
  ASSERT_EQ(t.status, planning::PlanStatus::safe);
  EXPECT_GT(t.length, 150.0);  // over the top
  EXPECT_EQ(t.naive_conflicts, 0);
  EXPECT_LT(t.shortest_length, 100.0);
  EXPECT_NEAR(t.detour, t.length - t.shortest_length, 1e-9);
  ASSERT_TRUE(t.shortest_arrive);
  EXPECT_LT(*t.shortest_arrive, t.arrive);  // the figures say what the choice costs
}

TEST(TripSearch, FormatOneKeepsThePapersDefaults) {
  const Scenario v1 = load_text(door_site(1, ""));
  EXPECT_EQ(v1.planning.search, SearchMode::paths);
  EXPECT_EQ(v1.planning.rank, (std::vector<RankKey>{RankKey::conflicts, RankKey::length}));
  const Scenario v2 = load_text(door_site(2, ""));
  EXPECT_EQ(v2.planning.search, SearchMode::roadmap);
  EXPECT_EQ(v2.planning.rank, std::vector<RankKey>{RankKey::arrival});
  EXPECT_EQ(load_text(door_site(2, "planning: {alternatives: 3}\n")).planning.search,
            SearchMode::paths);
  EXPECT_EQ(load_text(door_site(2, "planning: {velocity: paper}\n")).planning.search,
            SearchMode::paths);
  EXPECT_EQ(load_text(door_site(1, "planning: {search: roadmap}\n")).planning.search,
            SearchMode::roadmap);
  const RunResult r = run_scenario(v1, {});
  EXPECT_GT(r.replications.at(0).trips.at(0).length, 150.0);  // v1: the paper's choice, as before
}

TEST(TripSearch, AGivenPathIsPlannedOnItselfUnderEitherSearch) {
  const std::string trip = "trips: [{from: A, to: B, depart: 3}]";
  std::string text = door_site(2, "");
  text.replace(text.find(trip), trip.size(), "trips: [{path: [[10, 42], [90, 42]], depart: 3}]");
  const RunResult r = run_scenario(load_text(text), {});
  const TripRecord& t = r.replications.at(0).trips.at(0);
  EXPECT_EQ(t.length, 80.0);
  EXPECT_EQ(t.shortest_length, 80.0);
  EXPECT_EQ(t.detour, 0.0);
}

// A 12 m aisle between two long buildings (y in [24, 36], x in [20, 180]);
// the way round the buildings is about 236 m, the aisle 180 m. A forklift
// stands on the aisle's centre line for the first hour.
std::string aisle_site(const std::string& forklift_at) {
  return R"(sitesim: 2
site:
  boundary: [[0, 0], [200, 0], [200, 60], [0, 60]]
  points: {A: [10, 30], B: [190, 30]}
  obstacles:
    - {id: south, rect: {min: [20, 4], max: [180, 24]}}
    - {id: north, rect: {min: [20, 36], max: [180, 56]}}
equipment:
  - {id: forklift, radius: 1.5, speed: 1, route: [)" +
         forklift_at + R"(, [100, 31]], start: 1h}
workers:
  - {id: rigger, radius: 0.5, speed: 1.5, trips: [{from: A, to: B, depart: 10}]}
run: {horizon: 2h}
)";
}

TEST(TripSearch, AStandingForkliftInAnAisleIsWalkedPastInsideTheAisle) {
  const RunResult r = run_scenario(load_text(aisle_site("[100, 30]")), {});
  const TripRecord& t = r.replications.at(0).trips.at(0);
  ASSERT_EQ(t.status, planning::PlanStatus::safe);
  EXPECT_EQ(t.wait, 0.0);
  EXPECT_LT(t.length, 185.0);  // past it, inside the aisle (round the buildings: ~236 m)
  for (const auto& p : t.path) {
    if (p.x() > 25.0 && p.x() < 175.0) {
      EXPECT_TRUE(p.y() > 24.0 && p.y() < 36.0) << p.transpose();
    }
  }
  // Never within R = 0.5 + 1.5 + 1 of the forklift's centre.
  double closest = 1e9;
  for (std::size_t i = 0; i + 1 < t.path.size(); ++i) {
    const planning::Segment seg{t.path[i], t.path[i + 1]};
    closest = std::min(closest, planning::distance(planning::Vec2(100, 30), seg));
  }
  EXPECT_GE(closest, 3.0);
  EXPECT_GT(t.detour, 0.0);
}

TEST(TripSearch, AForkliftStandingOnTheGoalIsWaitedFor) {
  // The forklift stands on B until 1 h, then drives 1 m off: the trip waits
  // (it is never unreachable for that reason).
  const RunResult r = run_scenario(load_text(aisle_site("[190, 30]")), {});
  const TripRecord& t = r.replications.at(0).trips.at(0);
  EXPECT_NE(t.status, planning::PlanStatus::unreachable);
}

TEST(TripSearch, AnUnavoidableTripTakesTheRouteOfLeastExposureNotTheShortest) {
  // The door site with a truck parked in the door and a forklift standing on
  // B for the whole run: no route has a safe plan. The door route pays the
  // truck and the forklift, the way over the top only the forklift
  // (docs/spacetime.md, "Least exposure over the roadmap").
  const std::string text = R"(sitesim: 2
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 42], B: [90, 42]}
  obstacles:
    - {id: wall-south, rect: {min: [45, 0], max: [55, 40]}}
    - {id: wall-north, rect: {min: [45, 44], max: [55, 90]}}
equipment:
  - {id: truck, radius: 1.5, speed: 1, route: [[50, 42], [50, 43]], start: 10h}
  - {id: forklift, radius: 1.5, speed: 1, route: [[90, 42], [90, 43]], start: 10h}
workers:
  - {id: rigger, radius: 0.5, speed: 1.5, trips: [{from: A, to: B, depart: 3}]}
run: {horizon: 2h}
)";
  const RunResult r = run_scenario(load_text(text), {});
  const TripRecord& t = r.replications.at(0).trips.at(0);
  ASSERT_EQ(t.status, planning::PlanStatus::unavoidable);
  EXPECT_GT(t.length, 150.0);  // over the top (the door route is about 80 m)
  EXPECT_GT(t.detour, 0.0);
  EXPECT_FALSE(t.shortest_arrive);
  // Only the forklift's disk (R = 0.5 + 1.5 + 1 = 3 round B) is entered: at
  // least the last 3 m at 1.5 m/s, and no more than a walk through it.
  EXPECT_GE(t.exposure, 3.0 / 1.5 - 1e-6);
  EXPECT_LT(t.exposure, 6.0 / 1.5);
}

TEST(TripSearch, ThePapersCaseStudyIsUnchangedOnItsPrescribedPathInFormatTwo) {
  std::ifstream in(std::string(SITESIM_SOURCE_DIR) + "/scenarios/paper/case-study.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string v2 = text.str();
  v2.replace(v2.find("sitesim: 1"), 10, "sitesim: 2");
  v2.replace(v2.find("rank: [conflicts, length]"), 25, "search: roadmap");
  const Scenario sc = load_text(v2);
  ASSERT_EQ(sc.planning.search, SearchMode::roadmap);
  const TripRecord& t = run_scenario(sc, {}).replications.at(0).trips.at(0);
  EXPECT_EQ(t.status, planning::PlanStatus::safe);
  EXPECT_NEAR(t.arrive, 74.42, 0.005);  // docs/spacetime.md, the case study's exact arrival
  EXPECT_EQ(t.detour, 0.0);
}

}  // namespace
}  // namespace sitesim::activities
