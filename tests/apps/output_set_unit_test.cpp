// OutputSet itself (apps/sitesim/output/output_set.h), linked in: both swap paths,
// an abandoned set, carried entries, the lock inside one process.
#include "output_set.h"

#include "cli_helpers.h"

#include <gtest/gtest.h>

namespace sitesim::cli {
namespace {

namespace fs = std::filesystem;
using test::read_file;
using test::scratch_dir;

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

void old_set(const fs::path& dir) {
  fs::create_directories(dir);
  std::ofstream(dir / "a.csv") << "old a";
  std::ofstream(dir / "b.csv") << "old b";
}

class OutputSetSwap : public ::testing::TestWithParam<OutputSet::Swap> {};

TEST_P(OutputSetSwap, CommitReplacesTheOldSetAndLeavesNothingBeside) {
  const auto root = scratch_dir("swap");
  old_set(root / "out");
  {
    OutputSet set((root / "out").string(), {"a.csv", "b.csv"});
    set.write("a.csv", "new a");                            // b.csv is not part of the new set
    EXPECT_EQ(read_file(root / "out" / "a.csv"), "old a");  // readers still see the old set
    set.commit(GetParam());
  }
  EXPECT_EQ(names_in(root / "out"), std::vector<std::string>{"a.csv"});
  EXPECT_EQ(read_file(root / "out" / "a.csv"), "new a");
  EXPECT_EQ(names_in(root), (std::vector<std::string>{".out.sitesim-lock", "out"}));
}

TEST_P(OutputSetSwap, EntryAddedToDirDuringTheRunIsNotDeletedByTheSwap) {
  const auto root = scratch_dir("added");
  old_set(root / "out");
  OutputSet set((root / "out").string(), {"a.csv", "b.csv"});
  set.write("a.csv", "new a");
  std::ofstream(root / "out" / "notes.txt") << "mine";  // the user, during a long run
  try {
    set.commit(GetParam());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("it holds 'notes.txt' (added during the run"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(read_file(root / "out" / "notes.txt"), "mine");
  EXPECT_EQ(read_file(root / "out" / "a.csv"), "old a");
}

TEST_P(OutputSetSwap, CommitIntoAMissingDirCreatesIt) {
  const auto root = scratch_dir("fresh");
  {
    OutputSet set((root / "sub" / "out").string(), {"a.csv"});
    set.write("a.csv", "x");
    set.commit(GetParam());
  }
  EXPECT_EQ(read_file(root / "sub" / "out" / "a.csv"), "x");
  EXPECT_EQ(names_in(root / "sub"), (std::vector<std::string>{".out.sitesim-lock", "out"}));
}

INSTANTIATE_TEST_SUITE_P(BothPaths, OutputSetSwap,
                         ::testing::Values(OutputSet::Swap::exchange, OutputSet::Swap::renames));

TEST(OutputSetUnit, AbandonedSetLeavesTheOldSetAndNoStaging) {
  const auto root = scratch_dir("abandoned");
  old_set(root / "out");
  {
    OutputSet set((root / "out").string(), {"a.csv", "b.csv"});
    set.write("a.csv", "half");
    // an exception (disk full, a bad record) ends the command here
  }
  EXPECT_EQ(read_file(root / "out" / "a.csv"), "old a");
  EXPECT_EQ(names_in(root), (std::vector<std::string>{".out.sitesim-lock", "out"}));
}

TEST(OutputSetUnit, WriteErrorsNameTheUsersPathNotTheStagingDir) {
  const auto root = scratch_dir("errors");
  OutputSet set((root / "out").string(), {"a.csv"});
  fs::create_directories(fs::path(set.staging()) / "a.csv");  // a directory where the file goes
  try {
    set.write("a.csv", "x");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(
                  "cannot write " + (root / "out" / "a.csv").string() + ": it is a directory", 0),
              0u)
        << e.what();
    EXPECT_EQ(std::string(e.what()).find(".tmp-"), std::string::npos) << e.what();
  }
}

TEST(OutputSetUnit, CarriedEntriesSurviveTheSwap) {
  const auto root = scratch_dir("carried");
  fs::create_directories(root / "out" / "runs");
  std::ofstream(root / "out" / "runs" / "run-000000.json") << "{}";
  {
    OutputSet set((root / "out").string(), {"sweep.csv"}, {"runs"});
    set.write("sweep.csv", "x");
    set.commit();
  }
  EXPECT_EQ(names_in(root / "out"), (std::vector<std::string>{"runs", "sweep.csv"}));
  EXPECT_EQ(read_file(root / "out" / "runs" / "run-000000.json"), "{}");
}

TEST(OutputSetUnit, SecondSetOnTheSameDirIsRefusedWhileTheFirstIsOpen) {
  const auto root = scratch_dir("twice");
  OutputSet first((root / "out").string(), {"a.csv"});
  EXPECT_THROW(OutputSet((root / "out").string(), {"a.csv"}),
               std::runtime_error);  // flock is per open file
}

}  // namespace
}  // namespace sitesim::cli
