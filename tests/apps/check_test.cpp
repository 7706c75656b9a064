// `sitesim check`: expected against got, exit codes, JUnit XML, --jobs, and
// metric-path lookup against summary.json (unit level).
#include "check_eval.h"
#include "cli_helpers.h"

#include <gtest/gtest.h>

#include <fstream>

namespace sitesim::test {
namespace {

// Two fixed activities in sequence: makespan 100 + 50 = 150 s by hand.
std::string scenario(const std::string& expect) {
  return "sitesim: 1\nname: two steps\nsite:\n  boundary: [[0, 0], [10, 0], [10, 10], [0, 10]]\n"
         "activities:\n  - id: a\n    duration: 100\n  - id: b\n    after: [a]\n    duration: "
         "50\n" +
         expect;
}

std::filesystem::path write(const std::filesystem::path& dir, const std::string& name,
                            const std::string& text) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

TEST(Check, PassingExpectationsExitZeroAndShowExpectedAndGot) {
  const auto dir = scratch_dir("check_pass");
  write(
      dir / "suite", "ok.yaml",
      scenario(
          "expect:\n  makespan: 150\n  activities.b.start: {min: 99, max: 101}\n  trips.count: 0\n"
          "  makespan.sd: 0\n  activities.a.finish: {approx: 100, rel: 0.001}\n"));
  const auto r = run_sitesim("check " + (dir / "suite").string(), dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("= 150"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("in [99, 101]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("5 expectations in 1 scenario: 5 passed, 0 failed\n"), std::string::npos)
      << r.out;
}

// The summary line counts expectations and scenarios apart: 2 + 1 expectations
// in 4 scenarios, one of which has no expect: and one does not load.
TEST(Check, SummaryLineCountsExpectationsAndScenariosSeparately) {
  const auto dir = scratch_dir("check_counts");
  write(dir / "suite", "a.yaml", scenario("expect:\n  makespan: 150\n  trips.count: 1\n"));
  write(dir / "suite", "b.yaml", scenario("expect:\n  makespan: 150\n"));
  write(dir / "suite", "c.yaml", scenario(""));
  write(dir / "suite", "d.yaml", "sitesim: 1\n");
  const auto r = run_sitesim("check " + (dir / "suite").string(), dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.out.find("3 expectations in 4 scenarios: 2 passed, 1 failed; 1 scenario without "
                       "expect:; 1 scenario "
                       "does not load\n"),
            std::string::npos)
      << r.out;
}

TEST(Check, FailedExpectationExitsOneAndSaysWhatItGot) {
  const auto dir = scratch_dir("check_fail");
  const auto f = write(dir, "bad.yaml", scenario("expect:\n  makespan: 140\n  trips.count: 0\n"));
  const auto r = run_sitesim("check " + f.string(), dir.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("makespan: expected = 140, got 150"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("FAIL"), std::string::npos);
}

TEST(Check, UnknownMetricPathIsAFailureNamingThePath) {
  const auto dir = scratch_dir("check_unknown");
  const auto f = write(dir, "u.yaml", scenario("expect:\n  activities.nope.start: 0\n"));
  const auto r = run_sitesim("check " + f.string(), dir.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("unknown metric path 'activities.nope.start': summary.json has no 'nope' "
                       "under 'activities' "
                       "(it has: a, b)"),
            std::string::npos)
      << r.err;
}

TEST(Check, ScenarioWithoutExpectIsReportedNotFailed) {
  const auto dir = scratch_dir("check_none");
  const auto f = write(dir, "n.yaml", scenario(""));
  const auto r = run_sitesim("check " + f.string(), dir.string());
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("(no expect: block)"), std::string::npos) << r.out;
}

TEST(Check, ScenarioThatDoesNotLoadExitsTwo) {
  const auto dir = scratch_dir("check_badinput");
  write(dir / "s", "ok.yaml", scenario("expect:\n  makespan: 150\n"));
  write(dir / "s", "broken.yaml", "sitesim: 1\nname: [unclosed\n");
  const auto r = run_sitesim("check " + (dir / "s").string(), dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("broken.yaml:"), std::string::npos) << r.err;
  EXPECT_EQ(run_sitesim("check " + (dir / "missing").string(), dir.string()).exit_code, 2);
}

TEST(Check, JunitXmlCountsTestsFailuresAndSkips) {
  const auto dir = scratch_dir("check_junit");
  write(dir / "s", "a.yaml", scenario("expect:\n  makespan: 150\n  trips.count: 3\n"));
  write(dir / "s", "b.yaml", scenario(""));
  const auto r = run_sitesim(
      "check " + (dir / "s").string() + " --junit " + (dir / "j.xml").string(), dir.string());
  EXPECT_EQ(r.exit_code, 1);
  const std::string xml = read_file(dir / "j.xml");
  EXPECT_NE(xml.find("<testsuites name=\"sitesim check\" tests=\"3\" failures=\"1\" errors=\"0\" "
                     "skipped=\"1\">"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<failure message=\"trips.count: expected = 3, got 0\"/>"), std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<skipped message=\"no expect: block\"/>"), std::string::npos) << xml;
}

TEST(Check, JobsDoNotChangeTheReport) {
  const auto dir = scratch_dir("check_jobs");
  const std::string suite = source_path("scenarios/suites/regression");
  const auto a =
      run_sitesim("check " + suite + " --jobs 1 --junit " + (dir / "1.xml").string(), dir.string());
  const auto b =
      run_sitesim("check " + suite + " --jobs 2 --junit " + (dir / "2.xml").string(), dir.string());
  EXPECT_EQ(a.exit_code, b.exit_code);
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(read_file(dir / "1.xml"), read_file(dir / "2.xml"));
}

TEST(CheckMetric, MeanObjectsReadAsTheirMeanAndLeavesAsThemselves) {
  const auto s = nlohmann::ordered_json::parse(
      R"({"makespan": {"mean": 5, "sd": 1, "ci95": [4, 6]}, "fleets": {"t": {"cycles": 3}}, "finished": true})");
  std::string why;
  EXPECT_EQ(cli::lookup_metric(s, "makespan", why), 5.0);
  EXPECT_EQ(cli::lookup_metric(s, "makespan.sd", why), 1.0);
  EXPECT_EQ(cli::lookup_metric(s, "fleets.t.cycles", why), 3.0);
  EXPECT_EQ(cli::lookup_metric(s, "finished", why), 1.0);
  EXPECT_FALSE(cli::lookup_metric(s, "makespan.ci95", why));
  EXPECT_EQ(why, "metric path 'makespan.ci95' names a array, not a number");
  EXPECT_FALSE(cli::lookup_metric(s, "fleets.u.cycles", why));
  EXPECT_EQ(
      why,
      "unknown metric path 'fleets.u.cycles': summary.json has no 'u' under 'fleets' (it has: t)");
}

TEST(CheckMetric, KindsCompareAsDocumented) {
  const auto s = nlohmann::ordered_json::parse(R"({"x": 100})");
  using K = activities::Expectation::Kind;
  auto e = [](K k, double v, double rel, std::optional<double> lo, std::optional<double> hi) {
    activities::Expectation x;
    x.metric = "x";
    x.kind = k;
    x.value = v;
    x.rel = rel;
    x.min = lo;
    x.max = hi;
    return x;
  };
  EXPECT_TRUE(cli::evaluate(e(K::exact, 100, 0, {}, {}), s).pass);
  EXPECT_FALSE(cli::evaluate(e(K::exact, 100.001, 0, {}, {}), s).pass);
  EXPECT_TRUE(cli::evaluate(e(K::approx, 104, 0.05, {}, {}), s).pass);   // |100 - 104| <= 5.2
  EXPECT_FALSE(cli::evaluate(e(K::approx, 110, 0.05, {}, {}), s).pass);  // 10 > 5.5
  EXPECT_TRUE(cli::evaluate(e(K::range, 0, 0, 100, {}), s).pass);        // bounds inclusive
  EXPECT_TRUE(cli::evaluate(e(K::range, 0, 0, {}, 100), s).pass);
  EXPECT_FALSE(cli::evaluate(e(K::range, 0, 0, 101, 200), s).pass);
}

// Per-worker figures (workers.<id>.*): the right-angle crossing waits 2 sqrt 5 s
// and leaves no residual conflict (its description derives both).
TEST(Check, ExpectNamesPerWorkerFigures) {
  const auto dir = scratch_dir("check_workers");
  std::string text =
      read_file(source_path("scenarios/suites/regression/crossing_right_angle_exact.yaml"));
  text = text.substr(0, text.find("expect:"));
  write(dir, "ok.yaml",
        text +
            "expect:\n  workers.crew.trips: 1\n  workers.crew.conflicts: {max: 0}\n"
            "  workers.crew.mean_wait: {approx: 4.4721, rel: 0.01}\n");
  const auto ok = run_sitesim("check " + (dir / "ok.yaml").string(), dir.string());
  EXPECT_EQ(ok.exit_code, 0) << ok.out << ok.err;
  EXPECT_NE(ok.out.find("3 expectations in 1 scenario: 3 passed, 0 failed"), std::string::npos)
      << ok.out;
  write(dir / "bad", "bad.yaml",
        text + "expect:\n  workers.crew.total_wait: {max: 1}\n  workers.crew.min_separation: 0\n");
  const auto bad = run_sitesim("check " + (dir / "bad" / "bad.yaml").string(), dir.string());
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("workers.crew.total_wait: expected <= 1, got 4.47"), std::string::npos)
      << bad.err;
  // No residual conflict: its least separation does not exist in this run.
  EXPECT_NE(bad.err.find("metric 'workers.crew.min_separation' does not exist in this run"),
            std::string::npos)
      << bad.err;
}

}  // namespace
}  // namespace sitesim::test
