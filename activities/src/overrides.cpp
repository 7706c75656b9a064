#include "overrides.h"

#include <charconv>

namespace sitesim::activities::detail {
namespace {

std::vector<std::string> split(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  for (std::size_t i = 0; i <= key.size(); ++i) {
    if (i == key.size() || key[i] == '.') {
      parts.push_back(key.substr(begin, i - begin));
      begin = i + 1;
    }
  }
  return parts;
}

// The child of `node` named by `part`: a map key, a list index, or the list
// entry whose `id` is `part`. Undefined when there is none.
YAML::Node step(const YAML::Node& node, const std::string& part) {
  YAML::Node none(YAML::NodeType::Undefined);
  if (node.IsMap()) {
    for (const auto& kv : node)
      if (kv.first.IsScalar() && kv.first.Scalar() == part) return kv.second;
    return none;
  }
  if (!node.IsSequence()) return none;
  std::size_t index = 0;
  auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), index);
  if (ec == std::errc() && ptr == part.data() + part.size()) return index < node.size() ? node[index] : none;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    if (item.IsMap() && item["id"] && item["id"].IsScalar() && item["id"].Scalar() == part) return item;
  }
  return none;
}

}  // namespace

void apply_override(YAML::Node& root, const Override& o, Diagnostics& diags) {
  const std::string who = "--set " + o.key;
  YAML::Node node(YAML::NodeType::Undefined);
  node.reset(root);
  std::string walked;
  for (const std::string& part : split(o.key)) {
    YAML::Node next = step(node, part);
    if (!next.IsDefined()) {
      diags.error_at({}, who, "no key '" + part + "'" + (walked.empty() ? "" : " under '" + walked + "'") +
                                  " in the scenario (only existing scalar keys can be set)");
      return;
    }
    walked += (walked.empty() ? "" : ".") + part;
    node.reset(next);
  }
  if (!node.IsScalar()) {
    diags.error_at({}, who, "'" + o.key + "' is not a single value (found a " +
                                std::string(node.IsMap() ? "map" : node.IsSequence() ? "list" : "null") + ")");
    return;
  }
  try {
    const YAML::Node value = YAML::Load(o.value);
    if (!value.IsDefined() || value.IsNull()) {
      diags.error_at({}, who, "empty value");
      return;
    }
    // Assign through the node (yaml-cpp assignment writes into the document);
    // the new value keeps the old node's mark for later diagnostics.
    node = value;
    // The new value has no place in the file: tag it so that a diagnostic
    // about it names the override instead of a line.
    node.SetTag(std::string(kOverrideTag) + o.key);
  } catch (const YAML::Exception& e) {
    diags.error_at({}, who, "value '" + o.value + "' is not valid YAML: " + e.msg);
  }
}

}  // namespace sitesim::activities::detail
