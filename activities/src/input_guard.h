#pragma once
// Checks on raw scenario text before it reaches yaml-cpp, whose parser
// recurses once per nesting level: hostile input (binary junk, deeply nested
// flow or block structure) must become a diagnostic, not a stack overflow.

#include "yaml_reader.h"

#include <string>

namespace sitesim::activities::detail {

/// Largest scenario file accepted, in bytes.
inline constexpr std::size_t kMaxScenarioBytes = 16u << 20;
/// Deepest nesting accepted (a real scenario needs fewer than 10 levels).
inline constexpr int kMaxNesting = 64;

/// Records an error and returns false when `text` is empty, not UTF-8 text, or nested too deeply.
bool check_scenario_text(const std::string& text, Diagnostics& diags);

}  // namespace sitesim::activities::detail
