#pragma once
// A scenario written inline in a test: loaded as the file `t.yaml`; a
// scenario that does not load fails the test with its first diagnostic and
// the text, and is an empty Scenario.

#include "sitesim/activities/loader.h"

#include <gtest/gtest.h>

#include <string>

namespace sitesim::activities::test {

inline Scenario load_text(const std::string& text) {
  LoadResult r = load_scenario_text(text, "t.yaml");
  if (!r.scenario)
    ADD_FAILURE() << (r.diagnostics.empty() ? "" : r.diagnostics[0].to_string()) << "\n" << text;
  return r.scenario ? *r.scenario : Scenario{};
}

}  // namespace sitesim::activities::test
