// `--set KEY=VALUE`: any value key of the format can be set, also when the
// file omits it (its section is made), and the value the table says the
// loader takes for an omitted key is the one it takes; an unknown key names
// the nearest key.
#include "sitesim/activities/loader.h"

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <sstream>

namespace sitesim::activities {
namespace {

// Omits every key that has a fallback, so that each can be set.
const char* kOmitting = R"(sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
  obstacles:
    - {id: hut, rect: {min: [40, 40], max: [60, 60]}}
equipment:
  - {id: roller, radius: 1, speed: 1, route: [A, C]}
resources: {loader: {}}
fleets:
  - {id: trucks, count: 2, radius: 2, speed: 5, start_at: A, cycle: [{use: loader, duration: 60}, {travel: [A, C]}]}
machines:
  - id: exc
    excavator: {base: [20, 80], dig: 0, dump: 90, swing_rate: 30, tail_radius: 3, house_width: 3, reach: 9, boom_width: 1}
  - id: crane
    crane: {mast: [80, 20], jib: 30, pick: [70, 20], place: [80, 30], slew_rate: 6, trolley_speed: 0.5, load: {radius: 1}, drop_radius: 2}
workers:
  - id: w
    radius: 0.5
    speed: 1
    trips:
      - {from: A, to: B}
      - {from: A, to: B, every: 1h}
    work_at: [{point: B}]
activities:
  - id: dig
    work: {fleet: trucks, cycles: 3}
    trips:
      - {worker: w, from: C, to: A}
      - {worker: w, from: C, to: A, every: 30min}
    work_at: [{worker: w, point: C}]
  - {id: fill, duration: 1h, after: [{id: dig}]}
)";

std::string errors(const LoadResult& r) {
  std::string out;
  for (const auto& d : r.diagnostics) out += d.to_string() + "\n";
  return out;
}

template <class T>
std::string text(const T& v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

// A key of the table with a fallback: where it is set in the fixture, a
// value other than the fallback, and the field it lands in.
struct Case {
  std::string key;
  std::string other;
  std::function<std::string(const Scenario&)> field;
};

std::map<std::string, Case> cases() {
  using S = const Scenario&;
  const std::vector<std::pair<std::string, Case>> list{
      {"units.length", {"units.length", "ft", [](S s) { return s.length_unit; }}},
      {"site.obstacles.*.initially",
       {"site.obstacles.hut.initially", "absent",
        [](S s) { return text(s.site.obstacles[0].initially_present); }}},
      {"site.obstacles.*.for",
       {"site.obstacles.hut.for", "workers",
        [](S s) { return text(s.site.obstacles[0].workers_only); }}},
      {"workers.*.work_at.*.from",
       {"workers.w.work_at.0.from", "60", [](S s) { return text(s.workers[0].work_at[0].from); }}},
      {"activities.*.work_at.*.from",
       {"activities.dig.work_at.0.from", "60",
        [](S s) { return text(s.activities[0].work_at[0].work.from); }}},
      {"workers.*.work_at.*.calendar",
       {"workers.w.work_at.0.calendar", "none",
        [](S s) { return text(s.workers[0].work_at[0].on_calendar); }}},
      {"activities.*.work_at.*.calendar",
       {"activities.dig.work_at.0.calendar", "none",
        [](S s) { return text(s.activities[0].work_at[0].work.on_calendar); }}},
      {"equipment.*.pattern",
       {"equipment.roller.pattern", "loop", [](S s) { return text(int(s.equipment[0].pattern)); }}},
      {"equipment.*.start",
       {"equipment.roller.start", "10", [](S s) { return text(s.equipment[0].start); }}},
      {"equipment.*.dwell",
       {"equipment.roller.dwell", "5", [](S s) { return text(s.equipment[0].dwell); }}},
      {"machines.*.start",
       {"machines.exc.start", "10", [](S s) { return text(s.machines[0].start); }}},
      {"machines.*.slice_bound",
       {"machines.exc.slice_bound", "0.5", [](S s) { return text(s.machines[0].slice_bound); }}},
      {"machines.*.excavator.dwell_dig",
       {"machines.exc.excavator.dwell_dig", "5",
        [](S s) { return text(s.machines[0].excavator.dwell_dig); }}},
      {"machines.*.excavator.dwell_dump",
       {"machines.exc.excavator.dwell_dump", "5",
        [](S s) { return text(s.machines[0].excavator.dwell_dump); }}},
      {"machines.*.crane.dwell_pick",
       {"machines.crane.crane.dwell_pick", "5",
        [](S s) { return text(s.machines[1].tower.dwell_pick); }}},
      {"machines.*.crane.dwell_place",
       {"machines.crane.crane.dwell_place", "5",
        [](S s) { return text(s.machines[1].tower.dwell_place); }}},
      {"resources.*.capacity",
       {"resources.loader.capacity", "3", [](S s) { return text(s.resources[0].capacity); }}},
      {"workers.*.trips.*.depart",
       {"workers.w.trips.0.depart", "60", [](S s) { return text(s.workers[0].trips[0].depart); }}},
      {"workers.*.trips.*.start",
       {"workers.w.trips.1.start", "60", [](S s) { return text(s.workers[0].trips[1].start); }}},
      {"activities.*.after.*.lag",
       {"activities.fill.after.0.lag", "10min",
        [](S s) { return text(s.activities[1].after[0].lag); }}},
      {"activities.*.trips.*.depart",
       {"activities.dig.trips.0.depart", "60",
        [](S s) { return text(s.activities[0].trips[0].trip.depart); }}},
      {"activities.*.trips.*.start",
       {"activities.dig.trips.1.start", "60",
        [](S s) { return text(s.activities[0].trips[1].trip.start); }}},
      {"planning.sample_spacing",
       {"planning.sample_spacing", "3", [](S s) { return text(s.planning.sample_spacing); }}},
      {"planning.margin", {"planning.margin", "0.25", [](S s) { return text(s.planning.margin); }}},
      {"planning.alternatives",
       {"planning.alternatives", "2", [](S s) { return text(s.planning.alternatives); }}},
      {"planning.velocity",
       {"planning.velocity", "paper", [](S s) { return text(int(s.planning.velocity)); }}},
      {"planning.safety_buffer",
       {"planning.safety_buffer", "2", [](S s) { return text(s.planning.safety_buffer); }}},
      {"planning.convexify",
       {"planning.convexify", "true", [](S s) { return text(s.planning.convexify); }}},
      {"run.seed", {"run.seed", "7", [](S s) { return text(s.run.seed); }}},
      {"run.replications", {"run.replications", "4", [](S s) { return text(s.run.replications); }}},
      {"run.horizon", {"run.horizon", "2d", [](S s) { return text(s.run.horizon); }}},
      {"run.max_trips", {"run.max_trips", "5000", [](S s) { return text(s.run.max_trips); }}},
      {"equipment.*.calendar",
       {"equipment.roller.calendar", "none", [](S s) { return text(s.equipment[0].on_calendar); }}},
      {"fleets.*.calendar",
       {"fleets.trucks.calendar", "none", [](S s) { return text(s.fleets[0].on_calendar); }}},
      {"machines.*.calendar",
       {"machines.exc.calendar", "none", [](S s) { return text(s.machines[0].on_calendar); }}},
      {"activities.*.calendar",
       {"activities.dig.calendar", "none", [](S s) { return text(s.activities[0].on_calendar); }}},
  };
  return {list.begin(), list.end()};
}

TEST(Overrides, EveryFallbackOfTheKeyTableIsWhatTheLoaderTakesWhenTheKeyIsOmitted) {
  const LoadResult base = load_scenario_text(kOmitting, "o.yaml");
  ASSERT_TRUE(base.scenario) << errors(base);
  const auto all = cases();
  int checked = 0;
  for (const FormatKeyInfo& k : format_keys()) {
    if (k.fallback.empty()) continue;
    const auto c = all.find(k.path);
    ASSERT_NE(c, all.end()) << k.path
                            << " has a fallback in the key table but no case here: add one";
    ASSERT_TRUE(k.is_value) << k.path;
    const LoadResult same = load_scenario_text(kOmitting, "o.yaml", {{c->second.key, k.fallback}});
    const LoadResult other =
        load_scenario_text(kOmitting, "o.yaml", {{c->second.key, c->second.other}});
    ASSERT_TRUE(same.scenario) << k.path << "\n" << errors(same);
    ASSERT_TRUE(other.scenario) << k.path << "\n" << errors(other);
    EXPECT_EQ(c->second.field(*same.scenario), c->second.field(*base.scenario))
        << k.path << " = " << k.fallback;
    // The field read is the key's: another value shows there.
    EXPECT_NE(c->second.field(*other.scenario), c->second.field(*base.scenario)) << k.path;
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(all.size()));
}

TEST(Overrides, SetsAKeyWhoseSectionTheFileOmits) {
  const LoadResult r = load_scenario_text(
      kOmitting, "o.yaml",
      {{"planning.velocity", "paper"}, {"run.horizon", "2h"}, {"units.length", "ft"}});
  ASSERT_TRUE(r.scenario) << errors(r);
  EXPECT_EQ(r.scenario->planning.velocity, planning::PlanMode::paper);
  EXPECT_EQ(r.scenario->run.horizon, 7200.0);
  EXPECT_EQ(r.scenario->length_unit, "ft");
  // A section present but empty (`planning:`) is filled the same way.
  const LoadResult e = load_scenario_text(std::string(kOmitting) + "planning:\n", "o.yaml",
                                          {{"planning.margin", "0"}});
  ASSERT_TRUE(e.scenario) << errors(e);
  EXPECT_EQ(e.scenario->planning.margin, 0.0);
}

TEST(Overrides, ABadValueForAnOmittedKeyIsReportedAgainstTheOverride) {
  const LoadResult r = load_scenario_text(kOmitting, "o.yaml", {{"planning.velocity", "fast"}});
  ASSERT_FALSE(r.scenario);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].to_string(),
            "o.yaml: error: planning.velocity: expected one of exact, paper, found 'fast' (from "
            "--set planning.velocity)");
}

struct Unknown {
  std::string key;
  std::string message;
};

class OverridesUnknownKey : public ::testing::TestWithParam<Unknown> {};

TEST_P(OverridesUnknownKey, NamesTheNearestKey) {
  const LoadResult r = load_scenario_text(kOmitting, "o.yaml", {{GetParam().key, "1"}});
  ASSERT_FALSE(r.scenario);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].to_string(),
            "o.yaml: error: --set " + GetParam().key + ": " + GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, OverridesUnknownKey,
    ::testing::Values(
        Unknown{"planing.velocity",
                "unknown key 'planing.velocity' (did you mean 'planning.velocity'?)"},
        Unknown{"planning.velocty",
                "unknown key 'planning.velocty' (did you mean 'planning.velocity'?)"},
        Unknown{"planing.velocty",
                "unknown key 'planing.velocty' (did you mean 'planning.velocity'?)"},
        Unknown{"fleets.truck.count",
                "unknown key 'fleets.truck.count' (did you mean 'fleets.trucks.count'?)"},
        Unknown{"fleets.trucks.cuont",
                "unknown key 'fleets.trucks.cuont' (did you mean 'fleets.trucks.count'?)"},
        Unknown{"equipment.roller.dwel",
                "unknown key 'equipment.roller.dwel' (did you mean 'equipment.roller.dwell'?)"},
        // Entries are never made up: a fleet that the file does not define is unknown.
        Unknown{"fleets.dozers.count",
                "unknown key 'fleets.dozers.count': no 'dozers' under 'fleets' (there: trucks)"},
        Unknown{"workers.w.trips.5.depart",
                "unknown key 'workers.w.trips.5.depart': no '5' under 'workers.w.trips'"},
        Unknown{"zzz",
                "unknown key 'zzz': no 'zzz' at the top level (there: sitesim, name, description, "
                "units, site, "
                "equipment, machines, resources, fleets, workers, activities, schedule, ...)"},
        Unknown{"planning..margin",
                "unknown key 'planning..margin': no '' under 'planning' (there: sample_spacing, "
                "margin, alternatives, velocity, safety_buffer, rank, convexify, search, "
                "off_walkway_factor)"},
        Unknown{"planning", "'planning' is a map, not a single value"},
        Unknown{"fleets", "'fleets' is not a single value (found a list)"},
        Unknown{"workers.w.trips", "'workers.w.trips' is not a single value (found a list)"},
        Unknown{"activities.fill.trips",
                "'activities.fill.trips' is a list of entries, not a single value"}));

}  // namespace
}  // namespace sitesim::activities
