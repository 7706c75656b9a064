// tests/invalid/: each broken scenario ends with `# expect: LINE:COL: error: ...`
// lines; loading it must produce exactly those diagnostics (file name aside).
#include "sitesim/activities/loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace sitesim::activities {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> expected_lines(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<std::string> out;
  const std::string tag = "# expect: ";
  for (std::string line; std::getline(in, line);)
    if (line.rfind(tag, 0) == 0) out.push_back(line.substr(tag.size()));
  return out;
}

std::vector<fs::path> corpus() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(SITESIM_SOURCE_DIR) / "tests" / "invalid"))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

class InvalidScenario : public ::testing::TestWithParam<fs::path> {};

TEST_P(InvalidScenario, GivesExactlyTheExpectedDiagnostics) {
  const fs::path file = GetParam();
  const std::vector<std::string> expected = expected_lines(file);
  ASSERT_FALSE(expected.empty()) << file << " has no '# expect:' line";
  const LoadResult r = load_scenario_file(file.string());
  EXPECT_FALSE(r.scenario) << file << " loaded without errors";
  std::vector<std::string> got;
  const std::string prefix = file.string() + ":";
  for (const auto& d : r.diagnostics) {
    std::string s = d.to_string();
    ASSERT_EQ(s.rfind(prefix, 0), 0u) << s;
    s = s.substr(prefix.size());
    s.erase(0, s.find_first_not_of(' '));  // "file: error: ..." when there is no line
    got.push_back(s);
  }
  EXPECT_EQ(got, expected) << file;
}

INSTANTIATE_TEST_SUITE_P(Corpus, InvalidScenario, ::testing::ValuesIn(corpus()),
                         [](const ::testing::TestParamInfo<fs::path>& param) {
                           std::string name = param.param.stem().string();
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(InvalidCorpus, HasAtLeastTwentyFiveCases) { EXPECT_GE(corpus().size(), 25u); }

}  // namespace
}  // namespace sitesim::activities
