// Fleet breakdowns through the CLI: summary.json's per-fleet `breakdowns` and
// `repair_time` (only for a fleet with breakdowns), and equipment.csv's knots
// of a unit standing in repair. Expected values by hand: the deterministic
// one-unit haul of tests/activities/breakdowns_test.cpp (6 failures of 15 s,
// one of them 5 s into the return leg at [60, 50], standing 165-180 s).
#include "cli_helpers.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace sitesim::test {
namespace {

const char* kHaul = R"(sitesim: 1
site:
  boundary: [[0, 0], [120, 0], [120, 100], [0, 100]]
  points: {pit: [10, 50], dump: [110, 50]}
fleets:
  - id: trucks
    count: 1
    radius: 2
    speed: 10
    start_at: pit
    breakdowns: {every: 45, repair: 15}
    cycle: [{delay: 30}, {travel: [pit, dump]}, {delay: 20}, {travel: [dump, pit]}]
  - {id: spare, count: 1, radius: 2, speed: 10, start_at: [10, 20], cycle: [{delay: 5}]}
activities:
  - {id: haul, work: {fleet: trucks, cycles: 4}}
run: {replications: 2}
)";

TEST(BreakdownsCli, SummaryGivesBreakdownsAndRepairTimeOfFleetsThatFail) {
  const auto dir = scratch_dir("breakdowns_cli");
  std::ofstream(dir / "haul.yaml") << kHaul;
  const auto r = run_sitesim(
      "run " + (dir / "haul.yaml").string() + " -o " + (dir / "out").string() + " --quiet",
      dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(read_file(dir / "out/summary.json"));
  EXPECT_EQ(j["makespan"]["mean"], 370.0);
  EXPECT_EQ(j["fleets"]["trucks"]["breakdowns"], 6.0);
  EXPECT_EQ(j["fleets"]["trucks"]["repair_time"], 90.0);
  EXPECT_TRUE(j["fleets"]["trucks"].contains("breakdowns_ci95"));
  EXPECT_FALSE(j["fleets"]["spare"].contains("breakdowns"));  // no breakdowns: no such figures
  EXPECT_FALSE(j["fleets"]["spare"].contains("repair_time"));
  EXPECT_NE(read_file(dir / "out/activities.csv").find("\n0,haul,0,370,4,true,90\n"),
            std::string::npos);
  // The unit standing in repair on the return leg: two knots at [60, 50].
  const std::string eq = read_file(dir / "out/equipment.csv");
  EXPECT_NE(eq.find("0,trucks#1,165,60,50,"), std::string::npos) << eq;
  EXPECT_NE(eq.find("0,trucks#1,180,60,50,"), std::string::npos) << eq;
}

}  // namespace
}  // namespace sitesim::test
