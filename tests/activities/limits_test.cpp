// The hard limits (limits.h, docs/scenario-format.md 14.3) at their edges, the
// trip count bound against the trips a run really lists, and the warning for
// a sample spacing too coarse for the site.
#include "sitesim/activities/limits.h"
#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"

#include <gtest/gtest.h>

#include <random>
#include <sstream>

namespace sitesim::activities {
namespace {

constexpr const char* kSite =
    "sitesim: 1\nsite: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}\n";

LoadResult load(const std::string& rest) { return load_scenario_text(kSite + rest, "t.yaml"); }

std::vector<std::string> messages(const LoadResult& r) {
  std::vector<std::string> out;
  for (const auto& d : r.diagnostics) out.push_back(d.to_string());
  return out;
}

std::string truck(const std::string& speed, const std::string& route, const std::string& pattern) {
  return "equipment:\n  - {id: truck, radius: 2, speed: " + speed + ", route: " + route +
         ", pattern: " + pattern + "}\n";
}

TEST(HardLimits, ASpeedOfExactlyTheCapLoadsAndAboveItIsAnError) {
  EXPECT_TRUE(load(truck("100", "[[0, 50], [100, 50]]", "back-and-forth")).scenario);
  const auto r = load(truck("100.5", "[[0, 50], [100, 50]]", "back-and-forth"));
  ASSERT_FALSE(r.scenario);
  EXPECT_NE(messages(r).at(0).find(
                "equipment[0].speed: must be at most 100 length units per second (got 100.5)"),
            std::string::npos);
}

TEST(HardLimits, ARepeatingCycleOfOneSecondLoadsAndAShorterOneIsAnError) {
  // back-and-forth over 50 at 100/s: 2 x 0.5 s = 1 s exactly.
  EXPECT_TRUE(load(truck("100", "[[0, 50], [50, 50]]", "back-and-forth")).scenario);
  const auto r = load(truck("100", "[[0, 50], [49, 50]]", "back-and-forth"));
  ASSERT_FALSE(r.scenario);
  EXPECT_NE(messages(r).at(0).find("one cycle of the repeating route takes 0.98 s"),
            std::string::npos)
      << messages(r).at(0);
}

TEST(HardLimits, OnceIsNotARepeatingRouteAndANullLegIsSkippedNotRefused) {
  EXPECT_TRUE(load(truck("1", "[[50, 50], [50.000000001, 50]]", "once")).scenario);
  EXPECT_TRUE(load(truck("1", "[[10, 50], [10, 50], [60, 50]]", "loop")).scenario);
}

TEST(HardLimits, DwellsCountTowardsTheCycleTime) {
  const std::string fast =
      "equipment:\n  - {id: truck, radius: 2, speed: 100, route: [[0, 50], [10, 50]], "
      "pattern: back-and-forth, dwell: 1s}\n";
  EXPECT_TRUE(load(fast).scenario);
}

TEST(HardLimits, TheTripCountBoundEqualsTheTripsOfARunWithoutActivities) {
  // Reference: the trips run_scenario lists, on random recurring templates.
  std::mt19937 rng(11);
  for (int c = 0; c < 20; ++c) {
    std::ostringstream y;
    y << "workers:\n  - {id: w, radius: 0.5, speed: 1, trips: [";
    const int n = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < n; ++k) {
      y << (k ? ", " : "") << "{path: [[10, 10], [12, 10]], every: " << 7 + rng() % 50
        << ", start: " << rng() % 30;
      if (rng() % 2) y << ", until: " << 100 + rng() % 400;
      y << "}";
    }
    y << ", {path: [[10, 10], [12, 10]], depart: 3}]}\nrun: {horizon: " << 200 + rng() % 600
      << "}\n";
    const auto r = load(y.str());
    ASSERT_TRUE(r.scenario) << y.str();
    const double bound = limits::trip_count_bound(*r.scenario);
    const auto run = run_scenario(*r.scenario);
    EXPECT_EQ(bound, static_cast<double>(run.replications.at(0).trips.size())) << y.str();
  }
}

TEST(HardLimits, RaisingMaxTripsAdmitsTheScenario) {
  const std::string trips =
      "workers:\n  - {id: w, radius: 0.5, speed: 1, trips: [{path: [[10, 10], [12, 10]], every: "
      "1}]}\n";
  const auto refused = load(trips + "run: {horizon: 2000, max_trips: 1999}\n");
  ASSERT_FALSE(refused.scenario);
  EXPECT_NE(messages(refused).at(0).find("this scenario has up to 2000 trips per replication"),
            std::string::npos)
      << messages(refused).at(0);
  EXPECT_NE(messages(refused).at(0).find("the limit is run.max_trips = 1999: raise"),
            std::string::npos);
  EXPECT_TRUE(load(trips + "run: {horizon: 2000, max_trips: 2000}\n").scenario);
}

TEST(HardLimits, ActivityTripsCountUpToTheHorizon) {
  const auto r = load(
      "workers:\n  - {id: w, radius: 0.5, speed: 1}\nactivities:\n  - id: a\n    duration: 10\n    "
      "trips:\n"
      "      - {worker: w, path: [[10, 10], [12, 10]], every: 1}\nrun: {horizon: 1d, max_trips: "
      "80000}\n");
  ASSERT_FALSE(r.scenario);
  EXPECT_NE(
      messages(r).at(0).find("activities[0].trips[0].every: this scenario has up to 86400 trips"),
      std::string::npos)
      << messages(r).at(0);
}

TEST(HardLimits, ASpacingAboveAQuarterOfTheSiteIsAWarning) {
  const auto r = load("planning: {sample_spacing: 100}\n");
  ASSERT_TRUE(r.scenario);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].to_string(),
            "t.yaml:3:28: warning: planning.sample_spacing: spacing 100 is more than a quarter of "
            "the site's extent "
            "(100): the roadmap keeps about one sample per edge and may miss passages, so trips "
            "may be reported "
            "unreachable; use at most 25");
  EXPECT_TRUE(load("planning: {sample_spacing: 25}\n").diagnostics.empty());
}

TEST(HardLimits, AnObstacleBelowTheRoadmapsResolutionIsAWarning) {
  const auto r = load_scenario_text(
      "sitesim: 1\nsite:\n  boundary: [[0, 0], [1e7, 0], [1e7, 1e7], [0, 1e7]]\n  obstacles:\n"
      "    - {id: pin, rect: {min: [5e6, 5e6], max: [5000000.5, 5000000.5]}}\n"
      "    - {id: shed, rect: {min: [1e6, 1e6], max: [1000010, 1000010]}}\nplanning: "
      "{sample_spacing: 1000}\n",
      "t.yaml");
  ASSERT_TRUE(r.scenario);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].to_string(),
            "t.yaml:5:7: warning: site.obstacles[0]: obstacle 'pin' is 0.5 across, below the "
            "roadmap's resolution on "
            "this site (10, 1e-6 of its extent 10000000): the roadmap cannot route around it, so "
            "trips near it may be "
            "reported unreachable");
}

}  // namespace
}  // namespace sitesim::activities
