// docs/scenario-format.md: every ```yaml block whose first line is `sitesim: 1`
// is a complete scenario and must load without a single diagnostic (no
// warning either), so the user reference cannot drift from the loader.
// Blocks that are fragments start with anything else and are not loaded.
#include "sitesim/activities/loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace sitesim::activities {
namespace {

namespace fs = std::filesystem;

const fs::path kDoc = fs::path(SITESIM_SOURCE_DIR) / "docs" / "scenario-format.md";

/// One complete scenario found in the document.
struct Example {
  int first_line = 0;  ///< 1-based line of `sitesim: 1` in the document
  std::string text;
};

std::string trim_right(std::string s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.pop_back();
  return s;
}

/// `sitesim: 1`, optionally followed by spaces and a comment.
bool starts_scenario(const std::string& line) {
  const std::string head = "sitesim: 1";
  if (line.rfind(head, 0) != 0) return false;
  const std::string rest = trim_right(line.substr(head.size()));
  if (rest.empty()) return true;
  const std::size_t hash = rest.find_first_not_of(' ');
  return hash > 0 && rest[hash] == '#';
}

/// The complete scenarios of a Markdown text: ```yaml fences (at column 0)
/// whose first line is `sitesim: 1`; an unclosed last fence still counts.
std::vector<Example> examples(const std::string& markdown) {
  std::vector<Example> out;
  std::istringstream in(markdown);
  std::string line;
  int number = 0;
  bool in_fence = false, in_yaml = false;
  Example current;
  bool first = false;
  while (std::getline(in, line)) {
    ++number;
    line = trim_right(line);
    if (line.rfind("```", 0) == 0) {
      if (!in_fence) {
        in_fence = true;
        in_yaml = line == "```yaml";
        first = true;
        current = {};
      } else {
        if (in_yaml && current.first_line > 0) out.push_back(current);
        in_fence = in_yaml = false;
      }
      continue;
    }
    if (!in_yaml) continue;
    if (first) {
      first = false;
      if (starts_scenario(line)) current.first_line = number;
    }
    if (current.first_line > 0) current.text += line + "\n";
  }
  if (in_yaml && current.first_line > 0) out.push_back(current);
  return out;
}

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

TEST(DocsExamples, ScenarioFormatReferenceHasCompleteExamples) {
  ASSERT_TRUE(fs::is_regular_file(kDoc)) << kDoc;
  EXPECT_GE(examples(read(kDoc)).size(), 1u)
      << "no ```yaml block starting with 'sitesim: 1' in " << kDoc;
}

TEST(DocsExamples, EveryCompleteExampleLoadsWithoutDiagnostics) {
  const std::vector<Example> all = examples(read(kDoc));
  for (const Example& ex : all) {
    const std::string name =
        "scenario-format.md(example at line " + std::to_string(ex.first_line) + ")";
    const LoadResult r = load_scenario_text(ex.text, name);
    std::string report;
    for (const Diagnostic& d : r.diagnostics) {
      // Diagnostic lines count from the block's first line; add the offset.
      Diagnostic shown = d;
      if (shown.line > 0) shown.line += ex.first_line - 1;
      shown.file = kDoc.filename().string();
      report += "\n  " + shown.to_string();
    }
    EXPECT_TRUE(r.diagnostics.empty()) << name << " gives diagnostics:" << report;
    EXPECT_TRUE(r.scenario.has_value()) << name << " does not load";
  }
}

TEST(DocsExamples, ExtractsOnlyYamlBlocksThatStartWithTheVersion) {
  const std::string md =
      "text\n```yaml\nsitesim: 1\nsite: {}\n```\n"
      "```yaml\n# a fragment\nsitesim: 1\n```\n"
      "```text\nsitesim: 1\n```\n"
      "```yaml\nsitesim: 1   # version\nname: x\n```\n"
      "```yaml\nsitesim: 12\n```\n";
  const std::vector<Example> got = examples(md);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].first_line, 3);
  EXPECT_EQ(got[0].text, "sitesim: 1\nsite: {}\n");
  EXPECT_EQ(got[1].first_line, 14);
  EXPECT_EQ(got[1].text, "sitesim: 1   # version\nname: x\n");
}

}  // namespace
}  // namespace sitesim::activities
