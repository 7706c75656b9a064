// The command line's own contract (docs/cli.md, "Option syntax"): every
// option `sitesim COMMAND --help` lists is in that command's table of
// docs/cli.md and the other way round, --version is summary.json's version,
// and every usage error is one line, the usage line, exit 2.
#include "cli_helpers.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <regex>
#include <set>

namespace sitesim::test {
namespace {

// The commands `sitesim --help` lists (its lines `  sitesim NAME ...`).
std::vector<std::string> commands() {
  const auto dir = scratch_dir("help");
  const auto r = run_sitesim("--help", dir.string());
  std::vector<std::string> out;
  const std::regex line(R"(^  sitesim ([a-z]+) )");
  std::istringstream in(r.out);
  for (std::string l; std::getline(in, l);) {
    std::smatch m;
    if (std::regex_search(l, m, line)) out.push_back(m[1]);
  }
  return out;
}

// The left column of a command's help: `FILE...`, `-o,--output DIR`, ...
// (without -h,--help), each with its help text.
std::map<std::string, std::string> help_rows(const std::string& command) {
  const auto dir = scratch_dir("help-" + command);
  const auto r = run_sitesim(command + " --help", dir.string());
  EXPECT_EQ(r.exit_code, 0) << command;
  std::map<std::string, std::string> out;
  const std::regex row(R"(^  (\S.*?)\s{2,}(\S.*)$)");
  std::istringstream in(r.out);
  for (std::string l; std::getline(in, l);) {
    std::smatch m;
    if (!std::regex_match(l, m, row) || m[1] == "-h,--help") continue;
    out[std::regex_replace(m[1].str(), std::regex(" \\.\\.\\.$"), "...")] = m[2];
  }
  return out;
}

// The first cells of the table under the command's heading in docs/cli.md,
// written `-o, --output DIR` there.
std::set<std::string> doc_rows(const std::string& command) {
  const std::string doc = read_file(source_path("docs/cli.md"));
  const std::string heading = "\n## `sitesim " + command + " ";
  const auto begin = doc.find(heading);
  EXPECT_NE(begin, std::string::npos) << "no section for " << command;
  if (begin == std::string::npos) return {};
  const auto end = doc.find("\n## ", begin + 1);
  const std::string section = doc.substr(begin, end - begin);
  const std::string header = "| argument or option | meaning |\n|---|---|\n";
  const auto table = section.find(header);
  EXPECT_NE(table, std::string::npos) << "no options table for " << command;
  if (table == std::string::npos) return {};
  std::istringstream in(section.substr(table + header.size()));
  std::set<std::string> out;
  const std::regex row(R"(^\| `([^`]+)` \|)");
  for (std::string l; std::getline(in, l) && l.rfind("|", 0) == 0;) {
    std::smatch m;
    EXPECT_TRUE(std::regex_search(l, m, row)) << command << ": " << l;
    out.insert(std::regex_replace(m[1].str(), std::regex(", "), ","));
  }
  return out;
}

TEST(CliDocs, EveryCommandIsListedAndDocumented) {
  const auto names = commands();
  EXPECT_EQ(names, (std::vector<std::string>{"check", "merge", "plan", "roadmap", "run", "sweep",
                                             "validate"}));
}

TEST(CliDocs, EveryOptionInTheHelpIsInDocsCliMdAndViceVersa) {
  for (const std::string& c : commands()) {
    std::set<std::string> help;
    for (const auto& [left, text] : help_rows(c)) {
      help.insert(left);
      EXPECT_FALSE(text.empty()) << c << " " << left << " has no help line";
    }
    EXPECT_GE(help.size(), 2u) << c;
    EXPECT_EQ(help, doc_rows(c)) << "sitesim " << c << " --help against the table of docs/cli.md";
  }
}

TEST(CliDocs, TheCheckOfTheTablesCanFail) {
  // A documented option the help lacks is caught: the docs hold more than
  // `run`'s rows for another command's heading.
  EXPECT_NE(doc_rows("run"), doc_rows("validate"));
  EXPECT_TRUE(doc_rows("run").count("-o,--output DIR"));
  EXPECT_FALSE(doc_rows("validate").count("-o,--output DIR"));
}

TEST(CliVersion, IsTheVersionSummaryJsonRecords) {
  const auto dir = scratch_dir("version");
  const auto v = run_sitesim("--version", dir.string());
  ASSERT_EQ(v.exit_code, 0);
  ASSERT_EQ(v.out.rfind("sitesim ", 0), 0u) << v.out;
  const auto r = run_sitesim(
      "run " + source_path("scenarios/suites/regression/crossing_right_angle_exact.yaml") +
          " --no-report -q -o " + (dir / "out").string(),
      dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(read_file(dir / "out/summary.json"));
  EXPECT_EQ(v.out, "sitesim " + j["sitesim_version"].get<std::string>() + "\n");
}

struct Usage {
  std::string args;
  std::string first_line;  ///< stderr's first line
};

class CliUsageError : public ::testing::TestWithParam<Usage> {};

TEST_P(CliUsageError, IsOneLineThenTheUsageLineAndExitTwo) {
  const auto dir = scratch_dir("usage");
  const std::string args = std::regex_replace(
      GetParam().args, std::regex("SCENARIO"),
      source_path("scenarios/suites/regression/crossing_right_angle_exact.yaml"));
  const auto r = run_sitesim(args, dir.string());
  EXPECT_EQ(r.exit_code, 2) << args;
  const auto nl = r.err.find('\n');
  ASSERT_NE(nl, std::string::npos) << r.err;
  EXPECT_EQ(r.err.substr(0, nl), GetParam().first_line) << args;
  const std::string command = args.substr(0, args.find(' '));
  EXPECT_EQ(r.err.substr(nl + 1).rfind("usage: sitesim " + command + " ", 0), 0u) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliUsageError,
    ::testing::Values(
        Usage{"run SCENARIO --bogus", "sitesim run: error: unknown option '--bogus'"},
        Usage{"run SCENARIO --seed", "sitesim run: error: option --seed needs a value"},
        Usage{"run SCENARIO --quiet=3",
              "sitesim run: error: option --quiet is a switch and takes no value"},
        Usage{"run SCENARIO --jobs zero",
              "sitesim run: error: --jobs expects an integer (got 'zero')"},
        Usage{"run SCENARIO --seed -1", "sitesim run: error: --seed must be at least 0 (got -1)"},
        Usage{"run SCENARIO --output=",
              "sitesim run: error: --output expects a path (got an empty one)"},
        Usage{"run", "sitesim run: error: expected exactly one scenario file"},
        Usage{"plan SCENARIO --json", "sitesim plan: error: option --json needs a value"},
        Usage{"sweep SCENARIO --set", "sitesim sweep: error: option --set needs a value"},
        Usage{"validate", "sitesim validate: error: no scenario file given"}));

TEST(CliUsage, AnUnknownCommandListsTheCommands) {
  const auto dir = scratch_dir("unknown");
  const auto r = run_sitesim("frobnicate", dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("sitesim: error: unknown command 'frobnicate'\n", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("  sitesim run FILE"), std::string::npos) << r.err;
}

TEST(CliUsage, TheLastValueOfARepeatedOptionCounts) {
  const auto dir = scratch_dir("repeat");
  const std::string sc = source_path("scenarios/suites/regression/crossing_right_angle_exact.yaml");
  const auto a =
      run_sitesim("plan " + sc + " --trip 0 --json " + (dir / "a.json").string(), dir.string());
  const auto b = run_sitesim(
      "plan " + sc + " --trip 99 --trip 0 --json=" + (dir / "b.json").string(), dir.string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(read_file(dir / "a.json"), read_file(dir / "b.json"));
}

}  // namespace
}  // namespace sitesim::test
