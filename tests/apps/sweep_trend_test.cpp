// Sweep expectations (`expect.sweep` of `sitesim check`): the rank
// correlation against hand values, trends on hand-made sweep tables, the
// one-line reading of a sweep, and the CLI on a swept and a flat case.
#include "check_trend.h"
#include "cli_helpers.h"
#include "sweep_reading.h"
#include "sweep_table.h"

#include <gtest/gtest.h>

#include <fstream>

namespace sitesim::test {
namespace {

using cli::SweepTable;
using cli::VariantRow;

// One-key table: key fleets.trucks.count = 1..n, metric -> means.
SweepTable table(const std::map<std::string, std::vector<double>>& columns) {
  SweepTable t;
  t.keys = {"fleets.trucks.count"};
  const std::size_t n = columns.begin()->second.size();
  for (std::size_t i = 0; i < n; ++i) {
    VariantRow row;
    row.values = {std::to_string(i + 1)};
    for (const auto& [m, v] : columns) row.stats[m] = {v[i], 0.0, v[i], v[i], 3};
    t.rows.push_back(row);
  }
  for (const auto& [m, v] : columns) t.metrics.push_back(m);
  return t;
}

activities::SweepTrend trend(const std::string& metric, bool increasing,
                             std::optional<double> rho = std::nullopt) {
  activities::SweepTrend t;
  t.metric = metric;
  t.increasing = increasing;
  t.spearman = rho;
  return t;
}

TEST(SweepTrend, SpearmanMatchesHandValues) {
  EXPECT_DOUBLE_EQ(cli::spearman({1, 2, 3, 4}, {10, 20, 30, 40}), 1.0);
  EXPECT_DOUBLE_EQ(cli::spearman({1, 2, 3, 4}, {9, 5, 2, 1}), -1.0);
  // Ranks of y = {1, 3, 2, 4}: sum d^2 = 2, rho = 1 - 6 * 2 / (4 * 15) = 0.8.
  EXPECT_NEAR(cli::spearman({1, 2, 3, 4}, {1, 30, 20, 40}), 0.8, 1e-12);
  // Ties: y ranks {1.5, 1.5, 3}: Pearson on ranks = 0.866025 (sqrt(3) / 2).
  EXPECT_NEAR(cli::spearman({1, 2, 3}, {5, 5, 7}), std::sqrt(3.0) / 2.0, 1e-12);
  EXPECT_EQ(cli::spearman({1, 2, 3}, {0, 0, 0}), 0.0);  // flat: no trend
}

TEST(SweepTrend, StrictStepsPassAndAFlatStepFailsNamingIt) {
  const SweepTable t = table({{"makespan", {400, 300, 250, 250, 240}}});
  auto all = trend("makespan", false);
  const auto bad = cli::evaluate_trend(all, t);
  EXPECT_FALSE(bad.pass);
  EXPECT_NE(bad.message.find("from 3 to 4 its mean goes from 250 to 250"), std::string::npos)
      << bad.message;
  all.over_lo = 1;
  all.over_hi = 3;
  const auto ok = cli::evaluate_trend(all, t);
  EXPECT_TRUE(ok.pass) << ok.message;
  EXPECT_DOUBLE_EQ(*ok.got, -1.0);
}

TEST(SweepTrend, SpearmanThresholdInTheTrendsDirection) {
  const SweepTable t =
      table({{"conflicts.naive", {1, 3, 2, 4}}, {"conflicts.exposure", {0, 0, 0, 0}}});
  EXPECT_TRUE(cli::evaluate_trend(trend("conflicts.naive", true, 0.8), t).pass);
  EXPECT_FALSE(cli::evaluate_trend(trend("conflicts.naive", true, 0.81), t).pass);
  EXPECT_FALSE(cli::evaluate_trend(trend("conflicts.naive", false, 0.5), t).pass);
  const auto flat = cli::evaluate_trend(trend("conflicts.exposure", true, 0.8), t);
  EXPECT_FALSE(flat.pass);
  EXPECT_NE(flat.message.find("got Spearman rho 0"), std::string::npos) << flat.message;
}

TEST(SweepTrend, MissingMetricOrTooFewVariantsFailSayingWhy) {
  const SweepTable t = table({{"makespan", {3, 2, 1}}});
  const auto missing = cli::evaluate_trend(trend("trips.mean_wait", true, 0.5), t);
  EXPECT_FALSE(missing.pass);
  EXPECT_NE(missing.message.find("does not exist in variant fleets.trucks.count = 1"),
            std::string::npos);
  auto narrow = trend("makespan", false);
  narrow.over_lo = narrow.over_hi = 2;
  EXPECT_NE(cli::evaluate_trend(narrow, t).message.find("fewer than two variants"),
            std::string::npos);
}

TEST(SweepReading, ComputedFromTheTable) {
  // 1 -> 4 trucks: makespan 7200 -> 1850 s is 74% shorter (2.00 h to 0.51 h);
  // exposure 2 -> 10 s is 5.0-fold; wait 0.5 -> 0.6 is under 1.5-fold (no
  // factor); the steps save 50%, 44%, 7.5%: under 10% only beyond 3 trucks.
  const SweepTable t = table({{"makespan", {7200, 3600, 2000, 1850}},
                              {"conflicts.exposure", {2, 4, 8, 10}},
                              {"conflicts.naive", {1, 1, 1, 1}},
                              {"trips.mean_wait", {0.5, 0.5, 0.6, 0.6}}});
  EXPECT_EQ(cli::sweep_reading(t),
            "From 1 to 4 trucks the job is 74% shorter (2.00 h to 0.51 h), while exposure in "
            "conflict rises "
            "5.0-fold (2.0 s to 10.0 s), the count of naive conflicts stays at 1.0, the mean wait "
            "per trip rises (0.50 s to "
            "0.60 s); beyond 3 trucks each further step shortens the job by less than 10%.");
}

TEST(SweepReading, NoReadingForTwoKeys) {
  SweepTable t = table({{"makespan", {2, 1}}});
  t.keys.push_back("run.seed");
  EXPECT_EQ(cli::sweep_reading(t), "");
}

TEST(SweepIntervals, CompanionFileNamesEveryMetricsMethod) {
  const SweepTable t =
      table({{"makespan", {2, 1}}, {"conflicts.naive", {1, 2}}, {"finished_fraction", {1, 1}}});
  const std::string csv = cli::intervals_csv(t);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "metric,method,note");
  EXPECT_NE(csv.find("\nconflicts.naive,poisson-exact,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nfinished_fraction,wilson,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nmakespan,t-clipped-0,"), std::string::npos) << csv;
}

// Two fixed activities; a's duration swept: makespan 100 + 50, 200 + 50, 300 + 50.
std::string swept(const std::string& trends) {
  return "sitesim: 1\nname: two steps\nsite:\n  boundary: [[0, 0], [10, 0], [10, 10], [0, 10]]\n"
         "activities:\n  - id: a\n    duration: 100\n  - id: b\n    after: [a]\n    duration: 50\n"
         "expect:\n  sweep:\n    set: activities.a.duration=100,200,300\n    replications: 2\n    "
         "trends:\n" +
         trends;
}

std::filesystem::path write(const std::filesystem::path& dir, const std::string& text) {
  std::ofstream(dir / "s.yaml") << text;
  return dir / "s.yaml";
}

TEST(CheckSweep, TrendThatHoldsPasses) {
  const auto dir = scratch_dir("pass");
  const auto f =
      write(dir, swept("      - {metric: makespan, trend: increasing}\n"
                       "      - {metric: activities.b.start, trend: increasing, spearman: 1}\n"));
  const auto r = run_sitesim("check " + f.string(), dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("sweep makespan"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 expectations in 1 scenario: 2 passed, 0 failed\n"), std::string::npos)
      << r.out;
}

TEST(CheckSweep, FlatOrReversedTrendFailsWithExitOne) {
  const auto dir = scratch_dir("flat");
  const auto f =
      write(dir, swept("      - {metric: makespan, trend: decreasing}\n"
                       "      - {metric: trips.count, trend: increasing, spearman: 0.8}\n"));
  const auto r = run_sitesim("check " + f.string(), dir.string());
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("sweep makespan: expected decreasing each step over activities.a.duration, "
                       "but from 100 to "
                       "200 its mean goes from 150 to 250"),
            std::string::npos)
      << r.err;
  EXPECT_NE(
      r.err.find(
          "sweep trips.count: expected increasing, rho >= 0.8 over activities.a.duration, got "
          "Spearman rho 0"),
      std::string::npos)
      << r.err;
}

TEST(CheckSweep, SweepThatCannotBeSetUpIsBadInputLocated) {
  const auto dir = scratch_dir("badkey");
  std::string text = swept("      - {metric: makespan, trend: increasing}\n");
  text.replace(text.find("activities.a.duration=100,200,300"), 33, "activities.zz.duration=1,2");
  const auto r = run_sitesim("check " + write(dir, text).string(), dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("s.yaml:13:10: error: expect.sweep.set: "), std::string::npos) << r.err;
}

TEST(CheckSweep, FlagshipWithoutItsCrossingTrafficLosesItsTradeOffAndFails) {
  // The flagship with its dump moved next to the pit (x 40, the crossings
  // begin at x 114): no truck passes a crossing, the safety figures are 0 for
  // every fleet size, so the expectations that they rise must fail.
  const auto dir = scratch_dir("flat_flagship");
  std::string text = read_file(source_path("scenarios/flagship.yaml"));
  const std::size_t at = text.find("dump: [375, 80]");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 15, "dump: [40, 80]");
  std::ofstream(dir / "flat.yaml") << text;
  const auto r = run_sitesim("check " + (dir / "flat.yaml").string(), dir.string());
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(
      r.err.find(
          "sweep conflicts.naive: expected increasing, rho >= 0.8 over fleets.trucks.count, got "
          "Spearman rho 0"),
      std::string::npos)
      << r.err;
  // The summary line counts expectations: as many failed as the table has FAIL rows.
  std::size_t fails = 0;
  for (std::size_t f = r.out.find("FAIL"); f != std::string::npos; f = r.out.find("FAIL", f + 1))
    ++fails;
  EXPECT_GE(fails, 1u);
  EXPECT_NE(r.out.find("5 expectations in 1 scenario: " + std::to_string(5 - fails) + " passed, " +
                       std::to_string(fails) + " failed\n"),
            std::string::npos)
      << r.out;
}

}  // namespace
}  // namespace sitesim::test
