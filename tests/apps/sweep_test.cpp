// `sitesim sweep` end to end: sweep.csv against hand-computed makespans,
// common random numbers against `sitesim run`, determinism, --list-runs, bad input.
#include "cli_helpers.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace sitesim::test {
namespace {

const std::string kTravelBound = source_path("scenarios/suites/regression/fleet_travel_bound.yaml");
const std::string kFiniteSource =
    source_path("scenarios/suites/regression/fleet_finite_source.yaml");

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    for (std::string c; std::getline(l, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

// Deterministic fleet, load 10 s, rest of cycle 90 s, 10 cycles: N = 1 does
// 10 x 100 s; N = 2 ends with truck 2's 5th cycle at 10 + 500; N = 3: truck 1
// starts cycles 1, 4, 7, 10 at 0, 100, 200, 300 and ends at 400.
TEST(Sweep, WritesOneRowPerVariantWithHandComputedMakespans) {
  const auto dir = scratch_dir("sweep_rows");
  const auto r =
      run_sitesim("sweep " + kTravelBound + " --set fleets.trucks.count=1..3 --replications 2 -o " +
                      dir.string() + "/out",
                  dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = csv_rows(read_file(dir / "out/sweep.csv"));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0][0], "fleets.trucks.count");
  EXPECT_EQ(rows[0][1], "makespan");
  const std::size_t m = column(rows[0], "makespan"), lo = column(rows[0], "makespan_ci95_lo"),
                    hi = column(rows[0], "makespan_ci95_hi");
  const std::vector<std::string> expected{"1000", "510", "400"};
  for (std::size_t v = 0; v < 3; ++v) {
    EXPECT_EQ(rows[v + 1][0], std::to_string(v + 1));
    EXPECT_EQ(rows[v + 1][m], expected[v]);
    EXPECT_EQ(rows[v + 1][lo], expected[v]);  // deterministic: no spread
    EXPECT_EQ(rows[v + 1][hi], expected[v]);
  }
  EXPECT_NE(read_file(dir / "out/sweep.svg").find("<svg"), std::string::npos);
  EXPECT_NE(r.out.find("makespan"), std::string::npos);
}

// Common random numbers: variant count=3 of the sweep is exactly the file's
// own `sitesim run` (count 3) with the same replications.
// The file has no planning: section; --set takes the format's keys all the
// same (docs/cli.md), and the two spellings of --set give one sweep.
TEST(Sweep, SweepsKeysTheFileOmitsInBothSetForms) {
  const auto dir = scratch_dir("sweep_omitted");
  const auto r = run_sitesim(
      "sweep " + kTravelBound + " --set planning.velocity=exact,paper --set planning.margin " +
          "0.5,0.25 --set fleets.trucks.count=2 --replications 1 -q -o " + dir.string() + "/out",
      dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = csv_rows(read_file(dir / "out/sweep.csv"));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0][0], "planning.velocity");
  EXPECT_EQ(rows[0][1], "planning.margin");
  const std::size_t m = column(rows[0], "makespan");
  const std::vector<std::pair<std::string, std::string>> variants{
      {"exact", "0.5"}, {"exact", "0.25"}, {"paper", "0.5"}, {"paper", "0.25"}};
  for (std::size_t v = 0; v < variants.size(); ++v) {
    EXPECT_EQ(rows[v + 1][0], variants[v].first);
    EXPECT_EQ(rows[v + 1][1], variants[v].second);
    EXPECT_EQ(rows[v + 1][m],
              "510");  // the fleet's makespan (2 trucks), untouched by the planner's keys
  }
  const auto a = run_sitesim(
      "sweep " + kTravelBound + " --set planning.velocity=exact,paper --list-runs", dir.string());
  const auto b = run_sitesim(
      "sweep " + kTravelBound + " --set planning.velocity exact,paper --list-runs", dir.string());
  const auto c = run_sitesim(
      "sweep " + kTravelBound + " --set=planning.velocity=exact,paper --list-runs", dir.string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(a.out, c.out);
  EXPECT_NE(a.out.find("1,1,0,1,paper"), std::string::npos) << a.out;
}

TEST(Sweep, VariantEqualsTheSameScenarioRunOnItsOwn) {
  const auto dir = scratch_dir("sweep_crn");
  ASSERT_EQ(run_sitesim("sweep " + kFiniteSource +
                            " --set fleets.trucks.count=2,3 --replications 3 -q -o " +
                            dir.string() + "/sw",
                        dir.string())
                .exit_code,
            0);
  ASSERT_EQ(run_sitesim("run " + kFiniteSource + " --replications 3 -q -o " + dir.string() + "/run",
                        dir.string())
                .exit_code,
            0);
  const auto summary = nlohmann::json::parse(read_file(dir / "run/summary.json"));
  const auto rows = csv_rows(read_file(dir / "sw/sweep.csv"));
  ASSERT_EQ(rows.size(), 3u);
  const double sweep_mean = std::stod(rows[2][column(rows[0], "makespan")]);
  const double run_mean = summary["makespan"]["mean"].get<double>();
  EXPECT_NEAR(sweep_mean, run_mean, 1e-9 * run_mean);  // summary.json keeps 12 digits
  const double lo = std::stod(rows[2][column(rows[0], "makespan_ci95_lo")]);
  EXPECT_NEAR(lo, summary["makespan"]["ci95"][0].get<double>(), 1e-9 * run_mean);
  EXPECT_LT(lo, sweep_mean);  // stochastic: three different replications
}

TEST(Sweep, OutputDoesNotDependOnJobs) {
  const auto dir = scratch_dir("sweep_jobs");
  const std::string base =
      "sweep " + kFiniteSource + " --set fleets.trucks.count=1..3 --replications 2 -q -o ";
  ASSERT_EQ(run_sitesim(base + dir.string() + "/j1 --jobs 1", dir.string()).exit_code, 0);
  ASSERT_EQ(run_sitesim(base + dir.string() + "/j2 --jobs 2", dir.string()).exit_code, 0);
  EXPECT_EQ(read_file(dir / "j1/sweep.csv"), read_file(dir / "j2/sweep.csv"));
  EXPECT_EQ(read_file(dir / "j1/sweep.svg"), read_file(dir / "j2/sweep.svg"));
}

TEST(Sweep, ListRunsGivesEveryRunItsVariantReplicationAndSeed) {
  const auto dir = scratch_dir("sweep_list");
  const auto r =
      run_sitesim("sweep " + kTravelBound +
                      " --set fleets.trucks.count=1,2 --set resources.loader.capacity=1..2"
                      " --replications 2 --list-runs",
                  dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = csv_rows(r.out);
  ASSERT_EQ(rows.size(), 9u);
  EXPECT_EQ(rows[0],
            (std::vector<std::string>{"run", "variant", "replication", "seed",
                                      "fleets.trucks.count", "resources.loader.capacity"}));
  EXPECT_EQ(rows[1], (std::vector<std::string>{"0", "0", "0", "1", "1", "1"}));
  EXPECT_EQ(rows[4], (std::vector<std::string>{"3", "1", "1", "1", "1", "2"}));
  EXPECT_EQ(rows[8], (std::vector<std::string>{"7", "3", "1", "1", "2", "2"}));
  EXPECT_FALSE(std::filesystem::exists(dir / "runs"));  // listing runs nothing
}

TEST(Sweep, ListRunsOfAShardIsItsRoundRobinSlice) {
  const auto dir = scratch_dir("sweep_list_shard");
  const auto r = run_sitesim("sweep " + kTravelBound +
                                 " --set fleets.trucks.count=1..4 --replications 2 --shard 2/3"
                                 " --list-runs",
                             dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = csv_rows(r.out);
  ASSERT_EQ(rows.size(), 4u);  // runs 1, 4, 7 of 8
  EXPECT_EQ(rows[1][0], "1");
  EXPECT_EQ(rows[2][0], "4");
  EXPECT_EQ(rows[3][0], "7");
}

struct BadSweep {
  std::string args;
  std::string message;
};

class SweepBadInput : public ::testing::TestWithParam<BadSweep> {};

TEST_P(SweepBadInput, ExitsTwoWithAClearMessage) {
  const auto dir = scratch_dir("sweep_bad");
  const auto r =
      run_sitesim("sweep " + kTravelBound + " " + GetParam().args + " -o " + dir.string() + "/out",
                  dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(GetParam().message), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out/sweep.csv"));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SweepBadInput,
    ::testing::Values(
        BadSweep{"--set fleets.trucks.count=abc", "--set fleets.trucks.count"},
        BadSweep{"--set fleets.trucks.count=1,2.5", "--set fleets.trucks.count"},
        BadSweep{"--set fleets.truck.count=1..3",
                 "--set fleets.truck.count: unknown key 'fleets.truck.count' (did you mean "
                 "'fleets.trucks.count'?)"},
        BadSweep{"--set planing.velocity=exact,paper",
                 "--set planing.velocity: unknown key 'planing.velocity' (did you mean "
                 "'planning.velocity'?)"},
        BadSweep{"--set fleets.trucks.count=5..3",
                 "--set fleets.trucks.count=5..3: empty range 5..3"},
        BadSweep{"--set fleets.trucks.count=1..3 --shard 4/3", "--shard 4/3 is out of range"},
        BadSweep{"--set fleets.trucks.count=1..3 --shard 0/3", "--shard 0/3 is out of range"},
        BadSweep{"", "a sweep needs at least one --set KEY=VALUES"},
        BadSweep{"--set fleets.trucks=1", "--set fleets.trucks"}));

}  // namespace
}  // namespace sitesim::test
