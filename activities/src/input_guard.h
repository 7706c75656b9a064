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

/// Most diagnostics reported per file: the first ones in file order, then a
/// count of the rest (a file of a million bad keys must not print a million lines).
inline constexpr std::size_t kMaxDiagnostics = 100;

/// Decodes the UTF-8 sequence starting at s[i] strictly (RFC 3629: no overlong
/// forms, no surrogates U+D800..U+DFFF, nothing above U+10FFFF, no truncated
/// sequence): its length, with the code point in `cp`, or 0 when invalid.
std::size_t utf8_decode(const std::string& s, std::size_t i, char32_t& cp);

/// True when `s` is valid UTF-8 throughout.
bool valid_utf8(const std::string& s);

/// Records an error and returns false when `text` is empty, not UTF-8 text, or nested too deeply.
bool check_scenario_text(const std::string& text, Diagnostics& diags);

}  // namespace sitesim::activities::detail
