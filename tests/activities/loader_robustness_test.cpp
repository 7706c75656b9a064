// Hostile input never crashes or hangs the loader: it always returns
// diagnostics. Seeded random junk, every prefix of a valid file, byte
// mutations, deep nesting and oversized input.
#include "sitesim/activities/loader.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

namespace sitesim::activities {
namespace {

std::string shipped(const char* name) {
  std::ifstream in(std::string(SITESIM_SOURCE_DIR) + "/scenarios/" + name, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A load either succeeds without errors or fails with at least one error
// that has a message; nothing else is acceptable.
void expect_well_formed(const LoadResult& r) {
  if (r.scenario) {
    EXPECT_FALSE(has_errors(r.diagnostics));
  } else {
    ASSERT_TRUE(has_errors(r.diagnostics));
  }
  for (const auto& d : r.diagnostics) EXPECT_FALSE(d.message.empty());
}

TEST(LoaderRobustness, EmptyAndBlankTextAreErrors) {
  for (const char* text : {"", "   \n\n\t\n", "~", "null", "#only a comment\n", "42", "[]"}) {
    const LoadResult r = load_scenario_text(text, "x.yaml");
    EXPECT_FALSE(r.scenario) << text;
    expect_well_formed(r);
  }
}

TEST(LoaderRobustness, RandomBinaryJunkIsRejectedCleanly) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 200; ++i) {
    std::string junk(static_cast<std::size_t>(1 + rng() % 4096), '\0');
    for (char& c : junk) c = static_cast<char>(rng() & 0xFF);
    const LoadResult r = load_scenario_text(junk, "junk.yaml");
    EXPECT_FALSE(r.scenario);
    expect_well_formed(r);
  }
}

TEST(LoaderRobustness, EveryPrefixOfAValidScenarioLoadsOrFailsCleanly) {
  const std::string text = shipped("earthmoving.yaml");
  ASSERT_GT(text.size(), 500u);
  for (std::size_t n = 0; n <= text.size(); n += 3)
    expect_well_formed(load_scenario_text(text.substr(0, n), "p.yaml"));
  EXPECT_TRUE(load_scenario_text(text, "p.yaml").scenario);
}

TEST(LoaderRobustness, RandomMutationsOfAValidScenarioLoadOrFailCleanly) {
  const std::string text = shipped("earthmoving.yaml");
  const std::string alphabet = "[]{}:-,#&*!|>'\"%@` \n\t0123456789.eE+-abcxyz";
  std::mt19937_64 rng(11);
  for (int i = 0; i < 500; ++i) {
    std::string t = text;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < edits; ++k) {
      const std::size_t pos = rng() % t.size();
      switch (rng() % 3) {
        case 0:
          t[pos] = alphabet[rng() % alphabet.size()];
          break;
        case 1:
          t.erase(pos, 1 + rng() % 8);
          break;
        default:
          t.insert(pos, 1, alphabet[rng() % alphabet.size()]);
          break;
      }
    }
    expect_well_formed(load_scenario_text(t, "m.yaml"));
  }
}

TEST(LoaderRobustness, DeepFlowNestingIsRejectedBeforeParsing) {
  const std::string text =
      "sitesim: 1\nsite: " + std::string(200000, '[') + std::string(200000, ']') + "\n";
  const LoadResult r = load_scenario_text(text, "deep.yaml");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].to_string(),
            "deep.yaml:2:71: error: the document is nested more than 64 levels deep");
}

TEST(LoaderRobustness, DeepBlockNestingIsRejectedBeforeParsing) {
  std::string text = "sitesim: 1\nsite:\n";
  for (int i = 1; i < 3000; ++i) text += std::string(static_cast<std::size_t>(2 * i), ' ') + "k:\n";
  std::string dashes;
  for (int i = 0; i < 3000; ++i) dashes += "- ";
  for (const std::string& t : {text, "sitesim: 1\nsite:\n" + dashes + "x\n"}) {
    const LoadResult r = load_scenario_text(t, "deep.yaml");
    ASSERT_EQ(r.diagnostics.size(), 1u);
    EXPECT_NE(r.diagnostics[0].message.find("nested more than 64 levels"), std::string::npos);
  }
}

TEST(LoaderRobustness, QuotedBracketsDoNotCountAsNesting) {
  const std::string text = shipped("earthmoving.yaml") + "# " + std::string(500, '[') + "\n";
  EXPECT_TRUE(load_scenario_text(text, "q.yaml").scenario);
  const std::string quoted = "sitesim: 1\nname: \"" + std::string(500, '{') +
                             "\\\"\"\nsite: {boundary: [[0,0],[1,0],[1,1]]}\n";
  EXPECT_TRUE(load_scenario_text(quoted, "q.yaml").scenario);
}

TEST(LoaderRobustness, OversizedTextIsRejectedWithoutParsing) {
  const std::string text(17u << 20, 'a');
  const LoadResult r = load_scenario_text(text, "big.yaml");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].to_string(),
            "big.yaml: error: the file is too large (17825792 bytes; the limit is 16 MiB)");
}

TEST(LoaderRobustness, HugeAndNonFiniteNumbersAreErrors) {
  for (const char* v : {"1e400", "-1e400", ".inf", "-.inf", ".nan", "1e13", "0x1p2000"}) {
    const std::string text =
        std::string("sitesim: 1\nsite: {boundary: [[0,0],[") + v + ",0],[1,1]]}\n";
    const LoadResult r = load_scenario_text(text, "n.yaml");
    EXPECT_FALSE(r.scenario) << v;
    expect_well_formed(r);
  }
}

TEST(LoaderRobustness, AliasesAndAnchorsAreResolved) {
  const LoadResult r = load_scenario_text(
      "sitesim: 1\nsite:\n  boundary: &b [[0,0],[10,0],[10,10],[0,10]]\n  obstacles:\n"
      "    - {id: o, polygon: [[1,1],[2,1],[2,2]]}\nexpect: {trips.count: &n 3, makespan: *n}\n",
      "a.yaml");
  ASSERT_TRUE(r.scenario);
  EXPECT_EQ(r.scenario->expect.size(), 2u);
}

}  // namespace
}  // namespace sitesim::activities
