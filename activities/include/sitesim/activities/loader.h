#pragma once
/// Loading a scenario file (format v1) into validated value types.

#include "sitesim/activities/diagnostics.h"
#include "sitesim/activities/scenario.h"

#include <optional>
#include <string>
#include <vector>

namespace sitesim::activities {

/// Result of loading: the scenario when there were no errors, and every
/// diagnostic (errors and warnings) in file order.
struct LoadResult {
  std::optional<Scenario> scenario;
  std::vector<Diagnostic> diagnostics;
};

/// Reads and validates a scenario file. Never throws for bad input: all
/// problems (unreadable file, YAML syntax, schema, geometry) are diagnostics.
LoadResult load_scenario_file(const std::string& path);

/// Same for text already in memory; `name` is used as the file name in messages.
LoadResult load_scenario_text(const std::string& text, const std::string& name);

/// Loads or throws ScenarioError with every diagnostic.
Scenario load_scenario_or_throw(const std::string& path);

}  // namespace sitesim::activities
