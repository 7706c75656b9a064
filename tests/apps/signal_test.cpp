// SIGTERM at random points of `sitesim run` into a directory that holds a
// complete previous output set: afterwards the directory holds the complete
// old set or the complete new set (file list and bytes against reference
// runs), never a mix, and nothing is left beside it that blocks the next run.
#include "cli_helpers.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <random>
#include <thread>

namespace sitesim::test {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// earthmoving.yaml with a worker trip every minute for 5 h: 300 trips, so
// that writing report.html (their (s, t) diagrams) takes a good part of the run.
std::string heavy_scenario(const fs::path& dir) {
  std::string text = read_file(source_path("scenarios/earthmoving.yaml"));
  const std::string from = "every: 10min, start: 0, until: 4h";
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos);
  if (at != std::string::npos) text.replace(at, from.size(), "every: 1min, start: 0, until: 5h");
  std::ofstream(dir / "heavy.yaml") << text;
  return (dir / "heavy.yaml").string();
}

std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    out[fs::relative(e.path(), dir).string()] =
        e.is_regular_file() ? read_file(e.path()) : "(not a file)";
  return out;
}

pid_t spawn_run(const std::string& scenario, const fs::path& out, const std::string& seed) {
  const std::string bin = sitesim_binary(), dir = out.string();
  std::vector<std::string> args{bin,      "run", scenario,         "-o", dir,
                                "--seed", seed,  "--replications", "2",  "--quiet"};
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(bin.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

TEST(SignalDuringRun, SigtermLeavesTheOldOrTheNewCompleteSet) {
  const auto dir = scratch_dir("sigterm"), inputs = scratch_dir("sigterm-input");
  const std::string scenario = heavy_scenario(inputs);
  ASSERT_EQ(wait_for(spawn_run(scenario, dir / "old", "1")), 0);
  const auto t0 = Clock::now();
  ASSERT_EQ(wait_for(spawn_run(scenario, dir / "new", "2")), 0);
  const double run_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  const auto old_set = contents(dir / "old"), new_set = contents(dir / "new");
  ASSERT_NE(old_set, new_set);
  ASSERT_TRUE(old_set.count("report.html") && old_set.count("trips.csv"));

  std::mt19937 rng(20261216);
  std::uniform_real_distribution<double> fraction(
      0.3, 1.3);  // mostly the output phase, and past the end
  int saw_old = 0, saw_new = 0;
  const int trials = 16;
  for (int trial = 0; trial < trials; ++trial) {
    const fs::path out = dir / "out";
    fs::remove_all(out);
    fs::copy(dir / "old", out, fs::copy_options::recursive);
    const double delay = trial == 0            ? 0.0
                         : trial == trials - 1 ? 3.0 * run_seconds + 0.3
                                               : fraction(rng) * run_seconds;
    const pid_t pid = spawn_run(scenario, out, "2");
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    ::kill(pid, SIGTERM);
    const int status = wait_for(pid);
    EXPECT_TRUE((WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) ||
                (WIFEXITED(status) && WEXITSTATUS(status) == 0))
        << "trial " << trial << " status " << status;
    const auto now = contents(out);
    const bool is_old = now == old_set, is_new = now == new_set;
    EXPECT_TRUE(is_old || is_new) << "trial " << trial << " (SIGTERM after " << delay
                                  << " s): a mixed set";
    saw_old += is_old;
    saw_new += is_new;
    std::vector<std::string> beside;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().filename() != ".out.sitesim-lock")
        beside.push_back(e.path().filename().string());  // killed before locking: none
    std::sort(beside.begin(), beside.end());
    EXPECT_EQ(beside, (std::vector<std::string>{".new.sitesim-lock", ".old.sitesim-lock", "new",
                                                "old", "out"}))
        << "trial " << trial << ": leftovers (the lock files stay)";
  }
  EXPECT_GE(saw_old, 1);
  EXPECT_GE(saw_new, 1);
  std::cout << "SIGTERM trials: " << saw_old << " old set, " << saw_new << " new set (run "
            << run_seconds << " s)\n";
  EXPECT_EQ(wait_for(spawn_run(scenario, dir / "out", "2")), 0);  // nothing blocks the next run
  EXPECT_EQ(contents(dir / "out"), new_set);
}

}  // namespace
}  // namespace sitesim::test
