#pragma once
// `--set KEY=VALUE` overrides on the YAML tree (sweeps of any scalar key).

#include "sitesim/activities/loader.h"
#include "yaml_reader.h"

namespace sitesim::activities::detail {

/// Replaces the scalar at `o.key` in `root` by `o.value` parsed as YAML;
/// records an error (blaming the override, not the file) when the key does
/// not exist or does not name a scalar.
void apply_override(YAML::Node& root, const Override& o, Diagnostics& diags);

}  // namespace sitesim::activities::detail
