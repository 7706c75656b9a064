// The output set of `run` (and of sweep/merge) replaces -o DIR as a whole,
// under a lock beside DIR (docs/cli.md "Output files").
#include "cli_helpers.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <map>

namespace sitesim::test {
namespace {

namespace fs = std::filesystem;

const std::string kScenario =
    source_path("scenarios/suites/regression/crossing_right_angle_exact.yaml");

// name -> content of every file under `dir`.
std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = read_file(e.path());
  return out;
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

CommandResult run_into(const fs::path& out, const fs::path& scratch,
                       const std::string& extra = "") {
  return run_sitesim("run " + kScenario + " -o " + out.string() + " --quiet" + extra,
                     scratch.string());
}

TEST(OutputSet, SecondRunReplacesTheWholeSet) {
  const auto dir = scratch_dir("replace");
  ASSERT_EQ(run_into(dir / "ref", dir).exit_code, 0);
  ASSERT_EQ(run_into(dir / "out", dir, " --trace --seed 5").exit_code, 0);
  ASSERT_TRUE(fs::exists(dir / "out" / "events.csv"));
  ASSERT_EQ(run_into(dir / "out", dir).exit_code, 0);
  EXPECT_EQ(contents(dir / "out"),
            contents(dir / "ref"));  // no events.csv left from the traced run
  // The lock files stay (removing a flock file races with its next opener).
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{".out.sitesim-lock", ".ref.sitesim-lock",
                                                     "out", "ref", "stderr.txt", "stdout.txt"}));
}

TEST(OutputSet, ForeignEntryInDirIsRefusedBeforeTheRun) {
  const auto dir = scratch_dir("foreign");
  fs::create_directories(dir / "out");
  std::ofstream(dir / "out" / "notes.txt") << "mine";
  const auto r = run_into(dir / "out", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("it holds 'notes.txt', which this command does not write"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(names_in(dir / "out"), std::vector<std::string>{"notes.txt"});
}

TEST(OutputSet, ConcurrentRunIntoSameDirIsRefused) {
  const auto dir = scratch_dir("concurrent");
  const std::string lock = (dir / ".out.sitesim-lock").string();
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);  // as a running sitesim holds it
  const auto r = run_into(dir / "out", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find((dir / "out").string() + " is being written by another sitesim process"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  ::close(fd);  // the holder ends
  EXPECT_EQ(run_into(dir / "out", dir).exit_code, 0);
}

TEST(OutputSet, StaleLockAndStagingLeftoversOfAKilledRunDoNotBlock) {
  const auto dir = scratch_dir("stale");
  std::ofstream(dir / ".out.sitesim-lock")
      << "";  // a lock file nobody holds (its process was killed)
  fs::create_directories(dir / "out.tmp-AbC123");
  std::ofstream(dir / "out.tmp-AbC123" / "summary.json") << "{";
  std::ofstream(dir / "out.tmp-AbC123" / ".sitesim-staging") << "";  // sitesim's marker
  fs::create_directories(dir / "out.old-XyZ789");
  std::ofstream(dir / "out.old-XyZ789" / ".sitesim-staging") << "";
  const auto r = run_into(dir / "out", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(names_in(dir),
            (std::vector<std::string>{".out.sitesim-lock", "out", "stderr.txt", "stdout.txt"}));
}

TEST(OutputSet, UsersDirectoryNamedLikeALeftoverIsNotDeleted) {
  const auto dir = scratch_dir("old-backup");
  fs::create_directories(dir / "out.old-backup");  // DIR.old-XXXXXX by its name, but the user's
  std::ofstream(dir / "out.old-backup" / "precious.txt") << "keep";
  fs::create_directories(dir / "out.tmp-Ab12Cd");
  const auto r = run_into(dir / "out", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(dir / "out.old-backup" / "precious.txt"), "keep");
  EXPECT_TRUE(fs::is_directory(dir / "out.tmp-Ab12Cd"));
  EXPECT_FALSE(
      fs::exists(dir / "out" / ".sitesim-staging"));  // the marker does not stay in the set
}

TEST(OutputSet, OutputDirThatIsAFileLeavesNoLockFileBesideIt) {
  const auto dir = scratch_dir("dir-is-file");
  std::ofstream(dir / "scenario.yaml") << "x";
  const auto r = run_into(dir / "scenario.yaml", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("it exists and is not a directory"), std::string::npos) << r.err;
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"scenario.yaml", "stderr.txt", "stdout.txt"}));
}

TEST(OutputSet, UsersOwnLockNamedFileSurvivesTheRun) {
  const auto dir = scratch_dir("user-lock");
  std::ofstream(dir / "out.lock") << "mine";
  ASSERT_EQ(run_into(dir / "out", dir).exit_code, 0);
  EXPECT_EQ(read_file(dir / "out.lock"), "mine");
}

TEST(OutputSet, UnwritableParentOfDirSaysPermissionDeniedAndWhy) {
  const auto dir = scratch_dir("ro-parent");
  fs::create_directories(dir / "ro" / "out");
  fs::permissions(dir / "ro", fs::perms(0555));
  fs::permissions(dir / "ro" / "out", fs::perms(0777));
  fs::permissions(dir, fs::perms(0777));
  // As root permissions do not bind: run as nobody (setpriv).
  const std::string as =
      ::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : "";
  if (!as.empty() && std::system((as + "true").c_str()) != 0)
    GTEST_SKIP() << "setpriv cannot drop to nobody here";
  const std::string out = (dir / "ro" / "out").string(), err = (dir / "err.txt").string();
  const int status = std::system(
      (as + sitesim_binary() + " run " + kScenario + " -o " + out + " --quiet 2>" + err).c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const std::string text = read_file(err);
  EXPECT_NE(text.find("cannot write " + out + ": cannot create " +
                      (dir / "ro" / ".out.sitesim-lock").string() +
                      ": Permission denied (the lock and the "
                      "staging directory live beside DIR: its parent must be writable)"),
            std::string::npos)
      << text;
  fs::permissions(dir / "ro", fs::perms(0755));  // so that the next run's scratch_dir can remove it
}

TEST(OutputSet, SymlinkedOutputDirStaysALink) {
  const auto dir = scratch_dir("linked");
  fs::create_directories(dir / "real");
  fs::create_symlink("real", dir / "out");
  ASSERT_EQ(run_into(dir / "out", dir).exit_code, 0);
  EXPECT_TRUE(fs::is_symlink(dir / "out"));
  EXPECT_TRUE(fs::exists(dir / "real" / "summary.json"));
}

TEST(OutputSet, MergeIntoAShardDirectoryKeepsItsRuns) {
  const auto dir = scratch_dir("merge-into-shard");
  const std::string sweep = " --set run.seed=1,2 --replications 1 --quiet";
  ASSERT_EQ(run_sitesim("sweep " + kScenario + sweep + " --shard 1/1 -o " + (dir / "s").string(),
                        dir.string())
                .exit_code,
            0);
  const auto runs = contents(dir / "s" / "runs");
  ASSERT_EQ(runs.size(), 2u);
  for (int i = 0; i < 2; ++i) {  // twice: the second replaces the first summary
    const auto r = run_sitesim(
        "merge " + (dir / "s").string() + " -o " + (dir / "s").string() + " --quiet", dir.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_EQ(contents(dir / "s" / "runs"), runs);
  EXPECT_EQ(names_in(dir / "s"), (std::vector<std::string>{"intervals.csv", "report.html", "runs",
                                                           "sweep.csv", "sweep.svg"}));
}

TEST(OutputSet, UnshardedSweepReplacesItsRunsAsPartOfTheSet) {
  const auto dir = scratch_dir("sweep-set");
  const std::string sweep = " --replications 1 --quiet -o " + (dir / "s").string();
  ASSERT_EQ(
      run_sitesim("sweep " + kScenario + " --set run.seed=1,2,3" + sweep, dir.string()).exit_code,
      0);
  ASSERT_EQ(contents(dir / "s" / "runs").size(), 3u);
  ASSERT_EQ(
      run_sitesim("sweep " + kScenario + " --set run.seed=1,2" + sweep, dir.string()).exit_code, 0);
  EXPECT_EQ(contents(dir / "s" / "runs").size(), 2u);  // no stale run-000002.json
}

}  // namespace
}  // namespace sitesim::test
