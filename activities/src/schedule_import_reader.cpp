// schedule.import: the activities of a schedule exported by MS Project
// (MSPDI) or Primavera P6, with the scenario's map attaching work, layout
// effects and trips to them (docs/scenario-format.md, section 9.6).
#include "schedule_import.h"
#include "scenario_parser.h"

#include <filesystem>
#include <unordered_map>

namespace sitesim::activities::detail {

void ScenarioParser::schedule(const Field& f) {
  if (!r_.expect_map(f, "schedule")) return;
  const Field imp = r_.child(f, "import"), fmt = r_.child(f, "format"), clk = r_.child(f, "clock");
  const Field map = r_.child(f, "map");
  auto name = r_.require(imp) ? r_.string(imp) : std::nullopt;
  auto format = r_.require(fmt) ? r_.choice(fmt, {"mspdi", "p6"}) : std::nullopt;
  bool ok = true, days = false;
  if (clk.present()) {
    auto c = r_.choice(clk, {"working", "days"});
    ok = c.has_value();
    days = c && *c == "days";
    // clock: days already spreads the working hours over whole days.
    if (days && sc_.calendar) {
      r_.diags().error(clk.node, clk.path,
                       "'clock: days' folds working time into days, which the top-level 'calendar' "
                       "already models; "
                       "use 'clock: working' with a calendar");
      ok = false;
    }
  }
  if (map.present() && !map.node.IsMap()) {
    r_.diags().error(map.node, map.path,
                     "expected a map of activity id: {work, layout, on_finish, trips}, found " +
                         describe(map.node));
    ok = false;
  }
  if (!name || !format || !ok) return;
  namespace fs = std::filesystem;
  const fs::path path =
      fs::path(*name).is_absolute() ? fs::path(*name) : fs::path(sc_.file).parent_path() / *name;
  std::string error;
  auto doc = read_xml(path.string(), error);
  if (!doc) {
    r_.diags().error(imp.node, imp.path, *name + ": " + error);
    return;
  }
  sc_.inputs.push_back(path.string());
  auto plan = *format == "mspdi" ? read_mspdi(**doc, error) : read_p6(**doc, error);
  if (!plan) {
    r_.diags().error(imp.node, imp.path, *name + ": " + error);
    return;
  }
  imported_activities(map, imp, *name, *plan, days);
}

void ScenarioParser::imported_activities(const Field& map, const Field& imp,
                                         const std::string& name, const ImportedSchedule& plan,
                                         bool days) {
  const auto fail = [&](int line, const std::string& msg) {
    r_.diags().error(imp.node, imp.path,
                     name + ": " + (line > 0 ? "line " + std::to_string(line) + ": " : "") + msg);
  };
  IdList& ids = ids_["activity"];
  std::unordered_map<std::string, int> line_of;
  for (const ImportedActivity& a : plan.activities) {
    if (const std::string defect = id_defect(a.id); !defect.empty()) {
      fail(a.line, "activity id: " + defect);
      continue;
    }
    if (!ids.add(a.id)) {
      fail(a.line, "duplicate activity id '" + a.id + "' (also at line " +
                       std::to_string(line_of[a.id]) + ")");
      continue;
    }
    line_of[a.id] = a.line;
    imported_lines_[a.id] = a.line;
  }
  std::unordered_map<std::string, int> summaries(plan.summaries.begin(), plan.summaries.end());
  std::unordered_map<std::string, Field> extra;  // id -> its map entry
  if (map.present()) {
    r_.check_duplicate_keys(map);
    for (const auto& kv : map.node) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "";
      const Field entry{kv.second, map.path + "." + key, map.node};
      if (ids.has(key)) {
        extra.emplace(key, entry);
        imported_entries_.emplace(key, entry);
        continue;
      }
      std::string msg;
      if (auto s = summaries.find(key); s != summaries.end()) {
        msg = "'" + key + "' is a summary task of " + name + " (line " + std::to_string(s->second) +
              "): it is not simulated; map the tasks below it";
      } else {
        msg = "unknown activity '" + key + "': no activity of " + name + " has this id";
        if (auto h = r_.hint(key, ids.names); !h.empty()) msg += " (did you mean '" + h + "'?)";
      }
      r_.diags().error(kv.first, entry.path, msg);
    }
  }
  // A working day of the activity's calendar takes 24 h with clock: days.
  const auto on_clock = [&](double working_s, double hours_per_day) {
    return days ? working_s * 24.0 / hours_per_day : working_s;
  };
  std::unordered_map<std::string, bool> placed;
  for (const ImportedActivity& ia : plan.activities) {
    if (!line_of.count(ia.id) || placed[ia.id]) continue;  // a bad or repeated id, reported above
    placed[ia.id] = true;
    Activity a;
    a.id = ia.id;
    a.mark = mark_of(imp.node);
    bool ok = true;
    for (const ImportedLink& l : ia.after) {
      const double lag = on_clock(l.lag, l.lag_hours_per_day);
      if (lag > 1e12) {
        fail(ia.line, "activity " + ia.id + ": the lag after " + l.id + " is beyond 1e12 s");
        ok = false;
      }
      a.after.push_back({l.id, lag});
    }
    const double d = on_clock(ia.duration, ia.hours_per_day);
    if (d > 1e12 || (d > 0.0 && d < 1e-12)) {
      fail(ia.line, "activity " + ia.id + ": its duration (" + fmt_seconds(d) +
                        ") is outside 0 or 1e-12 to 1e12 s");
      ok = false;
    }
    if (auto it = extra.find(ia.id); it != extra.end()) {
      const Field& e = it->second;
      if (!r_.expect_map(e, "schedule.map.*")) continue;
      if (const Field w = r_.child(e, "work"); w.present()) {
        a.work = fleet_work(w);  // the fleet's cycles decide the duration, not the file's
        ok = ok && a.work.has_value();
      } else {
        a.duration = Distribution::fixed(d);
      }
      ok = activity_effects(e, a) && ok;
    } else {
      a.duration = Distribution::fixed(d);
    }
    if (ok) sc_.activities.push_back(std::move(a));
  }
  check_cycles(imp, name + ": ");
}

}  // namespace sitesim::activities::detail
