#include "overrides.h"

#include "format_keys.h"

#include <algorithm>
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

std::string joined(const std::vector<std::string>& parts, std::size_t from, std::size_t to) {
  std::string out;
  for (std::size_t i = from; i < to; ++i) out += (i == from ? "" : ".") + parts[i];
  return out;
}

std::string child_path(const std::string& path, const std::string& part) {
  return path.empty() ? part : path + "." + part;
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
  if (ec == std::errc() && ptr == part.data() + part.size())
    return index < node.size() ? node[index] : none;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    if (item.IsMap() && item["id"] && item["id"].IsScalar() && item["id"].Scalar() == part)
      return item;
  }
  return none;
}

// Where the walk of a key stands: in a section of the key table (its keys
// are known even when the file omits them), among a list's (or a named
// map's) entries, or elsewhere (inside a value or an open map: only what
// the file holds).
struct Place {
  enum class Kind { section, entries, other } kind = Kind::section;
  std::string pattern;  ///< the section's (or the entries') path in the table
};

Place enter(const Place& at, const std::string& part) {
  if (at.kind == Place::Kind::entries) return {Place::Kind::section, at.pattern + ".*"};
  if (at.kind != Place::Kind::section) return {Place::Kind::other, ""};
  const FormatSection* s = format_section(at.pattern);
  const FormatKey* k = s ? format_key(*s, part) : nullptr;
  if (!k) return {Place::Kind::other, ""};
  const std::string path = child_path(at.pattern, part);
  if (k->kind == KeyKind::section) return {Place::Kind::section, path};
  if (k->kind == KeyKind::entries) return {Place::Kind::entries, path};
  return {Place::Kind::other, ""};
}

const FormatKey* table_key(const Place& at, const std::string& part) {
  if (at.kind != Place::Kind::section) return nullptr;
  const FormatSection* s = format_section(at.pattern);
  return s ? format_key(*s, part) : nullptr;
}

// The names that could stand at `at` in `node`: the table's keys of a
// section and those the file holds, or the ids of the entries.
std::vector<std::string> names_at(const Place& at, const YAML::Node& node) {
  std::vector<std::string> out;
  if (at.kind == Place::Kind::section)
    if (const FormatSection* s = format_section(at.pattern))
      for (const FormatKey& k : s->keys) out.emplace_back(k.name);
  auto add = [&out](const std::string& name) {
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  };
  if (node.IsMap()) {
    for (const auto& kv : node)
      if (kv.first.IsScalar()) add(kv.first.Scalar());
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      const YAML::Node item = node[i];
      if (item.IsMap() && item["id"] && item["id"].IsScalar()) add(item["id"].Scalar());
    }
  }
  return out;
}

// "unknown key 'K' (did you mean 'K2'?)": part `i` of the key is not there;
// the suggestion replaces it by the nearest name there, and every later part
// that names a key of the table by the nearest key of its section.
std::string unknown_key(const std::vector<std::string>& parts, std::size_t i, const Place& at,
                        const YAML::Node& node) {
  const std::string key = joined(parts, 0, parts.size());
  const std::vector<std::string> names = names_at(at, node);
  const std::string best = closest_match(parts[i], names);
  if (best.empty()) {
    std::string list;
    for (std::size_t k = 0; k < names.size() && k < 12; ++k) list += (k ? ", " : "") + names[k];
    if (names.size() > 12) list += ", ...";
    const std::string where =
        i == 0 ? std::string("at the top level") : "under '" + joined(parts, 0, i) + "'";
    return "unknown key '" + key + "': no '" + parts[i] + "' " + where +
           (list.empty() ? std::string() : " (there: " + list + ")");
  }
  std::vector<std::string> fixed = parts;
  fixed[i] = best;
  Place p = enter(at, best);
  for (std::size_t k = i + 1; k < fixed.size() && p.kind == Place::Kind::section; ++k) {
    const std::string near = closest_match(fixed[k], names_at(p, YAML::Node()));
    if (!near.empty()) fixed[k] = near;
    p = enter(p, fixed[k]);
  }
  return "unknown key '" + key + "' (did you mean '" + joined(fixed, 0, fixed.size()) + "'?)";
}

}  // namespace

void apply_override(YAML::Node& root, const Override& o, Diagnostics& diags) {
  const std::string who = "--set " + o.key;
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    diags.error_at({}, who, "value '" + o.value + "' is not valid YAML: " + e.msg);
    return;
  }
  if (!value.IsDefined() || value.IsNull()) {
    diags.error_at({}, who, "empty value");
    return;
  }
  const std::vector<std::string> parts = split(o.key);
  YAML::Node node(YAML::NodeType::Undefined);
  node.reset(root);
  Place at;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const bool last = i + 1 == parts.size();
    YAML::Node next = part.empty() ? YAML::Node(YAML::NodeType::Undefined) : step(node, part);
    const FormatKey* k = table_key(at, part);
    // A key of the table the file omits (or leaves empty): a section is made,
    // a value set; entries of a list are never made up.
    const bool absent = !next.IsDefined() || (next.IsNull() && k);
    if (absent && k && node.IsMap() && last && k->kind == KeyKind::value) {
      node[part] = value;
      YAML::Node set = node[part];
      set.SetTag(std::string(kOverrideTag) + o.key);
      return;
    }
    if (absent && k && node.IsMap() && !last && k->kind == KeyKind::section) {
      node[part] = YAML::Node(YAML::NodeType::Map);
      next.reset(node[part]);
    } else if (absent && k && last) {
      diags.error_at({}, who,
                     "'" + o.key + "' is " +
                         (k->kind == KeyKind::entries ? "a list of entries" : "a map") +
                         ", not a single value");
      return;
    } else if (!next.IsDefined()) {
      diags.error_at({}, who, unknown_key(parts, i, at, node));
      return;
    }
    at = enter(at, part);
    node.reset(next);
  }
  if (!node.IsScalar()) {
    diags.error_at({}, who,
                   "'" + o.key + "' is not a single value (found a " +
                       std::string(node.IsMap()        ? "map"
                                   : node.IsSequence() ? "list"
                                                       : "null") +
                       ")");
    return;
  }
  // Assign through the node (yaml-cpp assignment writes into the document).
  node = value;
  // The new value has no place in the file: tag it so that a diagnostic
  // about it names the override instead of a line.
  node.SetTag(std::string(kOverrideTag) + o.key);
}

}  // namespace sitesim::activities::detail
