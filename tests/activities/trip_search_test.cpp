// Trips under planning.search: roadmap (format 2's default) against hand
// figures: a short wait beats a long detour by default while the paper's
// ranking still picks the detour, the format version decides the defaults,
// the new trips.csv figures say why, and a given path is planned as before.
#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace sitesim::activities {
namespace {

Scenario load_text(const std::string& text) {
  LoadResult r = load_scenario_text(text, "t.yaml");
  if (!r.scenario) ADD_FAILURE() << (r.diagnostics.empty() ? "" : r.diagnostics[0].to_string());
  return r.scenario ? *r.scenario : Scenario{};
}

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
)" + planning + "run: {horizon: 1h}\n";
}

TEST(TripSearch, AShortWaitBeatsALongDetourByDefault) {
  const RunResult r = run_scenario(load_text(door_site(2, "")), {});
  const TripRecord& t = r.replications.at(0).trips.at(0);
  ASSERT_EQ(t.status, TripStatus::safe);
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
  const RunResult r = run_scenario(load_text(door_site(2, "planning: {rank: [conflicts, length]}\n")), {});
  const TripRecord& t = r.replications.at(0).trips.at(0);
  ASSERT_EQ(t.status, TripStatus::safe);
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
  EXPECT_EQ(load_text(door_site(2, "planning: {alternatives: 3}\n")).planning.search, SearchMode::paths);
  EXPECT_EQ(load_text(door_site(2, "planning: {velocity: paper}\n")).planning.search, SearchMode::paths);
  EXPECT_EQ(load_text(door_site(1, "planning: {search: roadmap}\n")).planning.search, SearchMode::roadmap);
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
  EXPECT_EQ(t.status, TripStatus::safe);
  EXPECT_NEAR(t.arrive, 74.42, 0.005);  // docs/spacetime.md, the case study's exact arrival
  EXPECT_EQ(t.detour, 0.0);
}

}  // namespace
}  // namespace sitesim::activities
