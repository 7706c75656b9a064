// Golden outputs of the shipped scenarios: `sitesim run` must reproduce
// tests/golden/<scenario>.summary.json, .trajectories.csv (every executed
// plan's knots) and .equipment.csv (every body's knots) byte for byte. After
// an intended change of results, regenerate with SITESIM_UPDATE_GOLDEN=1 and
// review the diff.
#include "cli_helpers.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace sitesim::test {
namespace {

std::vector<std::string> shipped() {
  return {"earthmoving.yaml",      "building-project.yaml",     "paper/site.yaml",
          "paper/case-study.yaml", "paper/case-study-r15.yaml", "flagship.yaml"};
}

std::string golden_name(std::string rel, const std::string& file = "summary.json") {
  for (char& c : rel)
    if (c == '/') c = '_';
  return rel.substr(0, rel.size() - 5) + "." + file;
}

class Golden : public ::testing::TestWithParam<std::string> {};

TEST_P(Golden, RunReproducesTheRecordedSummary) {
  const auto dir = scratch_dir("golden");
  const auto r = run_sitesim("run " + source_path("scenarios/" + GetParam()) +
                                 " --quiet --no-report -o " + (dir / "out").string(),
                             dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const char* update = std::getenv("SITESIM_UPDATE_GOLDEN");
  for (const std::string file : {"summary.json", "trajectories.csv", "equipment.csv"}) {
    const std::string got = read_file(dir / "out" / file);
    const auto golden =
        std::filesystem::path(source_path("tests/golden")) / golden_name(GetParam(), file);
    if (update && std::string(update) == "1") {
      std::ofstream(golden, std::ios::binary) << got;
      continue;
    }
    ASSERT_TRUE(std::filesystem::exists(golden))
        << golden << " is missing; run with SITESIM_UPDATE_GOLDEN=1";
    EXPECT_EQ(got, read_file(golden)) << file << " of " << GetParam() << " changed";
  }
  if (update && std::string(update) == "1")
    GTEST_SKIP() << "regenerated the goldens of " << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Shipped, Golden, ::testing::ValuesIn(shipped()),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           std::string n = p.param.substr(0, p.param.size() - 5);
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(Golden, EveryShippedTopLevelScenarioHasAGolden) {
  for (const auto& e : std::filesystem::directory_iterator(source_path("scenarios"))) {
    if (e.path().extension() != ".yaml") continue;
    const auto list = shipped();
    EXPECT_NE(std::find(list.begin(), list.end(), e.path().filename().string()), list.end())
        << e.path();
  }
}

}  // namespace
}  // namespace sitesim::test
