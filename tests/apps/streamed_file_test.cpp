// StreamedFile (apps/sitesim/output/streamed_file.h), linked in: it writes through
// the same core as every output file (atomic_file.h), so it gets the same
// unpredictable temporary name, permission rule and error messages.
#include "streamed_file.h"

#include "output_set.h"

#include "cli_helpers.h"

#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

namespace sitesim::cli {
namespace {

namespace fs = std::filesystem;
using test::read_file;
using test::scratch_dir;

TEST(StreamedFile, PlantedSymlinkAtTheOldPredictableTempNameIsNotInTheWay) {
  const auto dir = scratch_dir("streamed-planted");
  std::ofstream(dir / "victim.txt") << "keep";
  fs::create_symlink("victim.txt", dir / ("trips.csv.tmp." + std::to_string(::getpid())));
  StreamedFile f((dir / "trips.csv").string(), "h\n");
  f.write("row\n");
  f.commit();
  EXPECT_EQ(read_file(dir / "trips.csv"), "h\nrow\n");
  EXPECT_EQ(read_file(dir / "victim.txt"), "keep");
}

TEST(StreamedFile, ReplacedFileKeepsItsPermissions) {
  const auto dir = scratch_dir("streamed-mode");
  std::ofstream(dir / "trips.csv") << "old";
  fs::permissions(dir / "trips.csv", fs::perms(0640));
  StreamedFile f((dir / "trips.csv").string(), "h\n");
  f.commit();
  struct stat st {};
  ASSERT_EQ(::stat((dir / "trips.csv").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);  // not a fixed 0644
  EXPECT_EQ(read_file(dir / "trips.csv"), "h\n");
}

TEST(StreamedFile, AbandonedFileLeavesNothingBeside) {
  const auto dir = scratch_dir("streamed-abandoned");
  { StreamedFile f((dir / "trips.csv").string(), "h\n"); }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(StreamedFile, ErrorsNameTheUsersPathNotTheStagingTempFile) {
  const auto root = scratch_dir("streamed-errors");
  OutputSet set((root / "out").string(), {"trips.csv"});
  fs::create_directories(fs::path(set.staging()) / "trips.csv");  // a directory where the file goes
  try {
    StreamedFile f(set.staging() + "/trips.csv", "h\n");
    f.commit();
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_EQ(
        what.rfind("cannot write " + (root / "out" / "trips.csv").string() + ": it is a directory",
                   0),
        0u)
        << what;
    EXPECT_EQ(what.find(".tmp"), std::string::npos) << what;
  }
}

TEST(StreamedFile, FullDeviceSaysNoSpaceLeft) {
  if (!fs::is_character_file("/dev/full")) GTEST_SKIP() << "no /dev/full";
  StreamedFile f("/dev/full", "h\n");
  try {
    f.commit();
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write /dev/full: No space left on device");
  }
}

}  // namespace
}  // namespace sitesim::cli
