#include "yaml_reader.h"

#include "format_keys.h"
#include "input_guard.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>
#include <tuple>
#include <unordered_set>

namespace sitesim::activities::detail {
namespace {

// Magnitudes above this are rejected: no site is a trillion units wide, and
// such values would overflow the planner's integer quantisation.
constexpr double kMaxMagnitude = 1e12;
// Nonzero magnitudes below this are rejected: no length or duration is that
// small, and products and means of such values would leave the normal range
// of doubles (subnormals do not survive the outputs' text round trip).
constexpr double kMinMagnitude = 1e-12;

bool too_small(double v) { return v != 0.0 && std::abs(v) < kMinMagnitude; }

std::string join_choices(std::initializer_list<const char*> choices) {
  std::string out;
  for (const char* c : choices) out += std::string(out.empty() ? "" : ", ") + c;
  return out;
}

std::string join_choices(const std::vector<std::string>& choices) {
  std::string out;
  for (const auto& c : choices) out += (out.empty() ? "" : ", ") + c;
  return out;
}

std::string quoted(const std::string& s) {
  std::string shown = s.size() > 40 ? s.substr(0, 37) + "..." : s;
  return "'" + shown + "'";
}

std::optional<double> to_double(const std::string& text) {
  std::string t = text;
  if (!t.empty() && t[0] == '+') t.erase(0, 1);
  double v = 0.0;
  auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || ptr != t.data() + t.size() || t.empty()) return std::nullopt;
  return v;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

namespace {
// "--set KEY" when the node's value came from an override, else "".
std::string override_of(const YAML::Node& at) {
  if (!at.IsDefined()) return {};
  const std::string& tag = at.Tag();
  return tag.rfind(kOverrideTag, 0) == 0 ? "--set " + tag.substr(std::string(kOverrideTag).size())
                                         : std::string();
}
}  // namespace

void Diagnostics::error(const YAML::Node& at, const std::string& path, const std::string& message) {
  const std::string set = override_of(at);
  if (!set.empty()) return error_at({}, path, message + " (from " + set + ")");
  error_at(mark_of(at), path, message);
}
void Diagnostics::warning(const YAML::Node& at, const std::string& path,
                          const std::string& message) {
  warning_at(mark_of(at), path, message);
}
void Diagnostics::error_at(SourceMark m, const std::string& path, const std::string& message) {
  add({Diagnostic::Severity::error, file_, m.line, m.column, path, message});
}
void Diagnostics::warning_at(SourceMark m, const std::string& path, const std::string& message) {
  add({Diagnostic::Severity::warning, file_, m.line, m.column, path, message});
}

void Diagnostics::add(Diagnostic d) {
  if (d.severity == Diagnostic::Severity::error) ++errors_;
  kept_.push_back({seq_++, std::move(d)});
  // Memory stays bounded however many problems a file has.
  if (kept_.size() >= 4 * kMaxDiagnostics) keep_first(kMaxDiagnostics);
}

void Diagnostics::keep_first(std::size_t n) {
  std::sort(kept_.begin(), kept_.end(), [](const Entry& a, const Entry& b) {
    return std::tie(a.d.line, a.d.column, a.seq) < std::tie(b.d.line, b.d.column, b.seq);
  });
  for (std::size_t i = n; i < kept_.size(); ++i)
    ++(kept_[i].d.severity == Diagnostic::Severity::error ? dropped_errors_ : dropped_warnings_);
  if (kept_.size() > n) kept_.erase(kept_.begin() + static_cast<std::ptrdiff_t>(n), kept_.end());
}

std::vector<Diagnostic> Diagnostics::take() {
  keep_first(kMaxDiagnostics);
  std::vector<Diagnostic> out;
  for (Entry& e : kept_) out.push_back(std::move(e.d));
  kept_.clear();
  if (dropped_errors_ + dropped_warnings_ > 0) {
    const auto count = [](std::size_t k, const char* what) {
      return std::to_string(k) + " more " + what + (k == 1 ? "" : "s");
    };
    std::string msg = "... and ";
    if (dropped_errors_ > 0) msg += count(dropped_errors_, "error");
    if (dropped_errors_ > 0 && dropped_warnings_ > 0) msg += " and ";
    if (dropped_warnings_ > 0) msg += count(dropped_warnings_, "warning");
    msg += " (only the first " + std::to_string(kMaxDiagnostics) +
           " diagnostics of a file are reported)";
    out.push_back(
        {dropped_errors_ > 0 ? Diagnostic::Severity::error : Diagnostic::Severity::warning, file_,
         0, 0, "", msg});
  }
  return out;
}

SourceMark mark_of(const YAML::Node& node) {
  if (!node.IsDefined()) return {};
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return {};
  return {m.line + 1, m.column + 1};  // yaml-cpp marks are 0-based
}

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined()) return "nothing";
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(node.size());
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Scalar:
      return quoted(node.Scalar());
    default:
      return "nothing";
  }
}

std::string fmt_seconds(double seconds) {
  std::ostringstream o;
  o << seconds << " s";
  return o.str();
}

std::optional<SourceMark> tab_in_indentation(const std::string& text, int up_to_line) {
  int line = 1;
  for (std::size_t begin = 0; begin < text.size() && line <= up_to_line; ++line) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::size_t content = text.find_first_not_of(" \t\r", begin);
    if (content < end && text[content] != '#') {
      const std::size_t tab = text.find('\t', begin);
      if (tab < content) return SourceMark{line, static_cast<int>(tab - begin) + 1};
    }
    begin = end + 1;
  }
  return std::nullopt;
}

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t gap =
        c.size() > word.size() ? c.size() - word.size() : word.size() - c.size();
    if (gap >= best_d) continue;  // the edit distance is at least the length difference
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

std::string Reader::hint(const std::string& word, const std::vector<std::string>& candidates) {
  if (candidates.size() > hint_budget_) return {};
  hint_budget_ -= candidates.size();
  return closest_match(word, candidates);
}

// yaml-cpp: looking up a missing key gives an invalid node whose accessors
// throw, and operator= on a Node assigns through it. Hand out a valid
// Undefined node instead, rebinding with reset().
Field Reader::child(const Field& map, const char* key) const {
  YAML::Node n(YAML::NodeType::Undefined);
  if (map.node.IsDefined() && map.node.IsMap()) {
    const YAML::Node& m = map.node;
    if (const YAML::Node v = m[key]; v.IsDefined()) n.reset(v);
  }
  return {n, map.path.empty() ? std::string(key) : map.path + "." + key, map.node};
}

Field Reader::item(const Field& seq, std::size_t index) const {
  YAML::Node n(YAML::NodeType::Undefined);
  if (seq.node.IsDefined() && seq.node.IsSequence() && index < seq.node.size()) {
    const YAML::Node& s = seq.node;
    n.reset(s[index]);
  }
  return {n, seq.path + "[" + std::to_string(index) + "]", seq.node};
}

bool Reader::require(const Field& f) {
  if (f.present()) return true;
  const auto dot = f.path.find_last_of('.');
  const std::string key = dot == std::string::npos ? f.path : f.path.substr(dot + 1);
  d_.error(f.blame(), f.path, "missing required key '" + key + "'");
  return false;
}

bool Reader::expect_map(const Field& f, std::initializer_list<const char*> allowed) {
  return expect_map(f, std::vector<std::string>(allowed.begin(), allowed.end()));
}

bool Reader::expect_map(const Field& f, const char* section) {
  const FormatSection* s = format_section(section);
  if (!s) {  // a reader naming a section the table lacks: a defect, shown at once by any test of that reader
    d_.error(f.blame(), f.path,
             std::string("internal error: no section '") + section + "' in the format's key table");
    return false;
  }
  std::vector<std::string> names;
  for (const FormatKey& k : s->keys) names.emplace_back(k.name);
  return expect_map(f, names);
}

bool Reader::expect_map(const Field& f, const std::vector<std::string>& names) {
  if (!f.node.IsDefined() || !f.node.IsMap()) {
    d_.error(f.blame(), f.path, "expected a map, found " + describe(f.node));
    return false;
  }
  check_duplicate_keys(f);
  for (const auto& kv : f.node) {
    if (!kv.first.IsScalar()) {
      d_.error(kv.first, f.path, "expected a key name, found " + describe(kv.first));
      continue;
    }
    const std::string key = kv.first.Scalar();
    if (std::find(names.begin(), names.end(), key) != names.end()) continue;
    std::string msg = "unknown key '" + key + "'";
    if (auto hint = closest_match(key, names); !hint.empty())
      msg += " (did you mean '" + hint + "'?)";
    else
      msg += " (allowed: " + join_choices(names) + ")";
    d_.error(kv.first, f.path.empty() ? key : f.path + "." + key, msg);
  }
  return true;
}

void Reader::check_duplicate_keys(const Field& f) {
  // yaml-cpp keeps every entry of a map, but lookups see only the first:
  // a repeated key would be silently ignored.
  std::unordered_set<std::string> seen;
  for (const auto& kv : f.node) {
    if (!kv.first.IsScalar()) continue;
    const std::string& key = kv.first.Scalar();
    if (!seen.insert(key).second) {
      d_.error(kv.first, f.path.empty() ? key : f.path + "." + key, "duplicate key '" + key + "'");
    }
  }
}

bool Reader::expect_sequence(const Field& f, std::size_t min_size) {
  if (!f.node.IsDefined() || !f.node.IsSequence()) {
    d_.error(f.blame(), f.path, "expected a list, found " + describe(f.node));
    return false;
  }
  if (f.node.size() < min_size) {
    d_.error(f.node, f.path,
             "expected at least " + std::to_string(min_size) + " entries, found " +
                 std::to_string(f.node.size()));
    return false;
  }
  return true;
}

std::optional<double> Reader::number(const Field& f) {
  if (!f.node.IsScalar()) {
    d_.error(f.blame(), f.path, "expected a number, found " + describe(f.node));
    return std::nullopt;
  }
  const std::string& s = f.node.Scalar();
  auto v = to_double(s);
  if (!v) {
    std::string low = s;
    std::transform(low.begin(), low.end(), low.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (low.find("nan") != std::string::npos || low.find("inf") != std::string::npos) {
      d_.error(f.node, f.path, "expected a finite number, found " + quoted(s));
    } else if (std::all_of(s.begin(), s.end(), [](char c) {
                 return std::isdigit(c) || c == '.' || c == 'e' || c == 'E' || c == '-' || c == '+';
               })) {
      d_.error(f.node, f.path, "number out of range: " + quoted(s));
    } else {
      d_.error(f.node, f.path, "expected a number, found " + quoted(s));
    }
    return std::nullopt;
  }
  if (!std::isfinite(*v) || std::abs(*v) > kMaxMagnitude) {
    d_.error(f.node, f.path, "number out of range (magnitude must not exceed 1e12): " + quoted(s));
    return std::nullopt;
  }
  if (too_small(*v)) {
    d_.error(
        f.node, f.path,
        "number out of range (a nonzero magnitude must be at least 1e-12; write 0 for zero): " +
            quoted(s));
    return std::nullopt;
  }
  return v;
}

std::optional<std::int64_t> Reader::integer(const Field& f) {
  auto v = number(f);
  if (!v) return std::nullopt;
  if (std::floor(*v) != *v) {
    d_.error(f.node, f.path, "expected a whole number, found " + quoted(f.node.Scalar()));
    return std::nullopt;
  }
  return static_cast<std::int64_t>(*v);
}

std::optional<std::int64_t> Reader::integer(const Field& f, std::int64_t lo, std::int64_t hi) {
  auto v = integer(f);
  if (!v) return std::nullopt;
  if (*v < lo) {
    const std::string got = " (got " + std::to_string(*v) + ")";
    d_.error(f.node, f.path,
             lo == 1   ? "must be positive" + got
             : lo == 0 ? "must not be negative" + got
                       : "must be at least " + std::to_string(lo) + got);
    return std::nullopt;
  }
  if (*v > hi) {
    d_.error(f.node, f.path,
             "must be at most " + std::to_string(hi) + " (got " + std::to_string(*v) + ")");
    return std::nullopt;
  }
  return v;
}

std::optional<std::string> Reader::string(const Field& f) {
  if (!f.node.IsScalar() || f.node.Scalar().empty()) {
    d_.error(f.blame(), f.path, "expected a non-empty string, found " + describe(f.node));
    return std::nullopt;
  }
  if (!valid_utf8(f.node.Scalar())) {  // a --set value; the file itself was checked as a whole
    d_.error(f.node, f.path, "expected UTF-8 text, found invalid UTF-8 bytes");
    return std::nullopt;
  }
  return f.node.Scalar();
}

std::optional<std::string> Reader::id(const Field& f) {
  auto v = string(f);
  if (!v || !check_id(f.node, f.path, *v)) return std::nullopt;
  return v;
}

bool Reader::check_id(const YAML::Node& at, const std::string& path, const std::string& name) {
  const std::string defect = id_defect(name);
  if (defect.empty()) return true;
  d_.error(at, path, defect);
  return false;
}

namespace {
bool is_space(char32_t c) {
  return c == 0x20 || c == 0xA0 || c == 0x1680 || (c >= 0x2000 && c <= 0x200B) || c == 0x2028 ||
         c == 0x2029 || c == 0x202F || c == 0x205F || c == 0x3000 || c == 0xFEFF;
}
// C0 and C1 controls, DEL, and the bidirectional overrides that reorder text on a terminal.
bool is_control(char32_t c) {
  return c < 0x20 || (c >= 0x7F && c <= 0x9F) || (c >= 0x202A && c <= 0x202E) ||
         (c >= 0x2066 && c <= 0x2069);
}
}  // namespace

std::string id_defect(const std::string& name) {
  if (name.empty()) return "an id must not be empty";
  const std::string rule = " (ids must not contain '.', ';', ',', '=' or control characters)";
  char32_t first = 0, last = 0;
  for (std::size_t i = 0; i < name.size();) {
    char32_t cp = 0;
    const std::size_t n = utf8_decode(name, i, cp);
    if (n == 0) return "an id must be UTF-8 text, found invalid UTF-8 bytes";
    if (is_control(cp)) {
      std::ostringstream m;
      m << "an id must not contain control characters (found U+" << std::hex << std::uppercase;
      m.width(4);
      m.fill('0');
      m << static_cast<std::uint32_t>(cp) << ")";
      return m.str();
    }
    if (cp == '.' || cp == ';' || cp == ',' || cp == '=')
      return "id " + quoted(name) + " must not contain '" + char(cp) + "'" + rule;
    if (i == 0) first = cp;
    last = cp;
    i += n;
  }
  if (is_space(first) || is_space(last))
    return "id " + quoted(name) + " must not start or end with whitespace";
  return {};
}

namespace {
constexpr UnitInfo kUnits[] = {
    {"m", Dimension::length, 1.0, 1.0},
    {"ft", Dimension::length, 0.3048, 1.0},
    {"m/s", Dimension::speed, 1.0, 1.0},
    {"km/h", Dimension::speed, 1000.0, 3600.0},
    {"mph", Dimension::speed, 1609.344, 3600.0},
    {"ft/s", Dimension::speed, 0.3048, 1.0},
    {"s", Dimension::duration, 1.0, 1.0},
    {"min", Dimension::duration, 60.0, 1.0},
    {"h", Dimension::duration, 3600.0, 1.0},
    {"d", Dimension::duration, 86400.0, 1.0},
    {"m/s^2", Dimension::acceleration, 1.0, 1.0},
    {"ft/s^2", Dimension::acceleration, 0.3048, 1.0},
    {"deg/s", Dimension::turning_rate, std::numbers::pi, 180.0},
    {"rad/s", Dimension::turning_rate, 1.0, 1.0},
};

const char* dimension_name(Dimension d) {
  switch (d) {
    case Dimension::length:
      return "length";
    case Dimension::speed:
      return "speed";
    case Dimension::duration:
      return "duration";
    case Dimension::acceleration:
      return "acceleration";
    case Dimension::turning_rate:
      return "turning rate";
  }
  return "";
}

// "a length", "an acceleration".
std::string with_article(Dimension d) {
  const std::string name = dimension_name(d);
  return (name.front() == 'a' ? "an " : "a ") + name;
}

// The unit a plain number of `dim` is in: the file's length unit (per second,
// per second squared), degrees per second for a turning rate.
std::string plain_unit(Dimension dim, const std::string& length_unit) {
  switch (dim) {
    case Dimension::speed:
      return length_unit + "/s";
    case Dimension::acceleration:
      return length_unit + "/s^2";
    case Dimension::turning_rate:
      return "deg/s";
    case Dimension::duration:
      return "s";
    case Dimension::length:
      break;
  }
  return length_unit;
}

// A word that could name a unit (`furlong`, `m/s^3`), as opposed to the tail
// of something that is no number at all (`0x1p2000`): letters and '/', with
// an optional power `^N` at the end.
bool unit_like(const std::string& s) {
  std::size_t i = 0;
  while (i < s.size() && (std::isalpha(static_cast<unsigned char>(s[i])) || s[i] == '/')) ++i;
  if (i == 0 || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  if (i < s.size() && s[i] == '^') {
    ++i;
    const std::size_t digits = i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    if (i == digits) return false;
  }
  return i == s.size();
}

std::string units_of(Dimension d) {
  std::string out;
  for (const UnitInfo& u : kUnits)
    if (u.dim == d) out += std::string(out.empty() ? "" : ", ") + u.name;
  return out;
}
}  // namespace

const UnitInfo* find_unit(const std::string& name) {
  for (const UnitInfo& u : kUnits)
    if (name == u.name) return &u;
  return nullptr;
}

double convert(double value, const UnitInfo& unit, const UnitInfo& to) {
  if (&unit == &to || (unit.num == to.num && unit.den == to.den)) return value;
  // In SI first (value * num / den), then into `to`.
  return value * unit.num / unit.den * to.den / to.num;
}

std::optional<std::pair<double, std::string>> split_quantity(const std::string& text) {
  std::size_t i = 0;
  while (i < text.size() &&
         (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.' || text[i] == 'e' ||
          text[i] == 'E' || text[i] == '+' || text[i] == '-')) {
    ++i;
  }
  auto value = to_double(text.substr(0, i));
  if (!value) return std::nullopt;
  std::string unit = text.substr(i);
  unit.erase(0, unit.find_first_not_of(' '));
  return std::pair{*value, unit};
}

std::optional<double> Reader::quantity(const Field& f, Dimension dim) {
  const std::string plain = plain_unit(dim, length_unit_);
  const std::string what = "expected " + with_article(dim) + " (a number in " + plain +
                           " or with a unit: " + units_of(dim) + ")";
  if (!f.node.IsScalar()) {
    d_.error(f.blame(), f.path, what + ", found " + describe(f.node));
    return std::nullopt;
  }
  const std::string& s = f.node.Scalar();
  const auto q = split_quantity(s);
  // A plain number (or text that is no number at all): number() says why.
  if (!q || q->second.empty() || s.find_first_not_of("0123456789.eE+- ") == std::string::npos)
    return number(f);
  const UnitInfo* unit = find_unit(q->second);
  // Not a word after the number (`0x1p2000`, a hex float): no unit at all, number() says why.
  if (!unit && !unit_like(q->second)) return number(f);
  if (!unit) {
    d_.error(f.node, f.path, what + ", found " + quoted(s) + " (unknown unit '" + q->second + "')");
    return std::nullopt;
  }
  if (unit->dim != dim) {
    d_.error(f.node, f.path, what + ", found " + with_article(unit->dim) + " " + quoted(s));
    return std::nullopt;
  }
  const UnitInfo* file_unit = find_unit(plain);
  const double v = file_unit ? convert(q->first, *unit, *file_unit) : q->first;
  if (!std::isfinite(v) || std::abs(v) > kMaxMagnitude || too_small(v)) {
    d_.error(f.node, f.path, std::string(dimension_name(dim)) + " out of range: " + quoted(s));
    return std::nullopt;
  }
  return v;
}

std::optional<double> parse_duration(const std::string& text) {
  // One split of number and unit for every quantity (split_quantity); a
  // plain number is seconds.
  const auto q = split_quantity(text);
  if (!q) return std::nullopt;
  if (q->second.empty()) return q->first;
  const UnitInfo* unit = find_unit(q->second);
  if (!unit || unit->dim != Dimension::duration) return std::nullopt;
  return q->first * unit->num / unit->den;
}

std::optional<double> Reader::duration(const Field& f) {
  if (!f.node.IsScalar()) {
    d_.error(f.blame(), f.path,
             "expected a duration (seconds or a string like '90s', '15min', '2h', '3d'), found " +
                 describe(f.node));
    return std::nullopt;
  }
  const std::string& s = f.node.Scalar();
  auto v = parse_duration(s);
  if (!v && s.find_first_not_of("0123456789.eE+-") == std::string::npos)
    return number(f);  // says why
  if (!v) {
    // A unit of another dimension (`5 m`) is named as such.
    const auto q = split_quantity(s);
    const UnitInfo* unit = q ? find_unit(q->second) : nullptr;
    d_.error(f.node, f.path,
             "expected a duration (seconds or a string like '90s', '15min', '2h', '3d'), found " +
                 (unit ? with_article(unit->dim) + " " : std::string()) + quoted(s));
    return std::nullopt;
  }
  if (!std::isfinite(*v) || std::abs(*v) > kMaxMagnitude) {
    d_.error(f.node, f.path, "duration out of range: " + quoted(s));
    return std::nullopt;
  }
  if (too_small(*v)) {
    d_.error(
        f.node, f.path,
        "duration out of range (a nonzero duration must be at least 1e-12 s; write 0 for zero): " +
            quoted(s));
    return std::nullopt;
  }
  if (*v < 0.0) {
    d_.error(f.node, f.path, "duration must not be negative (got " + s + ")");
    return std::nullopt;
  }
  return v;
}

std::optional<Vec2> Reader::point(const Field& f, const Site* site) {
  if (f.node.IsScalar() && site) {
    const std::string& name = f.node.Scalar();
    if (indexed_site_ != site || indexed_points_ != site->points.size()) {
      indexed_site_ = site;
      indexed_points_ = site->points.size();
      point_index_.clear();
      point_names_.clear();
      for (const auto& p : site->points) {
        point_index_.emplace(p.name, p.xy);
        point_names_.push_back(p.name);
      }
    }
    if (auto it = point_index_.find(name); it != point_index_.end()) return it->second;
    std::string msg = "unknown point '" + name + "'";
    if (auto h = hint(name, point_names_); !h.empty())
      msg += " (did you mean '" + h + "'?)";
    else
      msg += point_names_.empty() ? " (site.points is empty)" : " (not in site.points)";
    d_.error(f.node, f.path, msg);
    return std::nullopt;
  }
  if (!f.node.IsSequence() || f.node.size() != 2) {
    d_.error(f.blame(), f.path,
             std::string("expected a point [x, y]") + (site ? " or a name from site.points" : "") +
                 ", found " + describe(f.node));
    return std::nullopt;
  }
  auto x = number(item(f, 0));
  auto y = number(item(f, 1));
  if (!x || !y) return std::nullopt;
  return Vec2{*x, *y};
}

std::optional<Polygon> Reader::polygon(const Field& f, const Site* site) {
  if (!expect_sequence(f, 3)) return std::nullopt;
  Polygon poly;
  bool ok = true;
  for (std::size_t i = 0; i < f.node.size(); ++i) {
    auto p = point(item(f, i), site);
    if (p)
      poly.push_back(*p);
    else
      ok = false;
  }
  if (!ok) return std::nullopt;
  // The documented contract: a polygon is closed automatically, so a last
  // point repeating the first is an error, reported at that last point
  // when it is the polygon's only defect (else the defect says more).
  if (poly.size() >= 4 && poly.back() == poly.front() &&
      !planning::simple_polygon_defect(Polygon(poly.begin(), poly.end() - 1))) {
    const std::size_t last = poly.size() - 1;
    d_.error(item(f, last).node, f.path + "[" + std::to_string(last) + "]",
             "the last point repeats the first: a polygon is closed automatically, so drop it");
    return std::nullopt;
  }
  if (auto defect = planning::simple_polygon_defect(poly)) {
    d_.error(f.node, f.path, "expected a simple polygon, but it " + *defect);
    return std::nullopt;
  }
  return poly;
}

std::optional<std::string> Reader::choice(const Field& f,
                                          std::initializer_list<const char*> choices) {
  auto s = string(f);
  if (!s) return std::nullopt;
  for (const char* c : choices)
    if (*s == c) return s;
  std::string msg = "expected one of " + join_choices(choices) + ", found " + quoted(*s);
  if (auto hint = closest_match(*s, std::vector<std::string>(choices.begin(), choices.end()));
      !hint.empty())
    msg += " (did you mean '" + hint + "'?)";
  d_.error(f.node, f.path, msg);
  return std::nullopt;
}

bool Reader::positive(const Field& f, double v) {
  if (v > 0.0) return true;
  std::ostringstream m;
  m << "must be positive (got " << v << ")";
  d_.error(f.node, f.path, m.str());
  return false;
}

bool Reader::non_negative(const Field& f, double v) {
  if (v >= 0.0) return true;
  std::ostringstream m;
  m << "must not be negative (got " << v << ")";
  d_.error(f.node, f.path, m.str());
  return false;
}

}  // namespace sitesim::activities::detail
