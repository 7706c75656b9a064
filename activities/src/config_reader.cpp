// Header keys (sitesim, name, description, units) and the planning, run and
// expect sections.
#include "scenario_parser.h"

#include "sitesim/activities/limits.h"
#include "sitesim/activities/metric_catalogue.h"

#include <algorithm>
#include <sstream>

namespace sitesim::activities::detail {
// The metric catalogue's groups and summary.json's header keys (metric_catalogue.h).
const std::vector<std::string> kSummaryRoots = summary_roots();

std::string clock_metric_defect(const std::string& metric) {
  // summary.json's clock fields are text beside a seconds figure (docs/cli.md);
  // an activity id may hold dots, so the path is matched at its two ends.
  std::string seconds;
  if (metric == "makespan.finish_clock") {
    seconds = "makespan";
  } else if (metric.starts_with("activities.")) {
    for (const char* field : {"start", "finish"}) {
      const std::string clock = std::string(".") + field + "_clock";
      if (metric.size() > 11 + clock.size() && metric.ends_with(clock))
        seconds = metric.substr(0, metric.size() - clock.size()) + "." + field;
    }
  }
  if (seconds.empty()) return "";
  return "'" + metric + "' is a wall-clock time (text, local site time), not a figure: expect '" +
         seconds + "' (seconds from the project start) instead";
}

void ScenarioParser::header(const Field& root) {
  const Field version = r_.child(root, "sitesim");
  if (r_.require(version)) {
    if (auto v = r_.integer(version)) {
      if (*v != 1 && *v != 2) {
        r_.diags().error(version.node, version.path,
                         "unsupported format version " + std::to_string(*v) +
                             " (this sitesim reads versions 1 and 2)");
      }
      sc_.version = static_cast<int>(*v);
      if (*v == 2) {  // format 2's defaults: route and timing searched together
        sc_.planning.search = SearchMode::roadmap;
        sc_.planning.rank = {RankKey::arrival};
      }
    }
  }
  if (const Field n = r_.child(root, "name"); n.present()) {
    if (auto v = r_.string(n)) sc_.name = *v;
  }
  if (const Field d = r_.child(root, "description"); d.present()) {
    if (d.node.IsScalar())
      sc_.description = d.node.Scalar();
    else
      r_.diags().error(d.node, d.path, "expected text, found " + describe(d.node));
  }
  if (const Field u = r_.child(root, "units"); u.present() && r_.expect_map(u, "units")) {
    if (const Field l = r_.child(u, "length"); l.present()) {
      // Plain numbers are in this unit and quantities with units convert to
      // it, so it is a unit of the closed list, not a free label.
      if (auto v = r_.string(l); v && (*v == "m" || *v == "ft")) {
        sc_.length_unit = *v;
        r_.set_length_unit(*v);
      } else if (v) {
        r_.diags().error(l.node, l.path,
                         "unsupported length unit '" + *v +
                             "': units.length is m or ft (plain numbers are in it); "
                             "convert the file's lengths and speeds to one of them, or write each "
                             "with its unit");
      }
    }
  }
}

void ScenarioParser::planning(const Field& f) {
  if (!r_.expect_map(f, "planning")) return;
  PlanningConfig& p = sc_.planning;
  if (const Field k = r_.child(f, "sample_spacing"); k.present()) {
    if (auto v = r_.quantity(k, Dimension::length); v && r_.positive(k, *v)) p.sample_spacing = *v;
  }
  for (auto [key, dest] :
       {std::pair{"margin", &p.margin}, std::pair{"safety_buffer", &p.safety_buffer}}) {
    if (const Field k = r_.child(f, key); k.present()) {
      if (auto v = r_.quantity(k, Dimension::length); v && r_.non_negative(k, *v)) *dest = *v;
    }
  }
  if (const Field k = r_.child(f, "alternatives"); k.present()) {
    if (auto v = r_.integer(k); v && r_.positive(k, double(*v))) {
      if (*v > 100)
        r_.diags().error(k.node, k.path, "must be at most 100 (got " + std::to_string(*v) + ")");
      else
        p.alternatives = static_cast<int>(*v);
    }
  }
  if (const Field k = r_.child(f, "velocity"); k.present()) {
    if (auto v = r_.choice(k, {"exact", "paper"}))
      p.velocity = *v == "exact" ? planning::PlanMode::exact : planning::PlanMode::paper;
  }
  if (const Field k = r_.child(f, "convexify"); k.present()) {
    if (auto v = r_.choice(k, {"true", "false"})) p.convexify = *v == "true";
  }
  if (const Field k = r_.child(f, "rank"); k.present() && r_.expect_sequence(k, 1)) {
    p.rank.clear();
    for (std::size_t i = 0; i < k.node.size(); ++i) {
      auto v = r_.choice(r_.item(k, i),
                         {"conflicts", "length", "arrival", "wait", "exposure", "clearance"});
      if (!v) continue;
      const RankKey key = *v == "conflicts"  ? RankKey::conflicts
                          : *v == "length"   ? RankKey::length
                          : *v == "arrival"  ? RankKey::arrival
                          : *v == "wait"     ? RankKey::wait
                          : *v == "exposure" ? RankKey::exposure
                                             : RankKey::clearance;
      p.rank.push_back(key);
    }
  }
  search_mode(f);
  if (const Field k = r_.child(f, "off_walkway_factor"); k.present()) {
    if (auto v = r_.number(k)) {
      if (*v < 1.0) {
        std::ostringstream m;
        m << "must be at least 1 (a route's length off the walkways counts this many times; got "
          << *v << ")";
        r_.diags().error(k.node, k.path, m.str());
      } else if (p.search != SearchMode::roadmap && *v != 1.0) {
        r_.diags().error(
            k.node, k.path,
            "needs search: roadmap (the walkway preference is a cost of the roadmap search)");
      } else {
        p.off_walkway_factor = *v;
      }
    }
  }
}

// `search: roadmap` plans route and timing together; the keys that rank given
// paths (velocity: paper, alternatives, a rank other than [arrival]) mean
// `paths`, and combining them with an explicit `search: roadmap` is an error.
void ScenarioParser::search_mode(const Field& f) {
  PlanningConfig& p = sc_.planning;
  std::vector<std::pair<Field, std::string>> path_keys;
  if (const Field k = r_.child(f, "velocity");
      k.present() && p.velocity == planning::PlanMode::paper)
    path_keys.emplace_back(k, "velocity: paper plans the given candidate paths");
  if (const Field k = r_.child(f, "alternatives"); k.present())
    path_keys.emplace_back(k, "alternatives counts the candidate paths of search: paths");
  if (const Field k = r_.child(f, "rank");
      k.present() && !(p.rank.size() == 1 && p.rank[0] == RankKey::arrival))
    path_keys.emplace_back(
        k, "a rank other than [arrival] ranks the candidate paths of search: paths");
  const Field k = r_.child(f, "search");
  if (!k.present()) {
    if (!path_keys.empty()) p.search = SearchMode::paths;
    return;
  }
  const auto v = r_.choice(k, {"roadmap", "paths"});
  if (!v) return;
  p.search = *v == "roadmap" ? SearchMode::roadmap : SearchMode::paths;
  if (p.search != SearchMode::roadmap) return;
  p.rank = {RankKey::arrival};
  for (const auto& [key, why] : path_keys)
    r_.diags().error(key.node, key.path,
                     "conflicts with search: roadmap (" + why + "; use search: paths)");
}

void ScenarioParser::run(const Field& f) {
  if (!r_.expect_map(f, "run")) return;
  if (const Field k = r_.child(f, "seed"); k.present()) {
    if (auto v = r_.integer(k); v && r_.non_negative(k, double(*v)))
      sc_.run.seed = static_cast<std::uint64_t>(*v);
  }
  if (const Field k = r_.child(f, "replications"); k.present()) {
    if (auto v = r_.integer(k); v && r_.positive(k, double(*v))) {
      if (*v > limits::kMaxReplications)
        r_.diags().error(k.node, k.path,
                         "must be at most " + std::to_string(limits::kMaxReplications) + " (got " +
                             std::to_string(*v) + ")");
      else
        sc_.run.replications = static_cast<int>(*v);
    }
  }
  if (const Field k = r_.child(f, "horizon"); k.present()) {
    if (auto v = r_.duration(k); v && r_.positive(k, *v)) sc_.run.horizon = *v;
  }
  if (const Field k = r_.child(f, "max_trips"); k.present()) {
    if (auto v = r_.integer(k); v && r_.positive(k, double(*v))) {
      if (*v > limits::kMaxMaxTrips)
        r_.diags().error(k.node, k.path,
                         "must be at most " + std::to_string(limits::kMaxMaxTrips) + " (got " +
                             std::to_string(*v) + ")");
      else
        sc_.run.max_trips = *v;
    }
  }
}

void ScenarioParser::expect(const Field& f) {
  if (!f.node.IsMap()) {
    r_.diags().error(f.node, f.path,
                     "expected a map of metric: expectation, found " + describe(f.node));
    return;
  }
  r_.check_duplicate_keys(f);
  for (const auto& kv : f.node) {
    const std::string metric = kv.first.IsScalar() ? kv.first.Scalar() : "";
    const Field ef{kv.second, f.path + "." + metric, f.node};
    if (metric == "sweep") {  // expectations over a sweep's variants, not a metric
      sweep_expect(ef);
      continue;
    }
    const std::string root = metric.substr(0, metric.find('.'));
    if (std::find(kSummaryRoots.begin(), kSummaryRoots.end(), root) == kSummaryRoots.end()) {
      std::string msg = "unknown metric '" + metric + "' (a path into summary.json";
      if (auto hint = closest_match(root, kSummaryRoots); !hint.empty())
        msg += "; did you mean '" + hint + "'?";
      r_.diags().error(kv.first, ef.path, msg + ")");
      continue;
    }
    if (const std::string defect = clock_metric_defect(metric); !defect.empty()) {
      r_.diags().error(kv.first, ef.path, defect);
      continue;
    }
    Expectation e;
    e.metric = metric;
    e.mark = mark_of(kv.first);
    if (ef.node.IsScalar() && (ef.node.Scalar() == "true" || ef.node.Scalar() == "false")) {
      e.value =
          ef.node.Scalar() == "true" ? 1.0 : 0.0;  // `finished: true` (a boolean reads as 1 or 0)
    } else if (ef.node.IsScalar()) {
      auto v = r_.number(ef);
      if (!v) continue;
      e.value = *v;
    } else if (ef.node.IsMap() && r_.child(ef, "approx").present()) {
      if (!r_.expect_map(ef, {"approx", "rel"})) continue;
      auto v = r_.number(r_.child(ef, "approx"));
      const Field rel = r_.child(ef, "rel");
      auto rv = rel.present() ? r_.number(rel) : std::optional<double>(1e-9);
      if (!v || !rv || !r_.non_negative(rel, *rv)) continue;
      e.kind = Expectation::Kind::approx;
      e.value = *v;
      e.rel = *rv;
    } else if (r_.expect_map(ef, {"min", "max", "approx", "rel"})) {
      e.kind = Expectation::Kind::range;
      const Field lo = r_.child(ef, "min"), hi = r_.child(ef, "max");
      if (!lo.present() && !hi.present()) {
        r_.diags().error(ef.node, ef.path, "expected a number, {min, max} or {approx, rel}");
        continue;
      }
      if (lo.present()) e.min = r_.number(lo);
      if (hi.present()) e.max = r_.number(hi);
      if ((lo.present() && !e.min) || (hi.present() && !e.max)) continue;
      if (e.min && e.max && *e.min > *e.max) {
        r_.diags().error(ef.node, ef.path, "min must not exceed max");
        continue;
      }
    } else {
      continue;
    }
    sc_.expect.push_back(e);
  }
}

}  // namespace sitesim::activities::detail
