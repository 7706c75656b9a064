// The scenario format's keys (docs/scenario-format.md), section by section,
// in the order the loader's "allowed: ..." messages list them.
#include "format_keys.h"

#include "sitesim/activities/loader.h"

#include <algorithm>
#include <cstring>

namespace sitesim::activities::detail {
namespace {

constexpr KeyKind V = KeyKind::value;
constexpr KeyKind S = KeyKind::section;
constexpr KeyKind E = KeyKind::entries;
constexpr KeyKind O = KeyKind::open;

// A trip of a worker, or of an activity (which names its worker first).
const std::vector<FormatKey> kTripKeys{{"from", V, ""},    {"to", V, ""},    {"path", V, ""},
                                       {"depart", V, "0"}, {"every", V, ""}, {"start", V, "0"},
                                       {"until", V, ""}};

// Stationary work of a worker, or of an activity (which names its worker first).
const std::vector<FormatKey> kWorkAtKeys{{"point", V, ""},
                                         {"polygon", V, ""},
                                         {"from", V, "0"},
                                         {"until", V, ""},
                                         {"calendar", V, "site"}};

std::vector<FormatKey> activity_work_at_keys() {
  std::vector<FormatKey> keys{{"worker", V, ""}};
  keys.insert(keys.end(), kWorkAtKeys.begin(), kWorkAtKeys.end());
  return keys;
}

std::vector<FormatKey> activity_trip_keys() {
  std::vector<FormatKey> keys{{"worker", V, ""}};
  keys.insert(keys.end(), kTripKeys.begin(), kTripKeys.end());
  return keys;
}

}  // namespace

const std::vector<FormatSection>& format_sections() {
  static const std::vector<FormatSection> sections{
      {"",
       {{"sitesim", V, ""},
        {"name", V, ""},  // the file's stem
        {"description", V, ""},
        {"units", S, ""},
        {"site", S, ""},
        {"equipment", E, ""},
        {"machines", E, ""},
        {"resources", E, ""},
        {"fleets", E, ""},
        {"workers", E, ""},
        {"activities", E, ""},
        {"schedule", S, ""},
        {"planning", S, ""},
        {"run", S, ""},
        {"expect", O, ""},
        {"calendar", S, ""}}},
      {"units", {{"length", V, "m"}}},
      {"calendar",
       {{"start", V, ""},
        {"time_zone", V, ""},
        {"hours", S, ""},
        {"breaks", V, ""},
        {"holidays", V, ""}}},
      // A weekday not listed is off; no fallback, since a calendar needs its start first.
      {"calendar.hours",
       {{"mon", V, ""},
        {"tue", V, ""},
        {"wed", V, ""},
        {"thu", V, ""},
        {"fri", V, ""},
        {"sat", V, ""},
        {"sun", V, ""}}},
      {"schedule",
       {{"import", V, ""},
        {"format", V, ""},
        {"clock", V, ""},
        {"map", O, ""}}},  // clock: working when omitted; set only beside an import
      {"schedule.map.*",
       {{"work", S, ""},
        {"layout", S, ""},
        {"on_finish", S, ""},
        {"trips", E, ""},
        {"work_at", E, ""}}},
      {"site",
       {{"boundary", V, ""},
        {"points", O, ""},
        {"obstacles", E, ""},
        {"dxf", V, ""},
        {"layers", S, ""},
        {"scale", V, ""},  // from the drawing's $INSUNITS
        {"geo", S, ""},
        {"zones", E, ""},
        {"walkways", E, ""},
        {"roads", S, ""}}},
      {"site.roads", {{"points", O, ""}, {"lanes", V, ""}}},
      // A lane written as a map; a plain list of names is a two-way lane.
      {"site.roads.lanes.*",
       {{"points", V, ""}, {"one_way", V, ""}}},  // one_way: false when omitted
      {"site.zones.*", {{"id", V, ""}, {"polygon", V, ""}, {"speed_limit", V, ""}}},
      {"site.walkways.*",
       {{"id", V, ""}, {"polygon", V, ""}, {"polyline", V, ""}, {"width", V, ""}}},
      {"site.geo",
       {{"origin", V, ""},
        {"rotation", V,
         ""}}},  // rotation 90 when omitted; no fallback here: it is set only beside an origin
      {"site.layers", {{"boundary", V, ""}, {"obstacles", V, ""}, {"points", V, ""}}},
      {"site.obstacles.*",
       {{"id", V, ""},
        {"polygon", V, ""},
        {"rect", S, ""},
        {"initially", V, "present"},
        {"for", V, "all"}}},
      {"site.obstacles.*.rect", {{"min", V, ""}, {"max", V, ""}}},
      {"equipment.*",
       {{"id", V, ""},
        {"radius", V, ""},
        {"footprint", S, ""},
        {"speed", V, ""},
        {"route", V, ""},
        {"pattern", V, "once"},
        {"start", V, "0"},
        {"until", V, ""},
        {"dwell", V, "0"},
        {"breakdowns", S, ""},
        {"calendar", V, "site"},
        {"accel", V, ""},      // none: reaches its speed at once
        {"decel", V, ""},      // accel when omitted
        {"turn_rate", V, ""},  // none: turns at once
        {"reversing_zone", V, ""}}},
      {"equipment.*.breakdowns", {{"every", V, ""}, {"repair", V, ""}}},
      {"equipment.*.footprint", {{"length", V, ""}, {"width", V, ""}}},
      {"machines.*",
       {{"id", V, ""},
        {"excavator", S, ""},
        {"crane", S, ""},
        {"start", V, "0"},
        {"until", V, ""},
        {"loader", V, ""},
        {"calendar", V, "site"},
        {"slice_bound", V, "0.25"}}},
      {"machines.*.excavator",
       {{"base", V, ""},
        {"dig", V, ""},
        {"dump", V, ""},
        {"swing_rate", V, ""},
        {"dwell_dig", V, "0"},
        {"dwell_dump", V, "0"},
        {"tail_radius", V, ""},
        {"house_width", V, ""},
        {"reach", V, ""},
        {"boom_width", V, ""}}},
      {"machines.*.crane",
       {{"mast", V, ""},
        {"jib", V, ""},
        {"pick", V, ""},
        {"place", V, ""},
        {"slew_rate", V, ""},
        {"trolley_speed", V, ""},
        {"dwell_pick", V, "0"},
        {"dwell_place", V, "0"},
        {"load", S, ""},
        {"drop_radius", V, ""}}},
      {"machines.*.crane.load", {{"length", V, ""}, {"width", V, ""}, {"radius", V, ""}}},
      {"resources.*",
       {{"capacity", V, "1"}, {"at", V, ""}, {"approach", V, ""}, {"spacing", V, ""}}},
      {"fleets.*",
       {{"id", V, ""},
        {"count", V, ""},
        {"radius", V, ""},
        {"footprint", S, ""},
        {"speed", V, ""},
        {"start_at", V, ""},
        {"cycle", E, ""},
        {"breakdowns", S, ""},
        {"calendar", V, "site"},
        {"accel", V, ""},
        {"decel", V, ""},
        {"turn_rate", V, ""},
        {"reversing_zone", V, ""}}},
      {"fleets.*.cycle.*",
       {{"use", V, ""},
        {"duration", V, ""},
        {"travel", V, ""},
        {"reverse", V, ""},
        {"delay", V, ""},
        {"offsite", S, ""},
        {"speed", V, ""}}},
      {"fleets.*.cycle.*.offsite", {{"duration", V, ""}}},
      {"fleets.*.footprint", {{"length", V, ""}, {"width", V, ""}}},
      {"fleets.*.breakdowns", {{"every", V, ""}, {"repair", V, ""}}},
      {"workers.*",
       {{"id", V, ""}, {"radius", V, ""}, {"speed", V, ""}, {"trips", E, ""}, {"work_at", E, ""}}},
      {"workers.*.trips.*", kTripKeys},
      {"workers.*.work_at.*", kWorkAtKeys},
      {"activities.*",
       {{"id", V, ""},
        {"after", E, ""},
        {"duration", V, ""},
        {"work", S, ""},
        {"layout", S, ""},
        {"on_finish", S, ""},
        {"trips", E, ""},
        {"calendar", V, "site"},
        {"work_at", E, ""}}},
      {"activities.*.after.*", {{"id", V, ""}, {"lag", V, "0"}}},
      {"activities.*.work", {{"fleet", V, ""}, {"cycles", V, ""}}},
      {"activities.*.layout", {{"add", V, ""}, {"remove", V, ""}}},
      {"activities.*.on_finish", {{"add", V, ""}, {"remove", V, ""}}},
      {"activities.*.trips.*", activity_trip_keys()},
      {"activities.*.work_at.*", activity_work_at_keys()},
      {"planning",
       {{"sample_spacing", V, "2.0"},
        {"margin", V, "0.5"},
        {"alternatives", V, "5"},
        {"velocity", V, "exact"},
        {"safety_buffer", V, "1.0"},
        {"rank", V, ""},  // format 1: [conflicts, length]; format 2: [arrival]
        {"convexify", V, "false"},
        {"search", V, ""},                // format 1: paths; format 2: roadmap
        {"off_walkway_factor", V, ""}}},  // 1 when omitted; other values only with search: roadmap
      {"run",
       {{"seed", V, "42"},
        {"replications", V, "1"},
        {"horizon", V, "30d"},
        {"max_trips", V, "1000000"}}},
      {"expect.sweep", {{"set", V, ""}, {"replications", V, ""}, {"trends", E, ""}}},
      {"expect.sweep.trends.*",
       {{"metric", V, ""}, {"trend", V, ""}, {"spearman", V, ""}, {"over", V, ""}}},
  };
  return sections;
}

const FormatSection* format_section(const std::string& path) {
  const auto& all = format_sections();
  const auto it =
      std::find_if(all.begin(), all.end(), [&](const FormatSection& s) { return path == s.path; });
  return it == all.end() ? nullptr : &*it;
}

const FormatKey* format_key(const FormatSection& section, const std::string& name) {
  const auto it = std::find_if(section.keys.begin(), section.keys.end(),
                               [&](const FormatKey& k) { return name == k.name; });
  return it == section.keys.end() ? nullptr : &*it;
}

}  // namespace sitesim::activities::detail

namespace sitesim::activities {

std::vector<FormatKeyInfo> format_keys() {
  std::vector<FormatKeyInfo> out;
  for (const auto& s : detail::format_sections())
    for (const auto& k : s.keys)
      out.push_back({std::string(s.path) + (*s.path ? "." : "") + k.name,
                     k.kind == detail::KeyKind::value, k.fallback});
  return out;
}

}  // namespace sitesim::activities
