// The CLI's contract (docs/cli.md): exit codes, diagnostics on stderr,
// run outputs, determinism across --jobs.
#include "cli_helpers.h"

#include <gtest/gtest.h>

#include <fstream>

namespace sitesim::test {
namespace {

TEST(Cli, ValidateAcceptsShippedScenarioWithExitZero) {
  const auto dir = scratch_dir("validate-ok");
  const auto v = run_sitesim("validate " + source_path("scenarios/earthmoving.yaml"), dir.string());
  EXPECT_EQ(v.exit_code, 0) << v.err;
  EXPECT_NE(v.out.find(": ok ("), std::string::npos);
}

TEST(Cli, ValidateReportsEveryFileAndExitsTwoOnAnyError) {
  const auto dir = scratch_dir("validate-bad");
  const std::string bad = source_path("tests/invalid/precedence-cycle.yaml");
  const auto v = run_sitesim("validate " + source_path("scenarios/earthmoving.yaml") + " " + bad,
                             dir.string());
  EXPECT_EQ(v.exit_code, 2);
  EXPECT_NE(v.err.find(bad + ":8:5: error: activities: precedence cycle"), std::string::npos)
      << v.err;
  EXPECT_NE(v.err.find("1 of 2 scenario(s) have errors"), std::string::npos) << v.err;
}

TEST(Cli, ValidatePrintsPlausibilityWarningsAndStillPasses) {
  const auto dir = scratch_dir("validate-warn");
  const auto f = dir / "fast.yaml";
  std::ofstream(f) << "sitesim: 1\nsite:\n  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]\n"
                      "workers:\n  - {id: runner, radius: 0.5, speed: 12, trips: [{from: [10, 10], "
                      "to: [10, 10]}]}\n";
  const auto v = run_sitesim("validate " + f.string(), dir.string());
  EXPECT_EQ(v.exit_code, 0) << v.err;
  EXPECT_NE(v.err.find(f.string() +
                       ":5:38: warning: workers[0].speed: 12 m/s is faster than a worker walks"),
            std::string::npos)
      << v.err;
  EXPECT_NE(
      v.err.find(f.string() +
                 ":5:50: warning: workers[0].trips[0]: the trip starts and ends at the same point"),
      std::string::npos)
      << v.err;
  EXPECT_NE(v.out.find(": ok ("), std::string::npos) << v.out;
}

TEST(Cli, UnknownCommandAndBadOptionsAreUsageErrors) {
  const auto dir = scratch_dir("usage");
  EXPECT_EQ(run_sitesim("frobnicate", dir.string()).exit_code, 2);
  EXPECT_EQ(run_sitesim("", dir.string()).exit_code, 2);
  const auto r = run_sitesim("run " + source_path("scenarios/earthmoving.yaml") + " --jobs zero",
                             dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--jobs expects an integer (got 'zero')"), std::string::npos) << r.err;
  EXPECT_EQ(
      run_sitesim("run " + source_path("scenarios/earthmoving.yaml") + " --bogus", dir.string())
          .exit_code,
      2);
}

TEST(Cli, HelpListsEveryCommand) {
  const auto dir = scratch_dir("help");
  const auto r = run_sitesim("--help", dir.string());
  EXPECT_EQ(r.exit_code, 0);
  for (const char* c : {"sitesim validate", "sitesim run"})
    EXPECT_NE(r.out.find(c), std::string::npos) << c;
}

TEST(Cli, RunWritesEveryOutputFileAtomically) {
  const auto dir = scratch_dir("run-files");
  const auto r = run_sitesim("run " + source_path("scenarios/earthmoving.yaml") + " -o " +
                                 (dir / "out").string() + " --trace --quiet",
                             dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_TRUE(r.err.empty()) << r.err;
  for (const char* f :
       {"summary.json", "activities.csv", "trips.csv", "conflicts.csv", "epochs.csv",
        "stations.csv", "events.csv", "trajectories.csv", "equipment.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / f)) << f;
  for (const auto& e : std::filesystem::directory_iterator(dir / "out"))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
}

TEST(Cli, RunOutputIsByteIdenticalWhateverTheJobCount) {
  const auto dir = scratch_dir("run-jobs");
  const std::string sc = source_path("scenarios/earthmoving.yaml");
  for (const char* jobs : {"1", "2"}) {
    const auto r = run_sitesim("run " + sc + " --replications 3 --trace --quiet --jobs " +
                                   std::string(jobs) + " -o " + (dir / jobs).string(),
                               dir.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  for (const char* f : {"summary.json", "activities.csv", "trips.csv", "conflicts.csv",
                        "epochs.csv", "events.csv", "trajectories.csv", "equipment.csv"}) {
    const std::string a = read_file(dir / "1" / f), b = read_file(dir / "2" / f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, b) << f;
  }
}

TEST(Cli, RoadmapSearchOutputIsByteIdenticalWhateverTheJobCount) {
  // The earthmoving scenario in format 2: fleet units queue and park
  // (standing footprints), trips take the roadmap search.
  const auto dir = scratch_dir("run-jobs-roadmap");
  std::string text = read_file(source_path("scenarios/earthmoving.yaml"));
  text.replace(text.find("sitesim: 1"), 10, "sitesim: 2");
  text.replace(text.find("  alternatives: 3\n"), 18, "");
  const auto sc = dir / "earthmoving-v2.yaml";
  std::ofstream(sc) << text;
  for (const char* jobs : {"1", "2"}) {
    const auto r =
        run_sitesim("run " + sc.string() + " --replications 3 --quiet --no-report --jobs " +
                        std::string(jobs) + " -o " + (dir / jobs).string(),
                    dir.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const std::string a = read_file(dir / "1" / "trips.csv"), b = read_file(dir / "2" / "trips.csv");
  EXPECT_NE(a.find(",safe,"), std::string::npos);
  EXPECT_EQ(a, b);
  EXPECT_EQ(read_file(dir / "1" / "conflicts.csv"), read_file(dir / "2" / "conflicts.csv"));
}

}  // namespace
}  // namespace sitesim::test
