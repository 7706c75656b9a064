// Output paths (docs/cli.md "Output files"): special files are never
// replaced, empty paths are usage errors, temporary names cannot be planted,
// and write errors give the OS reason for the user's path. Also: `check` on
// special entries, CSV cells and console text with hostile user text.
#include "cli_helpers.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <vector>

#include <gtest/gtest.h>

namespace sitesim::test {
namespace {

namespace fs = std::filesystem;

const std::string kCrossing =
    source_path("scenarios/suites/regression/crossing_right_angle_exact.yaml");

// Runs a shell command line (a time limit guards against a write that blocks).
int shell(const std::string& cmd) {
  const int status = std::system(("timeout 30 sh -c '" + cmd + "'").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct stat stat_of(const std::string& p) {
  struct stat st {};
  EXPECT_EQ(::lstat(p.c_str(), &st), 0) << p;
  return st;
}

// As root the target is a copy of /dev/null made in the scratch directory, so
// that a sitesim with this defect cannot replace the machine's /dev/null.
std::string dev_null_target(const fs::path& dir) {
  if (::geteuid() != 0) return "/dev/null";
  const std::string node = (dir / "null").string();
  EXPECT_EQ(::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 3)), 0);
  return node;
}

TEST(OutputFiles, JsonToDevNullIsNotReplaced) {
  const auto dir = scratch_dir("dev-null");
  const std::string null = dev_null_target(dir);
  const struct stat before = stat_of(null);
  ASSERT_TRUE(S_ISCHR(before.st_mode));
  const auto r =
      run_sitesim("plan " + kCrossing + " --json " + null + " --svg " + (dir / "st.svg").string(),
                  dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const struct stat after = stat_of(null);
  EXPECT_TRUE(S_ISCHR(after.st_mode));
  EXPECT_EQ(after.st_ino, before.st_ino);
  EXPECT_EQ(after.st_rdev, before.st_rdev);
  EXPECT_TRUE(fs::is_regular_file(dir / "st.svg"));
  for (const auto& e : fs::directory_iterator(fs::path(null).parent_path()))
    EXPECT_EQ(e.path().filename().string().find("null.tmp"), std::string::npos) << e.path();
}

TEST(OutputFiles, PlantedSymlinkToACharacterDeviceIsNotWrittenThrough) {
  const auto dir = scratch_dir("link-to-tty");
  const std::string device = dev_null_target(dir);  // stands for a terminal such as /dev/tty1
  fs::create_symlink(device, dir / "out.json");
  const auto r =
      run_sitesim("plan " + kCrossing + " --json " + (dir / "out.json").string(), dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot write " + (dir / "out.json").string() +
                       ": it is a symbolic link to a character device (not followed)"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::is_symlink(dir / "out.json"));
}

TEST(OutputFiles, DevStdoutIntoAPipeIsRefused) {
  const auto dir = scratch_dir("dev-stdout");
  if (!fs::is_symlink("/dev/stdout")) GTEST_SKIP() << "/dev/stdout is not a symbolic link here";
  const std::string err = (dir / "err.txt").string();
  const int rc = shell(sitesim_binary() + " plan " + kCrossing + " --json /dev/stdout 2>" + err +
                       " | cat >/dev/null; exit 0");
  EXPECT_EQ(rc, 0);
  EXPECT_NE(read_file(err).find(
                "cannot write /dev/stdout: it is a symbolic link to an open file descriptor"),
            std::string::npos)
      << read_file(err);
}

TEST(OutputFiles, DevStdoutIntoAFileIsRefusedAndTheLinkStays) {
  const auto dir = scratch_dir("stdout-link");
  fs::create_symlink("/proc/self/fd/1",
                     dir / "stdout");  // as /dev/stdout is: replacing it would replace /dev/stdout
  const std::string err = (dir / "err.txt").string(), out = (dir / "out.txt").string();
  const int rc = shell(sitesim_binary() + " plan " + kCrossing + " --json " +
                       (dir / "stdout").string() + " >" + out + " 2>" + err);
  EXPECT_EQ(rc, 2);
  EXPECT_NE(
      read_file(err).find("it is a symbolic link to an open file descriptor (/proc/self/fd/1)"),
      std::string::npos)
      << read_file(err);
  EXPECT_TRUE(fs::is_symlink(dir / "stdout"));
}

TEST(OutputFiles, FifoTargetRefused) {
  const auto dir = scratch_dir("fifo");
  const std::string fifo = (dir / "plan.json").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const auto r =
      run_sitesim("plan " + kCrossing + " --json " + fifo, dir.string());  // no reader: would block
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot write " + fifo + ": it is a FIFO (named pipe)"), std::string::npos)
      << r.err;
  EXPECT_TRUE(S_ISFIFO(stat_of(fifo).st_mode));
}

TEST(OutputFiles, DirectoryTargetRefused) {
  const auto dir = scratch_dir("dir-target");
  fs::create_directories(dir / "p.json");
  const auto r =
      run_sitesim("plan " + kCrossing + " --json " + (dir / "p.json").string(), dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot write " + (dir / "p.json").string() + ": it is a directory"),
            std::string::npos)
      << r.err;
}

TEST(OutputFiles, PathEndingInSlashIsRefusedWithoutCreatingIt) {
  const auto dir = scratch_dir("slash");
  const std::string target = (dir / "new").string() + "/";
  const auto r = run_sitesim("plan " + kCrossing + " --json " + target, dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot write " + target + ": expected a file name, not a directory"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "new"));
}

TEST(OutputFiles, EmptyOutputDirRejected) {
  const auto dir = scratch_dir("empty-path");
  const std::string sweep = " --set run.seed=1,2 --replications 1";
  const std::vector<std::string> cases = {
      "run " + kCrossing + " -o ''",
      "run " + kCrossing + " --output=",
      "sweep " + kCrossing + sweep + " -o ''",
      "merge " + dir.string() + " -o ''",
      "plan " + kCrossing + " --json ''",
      "plan " + kCrossing + " --json " + (dir / "p.json").string() + " --svg ''",
      "roadmap " + kCrossing + " --json ''",
      "roadmap " + kCrossing + " --json " + (dir / "r.json").string() + " --svg=",
      "check " + kCrossing + " --junit ''",
  };
  for (const auto& c : cases) {
    const auto r = run_sitesim(c, dir.string());
    EXPECT_EQ(r.exit_code, 2) << c;
    EXPECT_NE(r.err.find("expects a path (got an empty one)"), std::string::npos) << c << "\n"
                                                                                  << r.err;
    EXPECT_NE(r.err.find("usage: "), std::string::npos) << c;
  }
  EXPECT_FALSE(fs::exists(dir / "p.json"));  // refused before anything was written
}

TEST(OutputFiles, PlantedSymlinkAtTempNameNotFollowed) {
  const auto dir = scratch_dir("planted");
  std::ofstream(dir / "victim.txt") << "keep";
  // exec keeps the pid: the link sits at the name an older sitesim used for its temporary file.
  const int rc = shell("cd " + dir.string() + " && ln -s victim.txt out.json.tmp.$$ && exec " +
                       sitesim_binary() + " plan " + kCrossing + " --json out.json >/dev/null");
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(read_file(dir / "victim.txt"), "keep");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir / "out.json")));
  EXPECT_EQ(read_file(dir / "out.json").rfind("{", 0), 0u);
}

TEST(OutputFiles, SymlinkAtTargetIsReplacedNotFollowed) {
  const auto dir = scratch_dir("link-target");
  std::ofstream(dir / "victim.txt") << "keep";
  fs::create_symlink("victim.txt", dir / "out.json");
  const auto r =
      run_sitesim("plan " + kCrossing + " --json " + (dir / "out.json").string(), dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(dir / "victim.txt"), "keep");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir / "out.json")));
}

TEST(OutputFiles, ReplacedFileKeepsItsPermissionsAndNewFilesGetTheUmasks) {
  const auto dir = scratch_dir("modes");
  std::ofstream(dir / "old.json") << "{}";
  fs::permissions(dir / "old.json", fs::perms(0640));
  const auto r = run_sitesim("plan " + kCrossing + " --json " + (dir / "old.json").string() +
                                 " --svg " + (dir / "new.svg").string(),
                             dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(stat_of((dir / "old.json").string()).st_mode & 07777, 0640u);
  const mode_t mask = ::umask(0);
  ::umask(mask);
  EXPECT_EQ(stat_of((dir / "new.svg").string()).st_mode & 07777, 0666u & ~mask);
}

TEST(OutputFiles, UnwritableDirSaysPermissionDenied) {
  const auto dir = scratch_dir("read-only");
  fs::create_directories(dir / "ro");
  fs::permissions(dir / "ro", fs::perms(0555));
  const std::string target = (dir / "ro" / "plan.json").string();
  // As root permissions do not bind: run as nobody (setpriv), with stdout/stderr to world-writable files.
  fs::permissions(dir, fs::perms(0777));
  const std::string as =
      ::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : "";
  if (!as.empty() && shell(as + "true") != 0) GTEST_SKIP() << "setpriv cannot drop to nobody here";
  const int rc = shell(as + sitesim_binary() + " plan " + kCrossing + " --json " + target + " >" +
                       (dir / "out.txt").string() + " 2>" + (dir / "err.txt").string());
  const std::string err = read_file(dir / "err.txt");
  EXPECT_EQ(rc, 2) << err;
  EXPECT_NE(err.find("cannot write " + target + ": Permission denied"), std::string::npos) << err;
  EXPECT_EQ(err.find("Success"), std::string::npos) << err;
  EXPECT_EQ(err.find(".tmp"), std::string::npos) << err;
}

TEST(OutputFiles, FullDeviceSaysNoSpaceLeft) {
  const auto dir = scratch_dir("full");
  if (!fs::is_character_file("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const auto r = run_sitesim("plan " + kCrossing + " --json /dev/full", dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot write /dev/full: No space left on device"), std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST(OutputFiles, PathUnderARegularFileSaysNotADirectory) {
  const auto dir = scratch_dir("under-file");
  std::ofstream(dir / "file.txt") << "x";
  const std::string target = (dir / "file.txt" / "plan.json").string();
  const auto r = run_sitesim("plan " + kCrossing + " --json " + target, dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot write " + target + ": Not a directory"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("Success"), std::string::npos) << r.err;
}

TEST(CheckSpecialEntries, FifoAndDanglingSymlinkAreReportedNotSkipped) {
  const auto dir = scratch_dir("check-special");
  const auto suite = dir / "suite";
  fs::create_directories(suite);
  fs::copy_file(kCrossing, suite / "ok.yaml");
  ASSERT_EQ(::mkfifo((suite / "pipe.yaml").c_str(), 0644), 0);  // reading it would block the suite
  fs::create_symlink("moved-away.yaml", suite / "gone.yaml");
  ASSERT_EQ(::mkfifo((suite / "notes").c_str(), 0644), 0);
  const auto r = run_sitesim("check " + suite.string() + " --quiet", dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find((suite / "pipe.yaml").string() +
                       ": error: not a scenario file: it is a FIFO (named pipe)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find((suite / "gone.yaml").string() +
                       ": error: not a scenario file: it is a dangling symbolic link"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("sitesim check: warning: " + (suite / "notes").string() +
                       ": skipped: it is a FIFO"),
            std::string::npos)
      << r.err;
}

TEST(CheckSpecialEntries, FifoNamedOnTheCommandLineIsAnError) {
  const auto dir = scratch_dir("check-fifo-arg");
  ASSERT_EQ(::mkfifo((dir / "s.yaml").c_str(), 0644), 0);
  const auto r = run_sitesim("check " + (dir / "s.yaml").string() + " --quiet", dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("it is a FIFO (named pipe)"), std::string::npos) << r.err;
}

// A scenario whose worker id is a spreadsheet formula and whose name carries terminal controls.
fs::path hostile_text_scenario(const fs::path& dir) {
  std::string text = read_file(kCrossing);
  text.replace(text.find("name: "), text.find('\n', text.find("name: ")) - text.find("name: "),
               "name: \"Bell\\a Esc\\e]0;retitled\\a CSI\\u009b2J end\"");
  text.replace(text.find("id: crew"), 8, "id: \"+HYPERLINK(\\\"http://x\\\")\"");
  std::ofstream(dir / "s.yaml") << text;
  return dir / "s.yaml";
}

TEST(CsvInjection, FormulaIdsArePrefixedWithAQuote) {
  const auto dir = scratch_dir("csv-formula");
  const auto file = hostile_text_scenario(dir);
  ASSERT_EQ(run_sitesim("run " + file.string() + " -o " + (dir / "out").string() + " --quiet",
                        dir.string())
                .exit_code,
            0);
  const std::string trips = read_file(dir / "out" / "trips.csv");
  EXPECT_NE(trips.find(",\"'+HYPERLINK(\"\"http://x\"\")\","), std::string::npos) << trips;
  EXPECT_NE(read_file(dir / "out" / "conflicts.csv").find(",\"'+HYPERLINK("), std::string::npos);
}

// RFC 4180 fields of one CSV line (quotes doubled inside quoted fields).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      out.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

// The engine's trace labels carry activity ids; a quote in an id must not split or shift events.csv's columns.
TEST(CsvInjection, TraceLabelsWithQuotesStayOneCell) {
  const auto dir = scratch_dir("csv-trace-label");
  std::string text = read_file(source_path("scenarios/earthmoving.yaml"));
  for (auto at = text.find("id: excavate"); at != std::string::npos; at = text.find("id: excavate"))
    text.replace(at, 12, "id: '+dig\"deep'");
  std::ofstream(dir / "s.yaml") << text;
  ASSERT_EQ(run_sitesim("run " + (dir / "s.yaml").string() + " -o " + (dir / "out").string() +
                            " --trace --quiet",
                        dir.string())
                .exit_code,
            0);
  std::istringstream events(read_file(dir / "out" / "events.csv"));
  std::string line;
  std::size_t rows = 0, labelled = 0;
  while (std::getline(events, line)) {
    const auto fields = csv_fields(line);
    ASSERT_EQ(fields.size(), 5u) << line;  // replication,time,priority,seq,label
    labelled += fields[4] == "activity:+dig\"deep";
    ++rows;
  }
  EXPECT_GT(rows, 10u);
  EXPECT_GT(labelled, 0u);
}

TEST(ConsoleControls, EscapeAndBellInANameAreShownEscaped) {
  const auto dir = scratch_dir("console-controls");
  const auto file = hostile_text_scenario(dir);
  const auto r =
      run_sitesim("run " + file.string() + " -o " + (dir / "out").string(), dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Bell\\x07 Esc\\x1b]0;retitled\\x07 CSI\\xc2\\x9b2J end"), std::string::npos)
      << r.out;
  for (char c : std::string("\x1b\x07")) EXPECT_EQ(r.out.find(c), std::string::npos);
  EXPECT_EQ(r.out.find("\xc2\x9b"), std::string::npos);
}

TEST(ConsoleControls, IdsInErrorMessagesAreShownEscaped) {
  const auto dir = scratch_dir("console-error");
  const auto r = run_sitesim("plan " + kCrossing + " --json " + (dir / "p.json").string() +
                                 " --worker \"$(printf 'x\\033[2Jy')\"",
                             dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no worker 'x\\x1b[2Jy'"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos);
}

}  // namespace
}  // namespace sitesim::test
