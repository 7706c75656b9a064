// Fleet breakdowns against closed forms (docs/runner.md, "Breakdowns"):
// deterministic cycles and failures give an exact makespan; exponential
// failures and repairs stretch N cycles by m units to (N c / m)(1 + MTTR/MTBF)
// plus at most one cycle; a unit in repair stands where it failed.
#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace sitesim::activities {
namespace {

// A straight road from pit [10, 50] to dump [110, 50] (100 units at speed 10).
Scenario scenario(const std::string& fleet, const std::string& extra, int cycles, int reps) {
  std::ostringstream y;
  y << "sitesim: 1\nsite:\n  boundary: [[0, 0], [120, 0], [120, 100], [0, 100]]\n"
    << "  points: {pit: [10, 50], dump: [110, 50]}\n"
    << extra << "fleets:\n  - id: trucks\n    radius: 2\n    speed: 10\n    start_at: pit\n"
    << fleet << "activities:\n  - {id: haul, work: {fleet: trucks, cycles: " << cycles << "}}\n"
    << "run: {seed: 5, replications: " << reps << ", horizon: 1000d}\n";
  LoadResult r = load_scenario_text(y.str(), "breakdowns.yaml");
  EXPECT_TRUE(r.scenario) << (r.diagnostics.empty() ? "" : r.diagnostics[0].to_string());
  return *r.scenario;
}

// One unit, cycle delay 30, travel 10 s, delay 20, travel 10 s: c = 70 s of
// operating time. Failing every 45 s of it for 15 s, 4 cycles (280 s) fail at
// operating times 45, 90, 135, 180, 225 and 270 (6 failures; the next, 315,
// is never reached; 180 and 270 fall due at the end of a step and are
// repaired before the next one): makespan 280 + 6 x 15 = 370. The failure at 135 is in
// the return travel (operating 130-140), 5 s into it: at [60, 50], at clock
// time 135 + 2 x 15 = 165, standing there until 180.
const char* kOneUnit =
    "    count: 1\n    breakdowns: {every: 45, repair: 15}\n    cycle:\n      - {delay: 30}\n"
    "      - {travel: [pit, dump]}\n      - {delay: 20}\n      - {travel: [dump, pit]}\n";

TEST(Breakdowns, DeterministicFailuresGiveTheExactMakespan) {
  const RunResult r = run_scenario(scenario(kOneUnit, "", 4, 1));
  const ReplicationResult& rep = r.replications.at(0);
  EXPECT_DOUBLE_EQ(rep.makespan, 370.0);
  EXPECT_EQ(rep.fleets.at(0).breakdowns, 6);
  EXPECT_DOUBLE_EQ(rep.fleets.at(0).repair_time, 90.0);
  EXPECT_TRUE(rep.fleets.at(0).breaks_down);
  EXPECT_DOUBLE_EQ(rep.fleets.at(0).utilization, 280.0 / 370.0);  // repair is not operating
  EXPECT_DOUBLE_EQ(rep.activities.at(0).down_time, 90.0);
}

// Cut by the horizon at 170 s, inside the third repair (165-180): three
// breakdowns, repair time 15 + 15 + 5 = 35 s, on the fleet and the activity.
TEST(Breakdowns, ARepairCutByTheHorizonCountsUpToIt) {
  Scenario sc = scenario(kOneUnit, "", 4, 1);
  sc.run.horizon = 170.0;
  const RunResult r = run_scenario(sc);
  const ReplicationResult& rep = r.replications.at(0);
  EXPECT_FALSE(rep.finished);
  EXPECT_EQ(rep.fleets.at(0).breakdowns, 3);
  EXPECT_DOUBLE_EQ(rep.fleets.at(0).repair_time, 35.0);
  EXPECT_DOUBLE_EQ(rep.activities.at(0).down_time, 35.0);
}

TEST(Breakdowns, AUnitInRepairIsAStandingBody) {
  RunOptions o;
  o.body_knots = true;
  const RunResult r = run_scenario(scenario(kOneUnit, "", 4, 1), o);
  const auto& knots = r.replications.at(0).body_knots.at(0).knots;
  int standing = 0;
  for (std::size_t k = 0; k + 1 < knots.size(); ++k) {
    if (knots[k].t == 165.0 && knots[k + 1].t == 180.0) {
      EXPECT_EQ(knots[k].p, Vec2(60.0, 50.0));
      EXPECT_EQ(knots[k + 1].p, Vec2(60.0, 50.0));
      ++standing;
    }
  }
  EXPECT_EQ(standing, 1);
  // It resumed the leg from there; the last failure (due at operating time
  // 270, the end of the last dump) is repaired at the dump before the return,
  // 345-360, so the unit drives home 360-370.
  ASSERT_GE(knots.size(), 3u);
  EXPECT_EQ(knots.back().p, Vec2(10.0, 50.0));
  EXPECT_DOUBLE_EQ(knots.back().t, 370.0);
  EXPECT_DOUBLE_EQ(knots[knots.size() - 2].t, 360.0);
  EXPECT_EQ(knots[knots.size() - 2].p, Vec2(110.0, 50.0));
  EXPECT_DOUBLE_EQ(knots[knots.size() - 3].t, 345.0);
  EXPECT_EQ(knots[knots.size() - 3].p, Vec2(110.0, 50.0));
}

// Two units, one loader; cycle: load 50, delay 10; failing every 30 s for 5 s;
// 2 cycles (one per unit). #1 loads 0-30, fails and releases; #2 loads 30-60,
// fails, releases; #1 (repaired at 35, queued) loads its remaining 20 s 60-80,
// delays 80-90; #2 (repaired at 65) loads 80-100, delays 100-110: makespan
// 110. Were the loader held through repairs it would be 120.
TEST(Breakdowns, AFailureInServiceReleasesTheResourceAndQueuesAgain) {
  const char* fleet =
      "    count: 2\n    breakdowns: {every: 30, repair: 5}\n    cycle:\n      - {use: loader, "
      "duration: 50}\n"
      "      - {delay: 10}\n";
  const RunResult r = run_scenario(scenario(fleet, "resources: {loader: {capacity: 1}}\n", 2, 1));
  const ReplicationResult& rep = r.replications.at(0);
  EXPECT_DOUBLE_EQ(rep.makespan, 110.0);
  EXPECT_EQ(rep.fleets.at(0).breakdowns, 2);
  EXPECT_DOUBLE_EQ(rep.fleets.at(0).repair_time, 10.0);
  EXPECT_DOUBLE_EQ(rep.resources.at(0).utilization, 100.0 / 110.0);
}

// m = 4 units, N = 400 cycles of c = 60 s (a fixed delay), exponential
// failures (MTBF 600 s) and repairs (MTTR 120 s): each unit's repairs add
// MTTR/MTBF = 0.2 of its operating time, and the last cycles end at most one
// cycle (with its repairs) apart, so E[makespan] lies in
// [(N c / m)(1 + 0.2), (N c / m)(1 + 0.2) + c (1 + 0.2)] = [7200, 7272];
// the breakdowns are Poisson with mean N c / MTBF = 40. Tolerance: 3
// standard errors of the mean over 300 replications.
TEST(Breakdowns, ExponentialFailuresStretchTheMakespanByTheRepairShare) {
  const char* fleet =
      "    count: 4\n    breakdowns: {every: {exponential: {mean: 600}}, repair: {exponential: "
      "{mean: 120}}}\n"
      "    cycle:\n      - {delay: 60}\n";
  const int reps = 300;
  const RunResult r = run_scenario(scenario(fleet, "", 400, reps));
  double m = 0.0, m2 = 0.0, b = 0.0, b2 = 0.0;
  for (const auto& rep : r.replications) {
    m += rep.makespan;
    m2 += rep.makespan * rep.makespan;
    b += static_cast<double>(rep.fleets.at(0).breakdowns);
    b2 += static_cast<double>(rep.fleets.at(0).breakdowns * rep.fleets.at(0).breakdowns);
  }
  const double n = reps;
  m /= n;
  b /= n;
  const double se_m = std::sqrt((m2 / n - m * m) / (n - 1.0)),
               se_b = std::sqrt((b2 / n - b * b) / (n - 1.0));
  EXPECT_GE(m, 7200.0 - 3.0 * se_m);
  EXPECT_LE(m, 7272.0 + 3.0 * se_m);
  EXPECT_NEAR(b, 40.0, 3.0 * se_b);
  EXPECT_LT(3.0 * se_m, 60.0);  // sharp enough: forgetting the repairs (6000) fails by far
}

// Each unit's failures come from its own stream: the results do not depend on
// the number of jobs.
TEST(Breakdowns, ResultsDoNotDependOnJobs) {
  const char* fleet =
      "    count: 3\n    breakdowns: {every: {exponential: {mean: 100}}, repair: {uniform: {min: "
      "5, max: 30}}}\n"
      "    cycle:\n      - {use: loader, duration: {exponential: {mean: 20}}}\n      - {travel: "
      "[pit, dump]}\n"
      "      - {travel: [dump, pit]}\n";
  const Scenario sc = scenario(fleet, "resources: {loader: {capacity: 1}}\n", 60, 6);
  RunOptions one, two;
  two.jobs = 2;
  const RunResult a = run_scenario(sc, one), b = run_scenario(sc, two);
  for (std::size_t k = 0; k < a.replications.size(); ++k) {
    EXPECT_EQ(a.replications[k].makespan, b.replications[k].makespan);
    EXPECT_EQ(a.replications[k].fleets[0].breakdowns, b.replications[k].fleets[0].breakdowns);
    EXPECT_EQ(a.replications[k].fleets[0].repair_time, b.replications[k].fleets[0].repair_time);
    EXPECT_GT(a.replications[k].fleets[0].breakdowns, 0);
  }
}

}  // namespace
}  // namespace sitesim::activities
