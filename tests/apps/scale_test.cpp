// `sitesim run` at scale: replications are streamed to the CSV writers in
// batches (bytes independent of --jobs and of the batching, memory flat in
// the replication count), --replications is bounded, and a trip that ends
// after the horizon is flagged instead of counted as conflict-free.
#include "cli_helpers.h"

#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"

#include <spawn.h>
#include <sys/resource.h>

#include <cstdlib>
#include <map>

extern char** environ;

namespace sitesim::test {
namespace {

namespace fs = std::filesystem;

// A small scenario: two trips per replication past a back-and-forth truck.
constexpr const char* kSmall = R"(sitesim: 1
site: {boundary: [[0,0],[100,0],[100,100],[0,100]], obstacles: [{id: hut, rect: {min: [40,40], max: [60,60]}}]}
equipment:
  - {id: truck, radius: 2, speed: 2, route: [[10,20],[90,20]], pattern: back-and-forth}
workers:
  - {id: w, radius: 0.5, speed: 1.5, trips: [{from: [50,10], to: [50,90], depart: 0}, {from: [10,10], to: [90,90], depart: 60}]}
run: {horizon: 1h}
)";

fs::path write_scenario(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path p = dir / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

// Peak resident set (KiB) of one `sitesim ARGS...` child, via wait4.
long peak_rss_kib(const std::vector<std::string>& args) {
  std::vector<std::string> all{sitesim_binary()};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return -1;
  return usage.ru_maxrss;
}

std::vector<std::string> rows_of(const std::string& csv) {
  std::vector<std::string> out;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(StreamedRun, ManyBatchesGiveTheSameBytesWhateverTheJobs) {
  // 40 replications are several batches at every --jobs here (at most 8 per job).
  const auto dir = scratch_dir("jobs");
  const auto sc = source_path("scenarios/earthmoving.yaml");
  for (const char* jobs : {"1", "2", "3"}) {
    const auto r =
        run_sitesim("run " + sc + " --replications 40 --trace --no-report --quiet --jobs " +
                        std::string(jobs) + " -o " + (dir / jobs).string(),
                    dir.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  for (const char* f : {"summary.json", "activities.csv", "trips.csv", "conflicts.csv",
                        "epochs.csv", "events.csv", "trajectories.csv", "equipment.csv"}) {
    EXPECT_EQ(read_file(dir / "1" / f), read_file(dir / "2" / f)) << f;
    EXPECT_EQ(read_file(dir / "1" / f), read_file(dir / "3" / f)) << f;
  }
  for (const char* f :
       {"trajectories.csv", "equipment.csv"})  // every replication's rows, not just the first batch
    EXPECT_NE(read_file(dir / "3" / f).find("\n39,"), std::string::npos)
        << f << " lacks the last replication";
}

TEST(StreamedRun, RowsAreThoseOfTheWholeRunInReplicationOrder) {
  // Reference: the library's collect-everything run_scenario, in process.
  const auto dir = scratch_dir("rows");
  const auto sc_path = write_scenario(dir, "small.yaml", kSmall);
  const auto r = run_sitesim("run " + sc_path.string() +
                                 " --replications 30 --no-report --quiet --jobs 2 -o " +
                                 (dir / "out").string(),
                             dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto sc = activities::load_scenario_or_throw(sc_path.string());
  activities::RunOptions opts;
  opts.replications = 30;
  const auto whole = activities::run_scenario(sc, opts);
  const auto rows = rows_of(read_file(dir / "out" / "trips.csv"));
  std::size_t row = 1;  // after the header
  for (const auto& rep : whole.replications) {
    for (const auto& t : rep.trips) {
      ASSERT_LT(row, rows.size());
      const std::string lead =
          std::to_string(rep.replication) + "," + std::to_string(t.index) + ",w,";
      EXPECT_EQ(rows[row].rfind(lead, 0), 0u) << rows[row];
      EXPECT_NE(rows[row].find("," + activities::to_string(t.status) + ","), std::string::npos)
          << rows[row];
      ++row;
    }
  }
  EXPECT_EQ(row, rows.size());
}

TEST(StreamedRun, PeakMemoryDoesNotGrowWithTheReplicationCount) {
  // Holding every replication (as before streaming) costs about 10 KiB per
  // replication of this scenario: 3000 of them would add some 30 MiB.
  const auto dir = scratch_dir("memory");
  const auto sc = write_scenario(dir, "small.yaml", kSmall).string();
  const long few =
      peak_rss_kib({"run", sc, "--replications", "200", "--quiet", "-o", (dir / "few").string()});
  const long many =
      peak_rss_kib({"run", sc, "--replications", "3000", "--quiet", "-o", (dir / "many").string()});
  ASSERT_GT(few, 0);
  ASSERT_GT(many, 0);
  EXPECT_LT(many - few, 8 * 1024) << "peak RSS " << few << " KiB for 200 replications, " << many
                                  << " KiB for 3000";
  EXPECT_EQ(rows_of(read_file(dir / "many" / "trips.csv")).size(), 1u + 2u * 3000u);
}

TEST(RunLimits, ReplicationsOnTheCommandLineAreBoundedByTheFormatsMaximum) {
  const auto dir = scratch_dir("reps");
  const auto sc = write_scenario(dir, "small.yaml", kSmall).string();
  const auto r = run_sitesim("run " + sc + " --replications 10000000 -o " + (dir / "out").string(),
                             dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--replications must be at most 100000 (got 10000000)"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  const auto s = run_sitesim(
      "sweep " + sc + " --set run.horizon=1h,2h --replications 100001 -o " + (dir / "sw").string(),
      dir.string());
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_NE(s.err.find("--replications must be at most 100000 (got 100001)"), std::string::npos)
      << s.err;
}

// The truck crosses the worker's line at (50, 50) at t = 45 s; the worker is there at 45 s too.
std::string crossing(const std::string& horizon) {
  return "sitesim: 1\nsite: {boundary: [[0,0],[100,0],[100,100],[0,100]]}\nequipment:\n"
         "  - {id: truck, radius: 2, speed: 1, route: [[50,95],[50,5]]}\nworkers:\n"
         "  - {id: w, radius: 0.5, speed: 1, trips: [{path: [[5,50],[95,50]], depart: 0}]}\nrun: "
         "{horizon: " +
         horizon + "}\n";
}

TEST(PastHorizon, ATripEndingAfterTheHorizonIsFlaggedNotCountedSafe) {
  const auto dir = scratch_dir("past");
  const auto r = run_sitesim("run " + write_scenario(dir, "cut.yaml", crossing("20")).string() +
                                 " -o " + (dir / "cut").string(),
                             dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: 1 trip(s) end after the run's horizon (20 s)"), std::string::npos)
      << r.err;
  const auto trips = rows_of(read_file(dir / "cut" / "trips.csv"));
  ASSERT_EQ(trips.size(), 2u);
  EXPECT_NE(trips[1].find(",past_horizon,"), std::string::npos) << trips[1];
  EXPECT_NE(read_file(dir / "cut" / "summary.json").find("\"past_horizon\": 1.0"),
            std::string::npos);
}

TEST(PastHorizon, AHorizonCoveringTheTripFindsTheCrossingAndNoFlag) {
  // The same trip with the horizon past its end: the conflict the cut run could not see.
  const auto dir = scratch_dir("covered");
  const auto r = run_sitesim("run " + write_scenario(dir, "full.yaml", crossing("200")).string() +
                                 " --quiet -o " + (dir / "full").string(),
                             dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto trips = rows_of(read_file(dir / "full" / "trips.csv"));
  ASSERT_EQ(trips.size(), 2u);
  EXPECT_EQ(trips[1].find("past_horizon"), std::string::npos) << trips[1];
  const auto conflicts = rows_of(read_file(dir / "full" / "conflicts.csv"));
  ASSERT_EQ(conflicts.size(), 2u);
  EXPECT_NE(conflicts[1].find(",truck,naive,"), std::string::npos) << conflicts[1];
  EXPECT_NE(read_file(dir / "full" / "summary.json").find("\"past_horizon\": 0.0"),
            std::string::npos);
}

}  // namespace
}  // namespace sitesim::test
