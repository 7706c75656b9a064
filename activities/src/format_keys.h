#pragma once
// The scenario format's keys, in one table: every map the loader reads with
// Reader::expect_map(field, "SECTION") takes its allowed keys from here, and
// `--set KEY=VALUE` (overrides.cpp) takes from here which keys exist when the
// file omits them. A new key is added to its section's row once (and read
// by its reader); docs/scenario-format.md describes it.

#include <string>
#include <vector>

namespace sitesim::activities::detail {

/// What a key holds.
enum class KeyKind {
  value,  ///< a value (a scalar, or a list or map read as one value: a point, a route, a distribution)
  section,  ///< a map of keys: its own row, at `PATH.KEY`
  entries,  ///< a list of entries (or a map of named entries) named by id or index: its own row, at `PATH.KEY.*`
  open,  ///< a map of free names (site.points, expect): no row; only its existing keys can be set
};

struct FormatKey {
  const char* name;
  KeyKind kind;
  /// The value the loader takes when the key is omitted, as YAML text; empty
  /// when there is none (a required key, or one worked out from others).
  const char* fallback;
};

/// One map of the format: `path` is the dotted path with `*` for an entry
/// of a list (`fleets.*`); its keys in the order messages list them.
struct FormatSection {
  const char* path;
  std::vector<FormatKey> keys;
};

/// Every section, the root ("") first.
const std::vector<FormatSection>& format_sections();

/// The section at `path` (`*` for entries), or null.
const FormatSection* format_section(const std::string& path);

/// The key `name` of `section`, or null.
const FormatKey* format_key(const FormatSection& section, const std::string& name);

}  // namespace sitesim::activities::detail
