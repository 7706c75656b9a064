// Anything `run` rejects, `validate` rejects first, with the same located
// message: each of these inputs used to pass `validate` and fail only after
// the whole simulation (a `stod` or json exception, or an assertion).
#include "cli_helpers.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace sitesim::test {
namespace {

namespace fs = std::filesystem;

class ValidateAndRunAgree : public ::testing::TestWithParam<const char*> {};

// The first line of the file's `# expect:` comments, which the invalid corpus
// test checks against the loader.
std::string expected_message(const fs::path& file) {
  std::istringstream in(read_file(file));
  for (std::string line; std::getline(in, line);)
    if (line.rfind("# expect: ", 0) == 0) return line.substr(10);
  return {};
}

TEST_P(ValidateAndRunAgree, BothExitTwoWithTheSameLocatedMessageBeforeAnySimulation) {
  const fs::path file = source_path(std::string("tests/invalid/") + GetParam() + ".yaml");
  const std::string expected = expected_message(file);
  ASSERT_FALSE(expected.empty()) << file;
  const std::string located = file.string() + ":" + expected;  // FILE:LINE:COL: error: ...
  const fs::path dir = scratch_dir("agree");
  const CommandResult v = run_sitesim("validate '" + file.string() + "'", dir.string());
  EXPECT_EQ(v.exit_code, 2) << v.err;
  EXPECT_NE(v.err.find(located), std::string::npos) << v.err;
  const fs::path out = dir / "out";
  const CommandResult r =
      run_sitesim("run '" + file.string() + "' -o '" + out.string() + "' --quiet", dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(located), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out)) << "run wrote outputs for a file validate rejects";
}

INSTANTIATE_TEST_SUITE_P(Attacks, ValidateAndRunAgree,
                         ::testing::Values("subnormal-horizon", "overlong-utf8-id",
                                           "surrogate-utf8-name", "utf8-above-max-code-point",
                                           "truncated-utf8", "lognormal-tiny-mean",
                                           "capacity-above-int-range", "capacity-wraps-to-one",
                                           "semicolon-in-obstacle-id", "control-character-in-id"));

}  // namespace
}  // namespace sitesim::test
