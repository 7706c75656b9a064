// `sitesim merge`: shards run in separate processes combine into the very
// bytes of the single-machine sweep; shards that do not belong together are refused.
#include "cli_helpers.h"
#include "sweep_record.h"

#include <nlohmann/json.hpp>

#include <sys/stat.h>

#include <functional>

#include <gtest/gtest.h>

namespace sitesim::test {
namespace {

const std::string kScenario = source_path("scenarios/suites/regression/fleet_finite_source.yaml");
const std::string kSweep =
    " --set fleets.trucks.count=1..2 --set resources.loader.capacity=1,2 --replications 2 -q";

void run_shards(const std::filesystem::path& dir, const std::string& scenario,
                const std::string& sweep, int n) {
  for (int k = 1; k <= n; ++k) {
    const auto r =
        run_sitesim("sweep " + scenario + sweep + " --shard " + std::to_string(k) + "/" +
                        std::to_string(n) + " -o " + (dir / ("shard" + std::to_string(k))).string(),
                    dir.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
}

TEST(Merge, ThreeShardsGiveTheUnshardedSweepByteForByte) {
  const auto dir = scratch_dir("merge_bytes");
  ASSERT_EQ(
      run_sitesim("sweep " + kScenario + kSweep + " -o " + (dir / "whole").string(), dir.string())
          .exit_code,
      0);
  run_shards(dir, kScenario, kSweep, 3);
  const auto r =
      run_sitesim("merge " + (dir / "shard1").string() + " " + (dir / "shard2").string() + " " +
                      (dir / "shard3").string() + " -o " + (dir / "merged").string(),
                  dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string whole = read_file(dir / "whole/sweep.csv");
  ASSERT_FALSE(whole.empty());
  EXPECT_EQ(read_file(dir / "merged/sweep.csv"), whole);
  EXPECT_EQ(read_file(dir / "merged/sweep.svg"), read_file(dir / "whole/sweep.svg"));
  EXPECT_EQ(read_file(dir / "merged/report.html"), read_file(dir / "whole/report.html"));
  EXPECT_NE(read_file(dir / "whole/report.html").find("<svg"), std::string::npos);
  // The shards hold disjoint slices: 3 + 3 + 2 of the 8 runs.
  std::size_t files = 0;
  for (int k = 1; k <= 3; ++k)
    for (const auto& e :
         std::filesystem::directory_iterator(dir / ("shard" + std::to_string(k)) / "runs"))
      files += e.is_regular_file();
  EXPECT_EQ(files, 8u);
}

TEST(Merge, MissingShardIsAnErrorListingTheRuns) {
  const auto dir = scratch_dir("merge_missing");
  run_shards(dir, kScenario, kSweep, 3);
  const auto r = run_sitesim("merge " + (dir / "shard1").string() + " " +
                                 (dir / "shard3").string() + " -o " + (dir / "merged").string(),
                             dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("3 of 8 runs are missing (run 1, 4, 7)"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "merged/sweep.csv"));
}

TEST(Merge, ShardsOfDifferentSweepsAreRefused) {
  const auto dir = scratch_dir("merge_sweeps");
  run_shards(dir, kScenario, kSweep, 2);
  const std::string other =
      " --set fleets.trucks.count=1..3 --set resources.loader.capacity=1,2 --replications 2 -q";
  ASSERT_EQ(
      run_sitesim("sweep " + kScenario + other + " --shard 2/2 -o " + (dir / "other").string(),
                  dir.string())
          .exit_code,
      0);
  const auto r = run_sitesim("merge " + (dir / "shard1").string() + " " + (dir / "other").string() +
                                 " -o " + (dir / "merged").string(),
                             dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot merge: the runs belong to different sweeps"), std::string::npos)
      << r.err;
}

TEST(Merge, ShardsOfDifferentScenarioVersionsAreRefused) {
  const auto dir = scratch_dir("merge_versions");
  const auto copy = dir / "scenario.yaml";
  std::filesystem::copy_file(kScenario, copy);
  ASSERT_EQ(
      run_sitesim("sweep " + copy.string() + kSweep + " --shard 1/2 -o " + (dir / "a").string(),
                  dir.string())
          .exit_code,
      0);
  std::ofstream(copy, std::ios::app) << "# edited after shard 1 ran\n";
  ASSERT_EQ(
      run_sitesim("sweep " + copy.string() + kSweep + " --shard 2/2 -o " + (dir / "b").string(),
                  dir.string())
          .exit_code,
      0);
  const auto r = run_sitesim("merge " + (dir / "a").string() + " " + (dir / "b").string() + " -o " +
                                 (dir / "merged").string(),
                             dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("different versions of the scenario file"), std::string::npos) << r.err;
}

TEST(Merge, RunsOfAnotherSitesimVersionAreRefused) {
  const auto dir = scratch_dir("merge_sitesim");
  run_shards(dir, kScenario, kSweep, 2);
  // Pretend shard 2 was run by another release.
  for (const auto& e : std::filesystem::directory_iterator(dir / "shard2/runs")) {
    std::string text = read_file(e.path());
    const auto at = text.find("\"version\": \"");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, std::string("\"version\": \"").size(), "\"version\": \"9.9.9-");
    std::ofstream(e.path(), std::ios::binary | std::ios::trunc) << text;
  }
  const auto r = run_sitesim("merge " + (dir / "shard1").string() + " " +
                                 (dir / "shard2").string() + " -o " + (dir / "merged").string(),
                             dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("different sitesim versions"), std::string::npos) << r.err;
}

// Rewrites the first record of shard 2 through `edit`: an edit of the parsed
// record keeps its checksum valid (a record written so by a tool, not a typo
// in an editor); an edit of the JSON does not.
template <class Edit>
std::filesystem::path edit_first_record(const std::filesystem::path& dir, Edit edit) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir / "shard2/runs"))
    files.push_back(e.path());
  std::sort(files.begin(), files.end());
  const auto file = files.front();
  nlohmann::json j = nlohmann::json::parse(read_file(file));
  if constexpr (std::is_invocable_v<Edit, cli::RunRecord&>) {
    cli::RunRecord r = cli::record_from_json(j, file.string());
    edit(r);
    j = nlohmann::json::parse(cli::to_json(r).dump());
  } else {
    edit(j);
  }
  std::ofstream(file, std::ios::binary | std::ios::trunc) << j.dump(1);
  return file;
}

CommandResult merge_two(const std::filesystem::path& dir) {
  return run_sitesim("merge " + (dir / "shard1").string() + " " + (dir / "shard2").string() +
                         " -o " + (dir / "merged").string(),
                     dir.string());
}

TEST(Merge, RecordWithAMetricMissingIsRefused) {
  const auto dir = scratch_dir("merge_metric_missing");
  run_shards(dir, kScenario, kSweep, 2);
  const auto file = edit_first_record(dir, [](cli::RunRecord& r) { r.metrics.erase("makespan"); });
  const auto r = merge_two(dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(file.string() + " does not report the metrics of"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("(missing 'makespan')"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "merged/sweep.csv"));
}

TEST(Merge, RecordWithAMetricAddedIsRefused) {
  const auto dir = scratch_dir("merge_metric_added");
  run_shards(dir, kScenario, kSweep, 2);
  edit_first_record(dir, [](cli::RunRecord& r) { r.metrics["conflicts.invented"] = 3; });
  const auto r = merge_two(dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("(extra 'conflicts.invented')"), std::string::npos) << r.err;
}

// Records rewritten by a tool (checksum valid) that still do not fit the sweep.
TEST(Merge, ResignedRecordsThatDoNotFitTheSweepAreRefused) {
  struct Case {
    std::function<void(cli::RunRecord&)> edit;
    std::string message;
  };
  const std::vector<Case> cases{
      {[](cli::RunRecord& r) {
         r.index = 0;
         r.variant = 0;
         r.replication = 0;
       },
       "run 0 has different results in"},
      {[](cli::RunRecord& r) { r.index = 99; },
       "run 99 does not fit its sweep (8 runs, 2 replications)"},
      {[](cli::RunRecord& r) { r.values.assign(r.values.size(), "7"); },
       "names swept values that are not those of its variant"},
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const auto dir = scratch_dir("merge_resigned_" + std::to_string(k));
    run_shards(dir, kScenario, kSweep, 2);
    edit_first_record(dir, cases[k].edit);
    const auto r = merge_two(dir);
    EXPECT_EQ(r.exit_code, 2) << k;
    EXPECT_NE(r.err.find(cases[k].message), std::string::npos) << k << ": " << r.err;
  }
}

TEST(Merge, HandEditedNumberIsCaughtByTheChecksum) {
  const auto dir = scratch_dir("merge_edited_number");
  run_shards(dir, kScenario, kSweep, 2);
  const auto file = edit_first_record(dir, [](nlohmann::json& j) {
    j["metrics"]["makespan"] = j["metrics"]["makespan"].get<double>() * 0.5;
  });
  const auto r = merge_two(dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(file.string() + ": the record's figures do not match its checksum"),
            std::string::npos)
      << r.err;
}

TEST(Merge, NumberNoDoubleHoldsNamesTheFileNotTheJsonLibrary) {
  const auto dir = scratch_dir("merge_1e400");
  run_shards(dir, kScenario, kSweep, 2);
  const auto file = edit_first_record(dir, [](nlohmann::json&) {});
  std::string text = read_file(file);
  const auto at = text.find("\"makespan\": ");
  ASSERT_NE(at, std::string::npos);
  const auto end = text.find_first_of(",\n}", at + 12);
  text.replace(at, end - at, "\"makespan\": 1e400");
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
  const auto r = merge_two(dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(file.string() + ": not a valid run record (number overflow"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("json.exception"), std::string::npos) << r.err;
}

// A FIFO among the records must neither hang merge nor be skipped as if the run were missing.
TEST(Merge, FifoOrDanglingLinkNamedLikeARecordIsReported) {
  const auto dir = scratch_dir("merge_fifo");
  run_shards(dir, kScenario, kSweep, 2);
  const auto fifo = dir / "shard2/runs/run-000100.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  auto r = merge_two(dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(
      r.err.find(fifo.string() + ": a run record must be a regular file, not a FIFO (named pipe)"),
      std::string::npos)
      << r.err;
  std::filesystem::remove(fifo);
  std::filesystem::create_symlink(dir / "nowhere.json", fifo);
  r = merge_two(dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("must be a regular file, not a dangling symbolic link"), std::string::npos)
      << r.err;
}

TEST(Merge, DirectoryWithoutRunsIsAnError) {
  const auto dir = scratch_dir("merge_empty");
  std::filesystem::create_directories(dir / "nothing");
  const auto r = run_sitesim(
      "merge " + (dir / "nothing").string() + " -o " + (dir / "merged").string(), dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no run files (run-*.json) found"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sitesim::test
