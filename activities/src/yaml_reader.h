#pragma once
// Typed reading of a yaml-cpp node tree with diagnostics: every problem is
// recorded with file, line, column (1-based) and key path, and reading goes on
// so that all errors of a file are reported together. Private to activities.

#include "sitesim/activities/diagnostics.h"
#include "sitesim/activities/scenario.h"

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <unordered_map>
#include <optional>
#include <string>
#include <vector>

namespace sitesim::activities::detail {

/// Tag prefix of values replaced by `--set KEY=VALUE` (see overrides.cpp).
inline constexpr const char* kOverrideTag = "!sitesim-set:";

/// What a quantity measures: a turning rate is an angle per second (an
/// excavator's swing, a crane's slew, a vehicle's turn in place).
enum class Dimension { length, speed, duration, acceleration, turning_rate };

/// A unit of the closed list: its dimension and its size in its SI unit
/// (metres, m/s, seconds, m/s^2, rad/s) as a ratio num / den (so that 7 km/h
/// is 7 * 1000 / 3600 and 1 deg/s is pi / 180).
struct UnitInfo {
  const char* name;
  Dimension dim;
  double num;
  double den;
};

/// The unit named `name` (`m`, `ft`; `m/s`, `km/h`, `mph`, `ft/s`; `s`, `min`,
/// `h`, `d`; `m/s^2`, `ft/s^2`; `deg/s`, `rad/s`), or null.
const UnitInfo* find_unit(const std::string& name);

/// `value` given in `unit` expressed in `to` (a unit of the same dimension).
double convert(double value, const UnitInfo& unit, const UnitInfo& to);

/// Splits `text` into a number and the unit after it (spaces between
/// allowed); none when the text does not start with a number.
std::optional<std::pair<double, std::string>> split_quantity(const std::string& text);

/// Collects diagnostics for one file.
class Diagnostics {
 public:
  explicit Diagnostics(std::string file) : file_(std::move(file)) {}
  void error(const YAML::Node& at, const std::string& path, const std::string& message);
  void warning(const YAML::Node& at, const std::string& path, const std::string& message);
  void error_at(SourceMark mark, const std::string& path, const std::string& message);
  void warning_at(SourceMark mark, const std::string& path, const std::string& message);
  const std::string& file() const { return file_; }
  /// The first kMaxDiagnostics in file order (line, column, then the order
  /// recorded), followed by "... and N more errors" when some were dropped.
  std::vector<Diagnostic> take();
  bool has_errors() const { return errors_ > 0; }

 private:
  struct Entry {
    std::size_t seq;
    Diagnostic d;
  };
  void add(Diagnostic d);
  void keep_first(std::size_t n);  ///< drops all but the first n in file order, counting them
  std::string file_;
  std::vector<Entry> kept_;
  std::size_t seq_ = 0;
  std::size_t errors_ = 0;
  std::size_t dropped_errors_ = 0;
  std::size_t dropped_warnings_ = 0;
};

/// 1-based mark of a node (0, 0 when the node has none).
SourceMark mark_of(const YAML::Node& node);

/// A node with its key path and the mark to blame when it is missing.
struct Field {
  // YAML::Node's operator= assigns through to the document; a Field rebinds.
  Field(YAML::Node n, std::string p, YAML::Node par) : node(n), path(std::move(p)), parent(par) {}
  Field(const Field&) = default;
  Field& operator=(const Field& o) {
    node.reset(o.node);
    path = o.path;
    parent.reset(o.parent);
    return *this;
  }
  YAML::Node node;
  std::string path;
  YAML::Node parent;  ///< blamed for a missing key
  bool present() const { return node.IsDefined() && !node.IsNull(); }
  const YAML::Node& blame() const { return node.IsDefined() ? node : parent; }
};

/// Short description of what a node is, for "found ..." messages.
std::string describe(const YAML::Node& node);

/// Reads values from one file, recording diagnostics; a failed read returns nullopt.
class Reader {
 public:
  explicit Reader(Diagnostics& diags) : d_(diags) {}
  Diagnostics& diags() { return d_; }

  /// A map's child; checks that `map` is a map with only `allowed` keys (did-you-mean for the rest).
  bool expect_map(const Field& f, std::initializer_list<const char*> allowed);
  bool expect_map(const Field& f, const std::vector<std::string>& allowed);
  /// Same, with the allowed keys of the format's section at `section`
  /// (`planning`, `fleets.*`: format_keys.cpp, the one table of the keys).
  bool expect_map(const Field& f, const char* section);
  Field child(const Field& map, const char* key) const;
  /// Records an error for every key that appears twice in the map `f`.
  void check_duplicate_keys(const Field& f);
  Field item(const Field& seq, std::size_t index) const;
  bool expect_sequence(const Field& f, std::size_t min_size = 0);
  /// Records "missing required key" against the parent when absent.
  bool require(const Field& f);

  std::optional<double> number(const Field& f);         ///< finite; 0 or 1e-12 <= |x| <= 1e12
  std::optional<std::int64_t> integer(const Field& f);  ///< whole number
  /// A whole number in [lo, hi] (the range of what it becomes: an int, a count, ...).
  std::optional<std::int64_t> integer(const Field& f, std::int64_t lo, std::int64_t hi);
  std::optional<std::string> string(const Field& f);  ///< non-empty scalar, valid UTF-8
  /// A string that follows the id rule (see id_defect).
  std::optional<std::string> id(const Field& f);
  /// Records an error at `at` when `name` breaks the id rule; false then.
  bool check_id(const YAML::Node& at, const std::string& path, const std::string& name);
  /// The closest of `candidates` (see closest_match), within a per-file budget
  /// of comparisons so that many unknown references against many ids stay linear.
  std::string hint(const std::string& word, const std::vector<std::string>& candidates);
  std::optional<double> duration(const Field& f);  ///< seconds, >= 0
  /// A length, speed, acceleration or turning rate (docs/scenario-format.md
  /// section 2.2): a plain number in units.length (per second, per second
  /// squared) or, for a turning rate, in degrees per second; or a number with
  /// a unit of the closed list (`1.5 m`, `7 km/h`, `3 ft/s^2`, `0.5 rad/s`),
  /// converted to that plain unit; a unit of another dimension (`speed: 3 s`)
  /// is an error.
  std::optional<double> quantity(const Field& f, Dimension dim);
  /// Metres per units.length (1 for m, 0.3048 for ft), set once the header is read.
  void set_length_unit(const std::string& unit) { length_unit_ = unit; }
  std::optional<Vec2> point(const Field& f, const Site* site);
  std::optional<Polygon> polygon(const Field& f, const Site* site);
  std::optional<Distribution> distribution(const Field& f);
  /// One of `choices` (did-you-mean otherwise).
  std::optional<std::string> choice(const Field& f, std::initializer_list<const char*> choices);

  /// Number checks that record an error naming the value.
  bool positive(const Field& f, double v);
  bool non_negative(const Field& f, double v);

 private:
  std::optional<Distribution> distribution_map(const Field& f);
  Diagnostics& d_;
  std::string length_unit_ = "m";
  std::size_t hint_budget_ = 2'000'000;  ///< candidates left to compare for hints
  // Name -> position of site.points, built on first use (lookups are per reference).
  const Site* indexed_site_ = nullptr;
  std::size_t indexed_points_ = 0;
  std::unordered_map<std::string, Vec2> point_index_;
  std::vector<std::string> point_names_;
};

/// Parses a duration string (`90s`, `15min`, `2h`, `3d`, or a plain number of
/// seconds); nullopt when malformed.
std::optional<double> parse_duration(const std::string& text);

/// A duration for messages: `1800 s`.
std::string fmt_seconds(double seconds);

/// Why `name` cannot be an id, or "" when it can: an id is valid UTF-8 without
/// control characters, does not start or end with whitespace, and holds none
/// of `.` `;` `,` `=`, which separate the parts of metric paths, the obstacle
/// lists of epochs.csv and the keys and values of `--set KEY=V1,V2`.
std::string id_defect(const std::string& name);

/// The first tab character in the indentation of a line (the whitespace
/// before its first other character) among lines 1..`up_to_line` of `text`
/// (1-based; a blank line or a comment line does not count): its mark, or
/// none. YAML indents with spaces only, and yaml-cpp's message for a tab
/// does not say so.
std::optional<SourceMark> tab_in_indentation(const std::string& text, int up_to_line);

/// The closest of `candidates` within a small edit distance, or "".
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace sitesim::activities::detail
