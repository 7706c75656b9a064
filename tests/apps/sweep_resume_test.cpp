// Faults in a sharded sweep: a shard killed mid-run leaves only complete
// records, `merge` refuses naming the missing runs, and `sweep --resume` runs
// only those and gives the uninterrupted sweep's bytes. Also `sweep --slurm`'s
// script, driven by a stand-in sbatch (the real Slurm: tests/cluster).
#include "cli_helpers.h"
#include "sweep_record.h"

#include <nlohmann/json.hpp>

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <thread>

#include <gtest/gtest.h>

namespace sitesim::test {
namespace {

namespace fs = std::filesystem;
const std::string kScenario = source_path("scenarios/earthmoving.yaml");
const std::string kSweep = " --set fleets.trucks.count=1..4 --replications 10 -q";
constexpr std::size_t kRuns = 40;

// Run index -> inode of every complete record file in DIR/runs.
std::map<std::size_t, ino_t> records(const fs::path& dir) {
  std::map<std::size_t, ino_t> out;
  if (!fs::is_directory(dir / "runs")) return out;
  for (const auto& e : fs::directory_iterator(dir / "runs")) {
    const std::string name = e.path().filename().string();
    if (name.rfind("run-", 0) != 0 || e.path().extension() != ".json") continue;
    struct stat st {};
    ::stat(e.path().c_str(), &st);
    out[std::stoul(name.substr(4, 6))] = st.st_ino;
  }
  return out;
}

// Starts `sitesim sweep ... --shard 1/1 -o DIR`, SIGKILLs it once its first
// record is on disk, and returns the records it left.
std::map<std::size_t, ino_t> kill_after_first_record(const fs::path& dir) {
  const std::string cmd = "exec " + sitesim_binary() + " sweep " + kScenario + kSweep +
                          " --shard 1/1 -o " + dir.string() + " >/dev/null 2>&1";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  for (int i = 0; i < 5000 && records(dir).empty(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status)) << "the shard ended before it was killed";
  return records(dir);
}

std::string missing_message(const std::map<std::size_t, ino_t>& have) {
  std::string list;
  std::size_t n = 0;
  for (std::size_t i = 0; i < kRuns; ++i)
    if (!have.count(i) && n++ < 10) list += (list.empty() ? "" : ", ") + std::to_string(i);
  return std::to_string(n) + " of " + std::to_string(kRuns) + " runs are missing (run " + list;
}

TEST(SweepResume, KilledShardIsRefusedByMergeThenResumedToTheSameBytes) {
  const auto dir = scratch_dir("sweep_kill");
  ASSERT_EQ(run_sitesim("sweep " + kScenario + kSweep + " --jobs 2 -o " + (dir / "whole").string(),
                        dir.string())
                .exit_code,
            0);
  const auto left = kill_after_first_record(dir / "shard");
  ASSERT_GT(left.size(), 0u);
  ASSERT_LT(left.size(), kRuns) << "the shard finished before it was killed";
  for (const auto& [i, ino] : left) {  // every file left is a complete record
    const auto file = dir / "shard" / cli::run_file_name(i);
    EXPECT_NO_THROW(cli::record_from_json(nlohmann::json::parse(read_file(file)), file.string()))
        << file;
  }
  auto r = run_sitesim("merge " + (dir / "shard").string() + " -o " + (dir / "early").string(),
                       dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(missing_message(left)), std::string::npos) << missing_message(left) << "\n"
                                                                  << r.err;
  r = run_sitesim("sweep " + kScenario +
                      " --set fleets.trucks.count=1..4 --replications 10 --shard 1/1 --resume -o " +
                      (dir / "shard").string(),
                  dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("resume: " + std::to_string(left.size()) +
                       " of 40 runs of shard 1/1 have a complete record"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("; running " + std::to_string(kRuns - left.size()) + "\n"),
            std::string::npos)
      << r.out;
  const auto after = records(dir / "shard");
  EXPECT_EQ(after.size(), kRuns);
  for (const auto& [i, ino] : left) EXPECT_EQ(after.at(i), ino) << "run " << i << " was run again";
  r = run_sitesim("merge " + (dir / "shard").string() + " -o " + (dir / "merged").string(),
                  dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(dir / "merged/sweep.csv"), read_file(dir / "whole/sweep.csv"));
  EXPECT_EQ(read_file(dir / "merged/sweep.svg"), read_file(dir / "whole/sweep.svg"));
}

TEST(SweepResume, UnshardedResumeKeepsTheRecordsOfAShardAndRunsTheRest) {
  const auto dir = scratch_dir("sweep_resume_whole");
  ASSERT_EQ(run_sitesim("sweep " + kScenario + kSweep + " --jobs 2 -o " + (dir / "whole").string(),
                        dir.string())
                .exit_code,
            0);
  ASSERT_EQ(run_sitesim("sweep " + kScenario + kSweep + " --shard 2/2 -o " + (dir / "d").string(),
                        dir.string())
                .exit_code,
            0);
  const auto r = run_sitesim("sweep " + kScenario +
                                 " --set fleets.trucks.count=1..4 --replications 10 --resume -o " +
                                 (dir / "d").string(),
                             dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("resume: 20 of 40 runs of the sweep have a complete record"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(read_file(dir / "d/sweep.csv"), read_file(dir / "whole/sweep.csv"));
  EXPECT_EQ(records(dir / "d").size(), kRuns);
}

TEST(SweepResume, DamagedRecordIsNamedAndRunAgain) {
  const auto dir = scratch_dir("sweep_resume_damaged");
  ASSERT_EQ(run_sitesim("sweep " + kScenario + kSweep + " --jobs 2 -o " + (dir / "whole").string(),
                        dir.string())
                .exit_code,
            0);
  ASSERT_EQ(run_sitesim("sweep " + kScenario + kSweep + " --shard 1/1 -o " + (dir / "d").string(),
                        dir.string())
                .exit_code,
            0);
  const auto file = dir / "d" / cli::run_file_name(7);
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      << "{\"format\": \"sitesim-sweep-run/2\", \"fing";
  auto r = run_sitesim(
      "sweep " + kScenario + kSweep + " --shard 1/1 --resume -o " + (dir / "d").string(),
      dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find(file.string() + ": not a valid run record"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("running run 7 again"), std::string::npos) << r.err;
  r = run_sitesim("merge " + (dir / "d").string() + " -o " + (dir / "m").string(), dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(dir / "m/sweep.csv"), read_file(dir / "whole/sweep.csv"));
}

TEST(SweepResume, DirectoryOfAnotherSweepIsRefused) {
  const auto dir = scratch_dir("sweep_resume_other");
  ASSERT_EQ(run_sitesim("sweep " + kScenario + kSweep + " --shard 3/4 -o " + (dir / "d").string(),
                        dir.string())
                .exit_code,
            0);
  const auto r = run_sitesim("sweep " + kScenario +
                                 " --set fleets.trucks.count=1..4 --replications 9 -q --shard 3/4"
                                 " --resume -o " +
                                 (dir / "d").string(),
                             dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot resume into " + (dir / "d").string() +
                       ": the runs belong to different sweeps: --replications 10 vs 9"),
            std::string::npos)
      << r.err;
}

// The --slurm script run with a stand-in `sbatch` that saves each job script
// and prints a job id; running the saved task scripts (every K) and then the
// merge script must give the single-machine sweep.
TEST(SweepSlurm, ScriptSubmitsOneShardPerTaskAndTheMergeAsADependentJob) {
  const auto dir = scratch_dir("sweep_slurm");
  const auto out = dir / "it's out";  // a quote in a path must survive the script's quoting
  const std::string sweep = " --set fleets.trucks.count=1,3 --replications 2";
  ASSERT_EQ(
      run_sitesim("sweep " + kScenario + sweep + " -q -o " + (dir / "whole").string(), dir.string())
          .exit_code,
      0);
  auto r = run_sitesim("sweep " + kScenario + sweep + " --slurm -o \"" + out.string() + "\"",
                       dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string script = r.out;
  EXPECT_NE(script.find("--array=1-4 "), std::string::npos) << script;  // 4 runs: one per task
  EXPECT_NE(script.find("--shard \"${SLURM_ARRAY_TASK_ID}/4\""), std::string::npos) << script;
  EXPECT_NE(script.find("--dependency=afterok:\"${array%%;*}\" --kill-on-invalid-dep=yes"),
            std::string::npos);
  EXPECT_NE(script.find(" --resume "), std::string::npos);
  std::ofstream(dir / "submit.sh") << script;
  fs::create_directories(dir / "bin");
  const std::string jobs = (dir / "jobs").string();
  std::ofstream(dir / "bin/sbatch")
      << "#!/bin/bash\nn=$(ls " << jobs << " | grep -c '^job')\ncat > " << jobs
      << "/job$n.sh\necho \"$*\" > " << jobs << "/args$n\necho \"$((100 + n));cluster\"\n";
  fs::permissions(dir / "bin/sbatch", fs::perms::owner_all);
  fs::create_directories(dir / "jobs");
  const std::string env = "cd " + dir.string() + " && PATH=" + (dir / "bin").string() + ":$PATH ";
  ASSERT_EQ(std::system((env + "bash submit.sh > submitted.txt").c_str()), 0);
  EXPECT_NE(
      read_file(dir / "submitted.txt").find("submitted array job 100 (4 tasks) and merge job 101"),
      std::string::npos)
      << read_file(dir / "submitted.txt");
  EXPECT_NE(read_file(dir / "jobs/args1").find("--dependency=afterok:100 "), std::string::npos);
  for (int k = 1; k <= 4; ++k)
    ASSERT_EQ(
        std::system(
            (env + "SLURM_ARRAY_TASK_ID=" + std::to_string(k) + " bash jobs/job0.sh").c_str()),
        0)
        << k;
  ASSERT_EQ(std::system((env + "bash jobs/job1.sh").c_str()), 0);
  EXPECT_EQ(read_file(out / "sweep.csv"), read_file(dir / "whole/sweep.csv"));
  EXPECT_TRUE(fs::is_directory(dir / "it's out.logs"));
  r = run_sitesim("sweep " + kScenario + sweep + " --slurm --tasks 3 -o " + (dir / "o").string(),
                  dir.string());
  EXPECT_NE(r.out.find("--array=1-3 "), std::string::npos) << r.out;
}

// A line break in a path could end the script's here-document early and let
// the rest of the path run as commands: refused.
TEST(SweepSlurm, PathWithALineBreakIsRefused) {
  const auto dir = scratch_dir("sweep_slurm_newline");
  const auto r = run_sitesim("sweep " + kScenario + " --set fleets.trucks.count=1,2 --slurm -o \"" +
                                 dir.string() + "/a$(printf '\\nSITESIM_SHARD_TASK\\nb')\"",
                             dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--slurm: the output directory holds a line break"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.out.find("sbatch"), std::string::npos) << r.out;
}

struct BadCombination {
  std::string args;
  std::string message;
};

class SweepResumeSlurmUsage : public ::testing::TestWithParam<BadCombination> {};

TEST_P(SweepResumeSlurmUsage, IsRefusedWithExitTwo) {
  const auto dir = scratch_dir("sweep_usage");
  const auto r = run_sitesim("sweep " + kScenario + " --set fleets.trucks.count=1,2 " +
                                 GetParam().args + " -o " + (dir / "o").string(),
                             dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(GetParam().message), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "o"));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SweepResumeSlurmUsage,
    ::testing::Values(
        BadCombination{"--tasks 2", "--tasks goes with --slurm"},
        BadCombination{"--slurm --shard 1/2", "--slurm writes the script for every shard"},
        BadCombination{"--slurm --list-runs", "--slurm and --list-runs cannot be combined"},
        BadCombination{"--resume --list-runs", "--resume runs the missing runs"},
        BadCombination{"--slurm --tasks 0", "--tasks"},
        BadCombination{"--replications 2 --slurm --tasks 5",
                       "--tasks 5 is more than the sweep's 4 runs"}));

}  // namespace
}  // namespace sitesim::test
