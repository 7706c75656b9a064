// A run cut by run.horizon through the CLI: the warning, summary.json nulls
// and finished_fraction, activities.csv empty cells, the console table,
// report.html, `expect` on an absent figure, and sweep records / sweep.csv /
// merge with figures that exist in no replication of a variant. Expected
// values by hand (the same haul as tests/activities/horizon_cut_test.cpp).
#include "cli_helpers.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace sitesim::test {
namespace {

// The scenario and its hand derivation: scenarios/suites/regression/horizon_cut_haul.yaml
// (cut at 1110 s: 49 cycles, fleet busy 1706 s of 2 x 1010 s, loader busy 1010 of 1110 s).
const std::string kCutHaul =
    read_file(source_path("scenarios/suites/regression/horizon_cut_haul.yaml"));

std::filesystem::path write(const std::filesystem::path& dir, const std::string& name,
                            const std::string& text) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

// Cells of a CSV line, keeping empty ones (also a trailing one).
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',')
      out.emplace_back();
    else
      out.back().push_back(c);
  }
  return out;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(HorizonCutCli, RunWarnsAndSummaryHasNullsNotTheHorizon) {
  const auto dir = scratch_dir("cut_run");
  const auto f = write(dir, "cut.yaml", kCutHaul);
  const auto r = run_sitesim("run " + f.string() + " -o " + (dir / "out").string(), dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(
      r.err.find("warning: run.horizon (1110 s) cut the schedule short in 1 of 1 replication(s)"),
      std::string::npos)
      << r.err;
  const auto j = nlohmann::json::parse(read_file(dir / "out/summary.json"));
  EXPECT_EQ(j["finished"], false);
  EXPECT_EQ(j["finished_fraction"], 0.0);
  EXPECT_TRUE(j["makespan"]["mean"].is_null());
  EXPECT_TRUE(j["makespan"]["sd"].is_null());
  EXPECT_TRUE(j["makespan"]["ci95"].is_null());
  EXPECT_EQ(j["activities"]["prep"]["finish"], 100.0);
  EXPECT_EQ(j["activities"]["haul"]["start"], 100.0);
  EXPECT_TRUE(j["activities"]["haul"]["finish"].is_null());
  EXPECT_TRUE(j["activities"]["cleanup"]["start"].is_null());
  EXPECT_TRUE(j["activities"]["cleanup"]["finish"].is_null());
  EXPECT_EQ(j["fleets"]["trucks"]["cycles"], 49.0);
  EXPECT_NEAR(j["fleets"]["trucks"]["utilization"].get<double>(), 1706.0 / 2020.0, 1e-11);
  EXPECT_NEAR(j["resources"]["loader"]["utilization"].get<double>(), 1010.0 / 1110.0, 1e-11);
  EXPECT_NEAR(j["resources"]["loader"]["mean_queue"].get<double>(), 314.0 / 1110.0, 1e-11);
  EXPECT_NEAR(j["resources"]["loader"]["mean_wait"].get<double>(), 314.0 / 51.0, 1e-11);
  EXPECT_EQ(read_file(dir / "out/summary.json").find("1110"),
            std::string::npos);  // the horizon is no figure
  // activities.csv: an empty cell for what the horizon came before.
  const auto rows = lines(read_file(dir / "out/activities.csv"));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[1], "0,prep,0,100,0,true,0");
  EXPECT_EQ(rows[2], "0,haul,100,,49,false,0");
  EXPECT_EQ(rows[3], "0,cleanup,,,0,false,0");
  // The console table: no makespan, and says whose it would be.
  EXPECT_NE(r.out.find("makespan (finished only)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("finished_fraction"), std::string::npos) << r.out;
  const std::string html = read_file(dir / "out/report.html");
  EXPECT_NE(html.find("none: run.horizon cut the schedule short at 1110.0 s"), std::string::npos);
}

TEST(HorizonCutCli, QuietRunPrintsNoWarning) {
  const auto dir = scratch_dir("cut_quiet");
  const auto f = write(dir, "cut.yaml", kCutHaul);
  const auto r = run_sitesim(
      "run " + f.string() + " --quiet --no-report -o " + (dir / "out").string(), dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
}

TEST(HorizonCutCli, FinishedRunHasNoWarningAndItsMakespan) {
  const auto dir = scratch_dir("cut_none");
  std::string text = kCutHaul;
  text.replace(text.find("cycles: 1000"), 12, "cycles: 4");
  const auto f = write(dir, "ok.yaml", text);
  const auto r =
      run_sitesim("run " + f.string() + " --no-report -o " + (dir / "out").string(), dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("cut the schedule short"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("finished only"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(read_file(dir / "out/summary.json"));
  EXPECT_EQ(j["finished"], true);
  EXPECT_EQ(j["finished_fraction"], 1.0);
  EXPECT_EQ(j["makespan"]["mean"], 204.0);  // 4 cycles end at 194 s, cleanup 10 s
}

TEST(HorizonCutCli, ExpectOnAnAbsentFigureFailsSayingWhyAndFinishedIsExpressible) {
  const auto dir = scratch_dir("cut_expect");
  const auto f =
      write(dir, "cut.yaml",
            kCutHaul.substr(0, kCutHaul.find("expect:\n")) +  // this test's own expectations
                "expect:\n  makespan: 1110\n  finished: true\n  finished_fraction: 0\n"
                "  fleets.trucks.cycles: 49\n  activities.cleanup.start: 0\n");
  const auto r = run_sitesim("check " + f.string(), dir.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(
      r.err.find(
          "metric 'makespan' does not exist in this run (null: run.horizon cut the schedule short"),
      std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("metric 'activities.cleanup.start' does not exist in this run"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("finished: expected = 1, got 0"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("5 expectations in 1 scenario: 2 passed, 3 failed\n"), std::string::npos)
      << r.out;
  // finished_fraction 0 and the 49 cycles hold: a cut run's figures can be expected.
  EXPECT_EQ(r.err.find("finished_fraction:"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("fleets.trucks.cycles:"), std::string::npos) << r.err;
}

// Uniform [60, 200] s under horizons 50 (every replication cut), 130 (some)
// and 1000 (none).
const char* kMix = R"(sitesim: 1
site: {boundary: [[0, 0], [10, 0], [10, 10], [0, 10]]}
activities:
  - {id: a, duration: {uniform: {min: 60, max: 200}}}
run: {seed: 9, replications: 1, horizon: 100}
)";

TEST(HorizonCutCli, SweepRecordsNullsAndSweepCsvLeavesCellsEmpty) {
  const auto dir = scratch_dir("cut_sweep");
  const auto f = write(dir, "mix.yaml", kMix);
  const std::string sweep =
      "sweep " + f.string() + " --set run.horizon=50,130,1000 --replications 4 -q";
  ASSERT_EQ(run_sitesim(sweep + " -o " + (dir / "whole").string(), dir.string()).exit_code, 0);
  const auto record = nlohmann::json::parse(read_file(dir / "whole/runs/run-000000.json"));
  EXPECT_TRUE(record["metrics"]["makespan"].is_null());
  EXPECT_TRUE(record["metrics"]["activities.a.finish"].is_null());
  EXPECT_EQ(record["metrics"]["finished_fraction"], 0.0);
  const auto rows = lines(read_file(dir / "whole/sweep.csv"));
  ASSERT_EQ(rows.size(), 4u);
  const auto head = cells(rows[0]), cut = cells(rows[1]), some = cells(rows[2]),
             done = cells(rows[3]);
  auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(head.begin(), head.end(), name) - head.begin());
  };
  ASSERT_LT(col("activities.a.finish_ci95_hi"), head.size());
  ASSERT_EQ(cut.size(), head.size());
  for (const char* m : {"makespan", "makespan_ci95_lo", "makespan_ci95_hi", "activities.a.finish"})
    EXPECT_EQ(cut[col(m)], "") << m;
  EXPECT_EQ(cut[col("finished_fraction")], "0");
  EXPECT_EQ(cut[col("activities.a.start")], "0");
  EXPECT_EQ(done[col("finished_fraction")], "1");
  EXPECT_NE(done[col("makespan")], "");
  // Horizon 130 (runs 4..7): the mean is over the records with a makespan, beside their share.
  double sum = 0.0;
  int finished = 0;
  for (int run = 4; run < 8; ++run) {
    const auto rec = nlohmann::json::parse(
        read_file(dir / ("whole/runs/run-00000" + std::to_string(run) + ".json")));
    const auto& m = rec["metrics"]["makespan"];
    EXPECT_EQ(rec["metrics"]["finished_fraction"], m.is_null() ? 0.0 : 1.0);
    if (m.is_null()) continue;
    EXPECT_LT(m.get<double>(), 130.0);
    sum += m.get<double>();
    ++finished;
  }
  ASSERT_GT(finished, 0);  // seed 9 draws a mix (fixed: same numbers every run)
  ASSERT_LT(finished, 4);
  EXPECT_NEAR(std::stod(some[col("makespan")]), sum / finished, 1e-12);
  EXPECT_NEAR(std::stod(some[col("finished_fraction")]), finished / 4.0, 1e-15);
  // Shards merge to the same bytes, nulls and all.
  for (const char* s : {"1/2", "2/2"})
    ASSERT_EQ(run_sitesim(sweep + " --shard " + s + " -o " +
                              (dir / ("shard" + std::string(1, s[0]))).string(),
                          dir.string())
                  .exit_code,
              0);
  const auto m = run_sitesim("merge " + (dir / "shard1").string() + " " +
                                 (dir / "shard2").string() + " -q -o " + (dir / "merged").string(),
                             dir.string());
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_EQ(read_file(dir / "merged/sweep.csv"), read_file(dir / "whole/sweep.csv"));
}

}  // namespace
}  // namespace sitesim::test
