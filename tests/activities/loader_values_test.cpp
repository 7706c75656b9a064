// Values at the edges of the format: the id rule, the 1e-12 lower bound,
// integer ranges, and invalid UTF-8 arriving through `--set`.
#include "sitesim/activities/loader.h"

#include <gtest/gtest.h>

#include <string>

namespace sitesim::activities {
namespace {

const std::string kSite = "sitesim: 1\nsite: {boundary: [[0, 0], [10, 0], [10, 10], [0, 10]]}\n";

std::string first_message(const LoadResult& r) {
  return r.diagnostics.empty() ? "" : r.diagnostics.front().message;
}

TEST(LoaderValues, InvalidUtf8FromASetValueIsRejected) {
  const LoadResult r =
      load_scenario_text(kSite + "name: x\n", "s.yaml", {Override{"name", "a\xc0\xaf"}});
  EXPECT_FALSE(r.scenario);
  EXPECT_EQ(first_message(r), "expected UTF-8 text, found invalid UTF-8 bytes (from --set name)");
}

TEST(LoaderValues, IdsFollowTheIdRule) {
  for (const char* bad : {"\"a;b\"", "\"a.b\"", "\"a,b\"", "\"a=b\"", "\" a\"", "\"a \"",
                          "\"a\\tb\"", "\"a\\u202Eb\"", "\"a\\x85b\"", "\"\\u00A0a\""}) {
    const LoadResult r =
        load_scenario_text(kSite + "activities:\n  - {id: " + bad + ", duration: 1}\n", "s.yaml");
    EXPECT_FALSE(r.scenario) << bad;
  }
  for (const char* good : {"dig", "\"site office\"", "\"O'Brien\"", "\"a#1\"", "\"-x\"",
                           "\"größe\"", "\"\\\"q\\\"\""}) {
    const LoadResult r =
        load_scenario_text(kSite + "activities:\n  - {id: " + good + ", duration: 1}\n", "s.yaml");
    EXPECT_TRUE(r.scenario) << good << ": " << first_message(r);
  }
}

TEST(LoaderValues, NonzeroMagnitudesBelowTheLowerBoundAreRejected) {
  for (const char* v : {"1e-13", "-1e-13", "5e-324", "2.2e-308"}) {
    const LoadResult r =
        load_scenario_text(kSite + "planning: {margin: " + std::string(v) + "}\n", "s.yaml");
    EXPECT_FALSE(r.scenario) << v;
  }
  for (const char* v : {"0", "0.0", "-0", "1e-12", "1e12"}) {
    const LoadResult r =
        load_scenario_text(kSite + "planning: {margin: " + std::string(v) + "}\n", "s.yaml");
    EXPECT_TRUE(r.scenario) << v << ": " << first_message(r);
  }
}

TEST(LoaderValues, CapacityFitsAnInt) {
  const auto cap = [](const std::string& v) {
    return load_scenario_text(kSite + "resources: {loader: {capacity: " + v + "}}\n", "s.yaml");
  };
  EXPECT_EQ(cap("2147483647").scenario->resources.at(0).capacity, 2147483647);
  EXPECT_EQ(first_message(cap("2147483648")), "must be at most 2147483647 (got 2147483648)");
  EXPECT_EQ(first_message(cap("4294967297")), "must be at most 2147483647 (got 4294967297)");
  EXPECT_EQ(first_message(cap("0")), "must be positive (got 0)");
}

}  // namespace
}  // namespace sitesim::activities
