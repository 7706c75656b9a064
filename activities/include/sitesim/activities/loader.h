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

/// A `--set KEY=VALUE` override applied to the YAML tree before validation.
/// KEY is a dotted path: an existing scalar, or a value key of the format
/// (format_keys()) that the file omits, its sections made as needed
/// (`planning.velocity` without `planning:`); a list entry is named by its
/// `id` (`fleets.trucks.count`) or its index (`activities.2.duration`), and
/// must exist;
/// VALUE is YAML text (`4`, `15min`, `[10, 20]`). The result is validated
/// like the file itself, so a value of the wrong type is a normal diagnostic.
struct Override {
  std::string key;
  std::string value;
};

/// One key of the format, from the loader's one table of keys
/// (activities/src/format_keys.cpp): `path` is dotted, `*` standing for an
/// entry of a list (named by its id or index) or of a map of named entries.
struct FormatKeyInfo {
  std::string path;
  bool is_value =
      false;  ///< holds a value (what `--set` can set even when the file omits it), not a section
  std::string fallback;  ///< the value taken when omitted, as YAML text; "" when there is none
};

/// Every key of the format, section by section.
std::vector<FormatKeyInfo> format_keys();

/// Loads `path` with `overrides` applied in order. A key that does not exist
/// is an error naming the override and the nearest key
/// (`--set fleets.truck.count: unknown key ... (did you mean 'fleets.trucks.count'?)`).
LoadResult load_scenario_file(const std::string& path, const std::vector<Override>& overrides);

/// Same for text already in memory; `name` is used as the file name in messages.
LoadResult load_scenario_text(const std::string& text, const std::string& name,
                              const std::vector<Override>& overrides = {});

/// Loads or throws ScenarioError with every diagnostic.
Scenario load_scenario_or_throw(const std::string& path);

}  // namespace sitesim::activities
