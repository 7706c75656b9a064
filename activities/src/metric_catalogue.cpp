#include "sitesim/activities/metric_catalogue.h"

#include <array>
#include <cmath>
#include <limits>
#include <set>

namespace sitesim::activities {
namespace {

// NaN marks a figure that does not exist in a replication (summarise_present
// leaves it out); no output ever prints it.
constexpr double kAbsent = std::numeric_limits<double>::quiet_NaN();

using IM = IntervalMethod;
using SF = SummaryForm;

double mean_wait(const TripTally& t) { return t.planned > 0 ? t.total_wait / t.planned : 0.0; }

// Hazard events (conflicts, unreachable and past-horizon trips of the run)
// are counts whose t-interval would reach below 0 when they are rare: poisson.
// Fractions of time are clipped to [0, 1], other figures at 0 (docs/cli.md, "95% intervals").
std::vector<MetricGroup> make_groups() {
  std::vector<MetricGroup> g;
  g.push_back(
      {"finished_fraction",
       MetricScope::run,
       1,
       {{"", "share", IM::wilson, [](const MetricInput& in) { return in.rep.finished ? 1.0 : 0.0; },
         SF::mean_only, false, 2}}});
  // A cut replication has no makespan: the horizon is not a finish time.
  g.push_back({"makespan",
               MetricScope::run,
               0,
               {{"", "s", IM::t_positive,
                 [](const MetricInput& in) { return in.rep.finished ? in.rep.makespan : kAbsent; },
                 SF::spread, false, 1}}});
  g.push_back(
      {"activities",
       MetricScope::activity,
       6,
       {{"start", "s", IM::t_positive,
         [](const MetricInput& in) { return in.activity->started ? in.activity->start : kAbsent; }},
        {"finish", "s", IM::t_positive, [](const MetricInput& in) {
           return in.activity->finished ? in.activity->finish : kAbsent;
         }}}});
  g.push_back({"fleets",
               MetricScope::fleet,
               4,
               {{"count", "count", IM::t_positive,
                 [](const MetricInput& in) { return static_cast<double>(in.fleet->count); }},
                {"cycles", "count", IM::t_positive,
                 [](const MetricInput& in) { return static_cast<double>(in.fleet->cycles); }},
                // A fleet that never worked (its activity not reached) has no utilisation.
                {"utilization", "fraction", IM::t_unit,
                 [](const MetricInput& in) {
                   return in.fleet->worked > 0.0 ? in.fleet->utilization : kAbsent;
                 }},
                {"breakdowns", "count", IM::t_positive,
                 [](const MetricInput& in) { return static_cast<double>(in.fleet->breakdowns); },
                 SF::mean_ci, true},
                {"repair_time", "s", IM::t_positive,
                 [](const MetricInput& in) { return in.fleet->repair_time; }, SF::mean_ci, true}}});
  g.push_back(
      {"equipment",
       MetricScope::equipment,
       7,
       {{"breakdowns", "count", IM::t_positive,
         [](const MetricInput& in) { return static_cast<double>(in.equipment->breakdowns); }},
        {"repair_time", "s", IM::t_positive,
         [](const MetricInput& in) { return in.equipment->repair_time; }}},
       true});
  g.push_back({"resources",
               MetricScope::resource,
               5,
               {{"utilization", "fraction", IM::t_unit,
                 [](const MetricInput& in) { return in.resource->utilization; }},
                {"mean_queue", "count", IM::t_positive,
                 [](const MetricInput& in) { return in.resource->mean_queue; }},
                // No request granted: no wait.
                {"mean_wait", "s", IM::t_positive, [](const MetricInput& in) {
                   return in.resource->grants > 0 ? in.resource->mean_wait : kAbsent;
                 }}}});
  g.push_back(
      {"trips",
       MetricScope::run,
       3,
       {{"count", "count", IM::t_positive,
         [](const MetricInput& in) { return static_cast<double>(in.all_trips.trips); }, SF::mean_ci,
         false, 3},
        {"unreachable", "count", IM::poisson,
         [](const MetricInput& in) { return static_cast<double>(in.all_trips.unreachable); },
         SF::mean_ci, false, 4},
        {"past_horizon", "count", IM::poisson,
         [](const MetricInput& in) { return static_cast<double>(in.all_trips.past_horizon); }},
        {"mean_wait", "s", IM::t_positive,
         [](const MetricInput& in) { return mean_wait(in.all_trips); }, SF::mean_ci, false, 5},
        {"total_wait", "s", IM::t_positive,
         [](const MetricInput& in) { return in.all_trips.total_wait; }, SF::mean_ci, false, 6}}});
  g.push_back(
      {"conflicts",
       MetricScope::run,
       2,
       {{"naive", "count", IM::poisson,
         [](const MetricInput& in) { return static_cast<double>(in.all_trips.naive_conflicts); },
         SF::mean_ci, false, 7},
        {"residual", "count", IM::poisson,
         [](const MetricInput& in) { return static_cast<double>(in.all_trips.residual_conflicts); },
         SF::mean_ci, false, 8},
        {"exposure", "s", IM::t_positive,
         [](const MetricInput& in) { return in.all_trips.exposure; }, SF::mean_ci, false, 9}}});
  // Per worker: every worker of the scenario has them, with or without trips.
  g.push_back(
      {"workers",
       MetricScope::worker,
       7,
       {{"trips", "count", IM::t_positive,
         [](const MetricInput& in) { return static_cast<double>(in.worker->trips); }},
        {"unreachable", "count", IM::t_positive,
         [](const MetricInput& in) { return static_cast<double>(in.worker->unreachable); }},
        {"unavoidable", "count", IM::t_positive,
         [](const MetricInput& in) { return static_cast<double>(in.worker->unavoidable); }},
        {"mean_wait", "s", IM::t_positive,
         [](const MetricInput& in) { return mean_wait(*in.worker); }},
        {"total_wait", "s", IM::t_positive,
         [](const MetricInput& in) { return in.worker->total_wait; }},
        {"conflicts", "count", IM::t_positive,
         [](const MetricInput& in) { return static_cast<double>(in.worker->residual_conflicts); }},
        {"exposure", "s", IM::t_positive,
         [](const MetricInput& in) { return in.worker->exposure; }},
        // Absent without a conflict in the executed plans.
        {"min_separation", "length", IM::t_positive,
         [](const MetricInput& in) { return in.worker->min_separation; }},
        // Only for workers with stationary work in the scenario (other summaries keep their bytes).
        {"stations", "count", IM::t_positive,
         [](const MetricInput& in) { return static_cast<double>(in.worker->stations); },
         SF::mean_ci, true},
        {"station_exposure", "s", IM::t_positive,
         [](const MetricInput& in) { return in.worker->station_exposure; }, SF::mean_ci, true}}});
  return g;
}

constexpr std::array<std::string_view, 3> kHeaderKeys{"replications", "seed", "finished"};

void count_trip(TripTally& f, const TripRecord& t) {
  ++f.trips;
  if (t.status == planning::PlanStatus::unreachable) {
    ++f.unreachable;
    return;
  }
  ++f.planned;
  f.unavoidable += t.status == planning::PlanStatus::unavoidable ? 1 : 0;
  f.past_horizon += t.reason == "past_horizon" ? 1 : 0;
  f.total_wait += t.wait;
  f.exposure += t.exposure;
  f.naive_conflicts += t.naive_conflicts;
  f.residual_conflicts += t.residual_conflicts;
}

// Workers with stationary work in the scenario, their own or an activity's.
std::set<std::string> workers_with_stations(const Scenario& sc) {
  std::set<std::string> out;
  for (const auto& w : sc.workers)
    if (!w.work_at.empty()) out.insert(w.id);
  for (const auto& a : sc.activities)
    for (const auto& x : a.work_at) out.insert(x.worker);
  return out;
}

const MetricGroup* find_group(std::string_view name) {
  for (const MetricGroup& g : metric_groups())
    if (g.name == name) return &g;
  return nullptr;
}

const MetricDef* find_figure(const MetricGroup& g, std::string_view field) {
  for (const MetricDef& m : g.figures)
    if (m.field == field) return &m;
  return nullptr;
}

}  // namespace

const std::vector<MetricGroup>& metric_groups() {
  static const std::vector<MetricGroup> groups = make_groups();
  return groups;
}

std::span<const std::string_view> summary_header_keys() { return kHeaderKeys; }

std::vector<std::string> summary_roots() {
  std::vector<std::string> out;
  for (const MetricGroup& g : metric_groups()) out.emplace_back(g.name);
  for (std::string_view k : kHeaderKeys) out.emplace_back(k);
  return out;
}

std::vector<MetricEntity> metric_entities(const Scenario& sc, MetricScope scope) {
  std::vector<MetricEntity> out;
  switch (scope) {
    case MetricScope::run:
      out.push_back({});
      break;
    case MetricScope::activity:
      for (const auto& a : sc.activities) out.push_back({a.id});
      break;
    case MetricScope::fleet:
      for (const auto& f : sc.fleets) out.push_back({f.id, f.breakdowns.has_value()});
      break;
    case MetricScope::equipment:  // only equipment with breakdowns has figures
      for (const auto& e : sc.equipment)
        if (e.breakdowns) out.push_back({e.id, true});
      break;
    case MetricScope::resource:
      for (const auto& x : sc.resources) out.push_back({x.id});
      break;
    case MetricScope::worker: {
      const std::set<std::string> working = workers_with_stations(sc);
      for (const auto& w : sc.workers) out.push_back({w.id, working.count(w.id) > 0});
      break;
    }
  }
  return out;
}

std::string metric_name(const MetricGroup& g, const std::string& id, const MetricDef& m) {
  std::string out(g.name);
  if (g.scope != MetricScope::run) out += "." + id;
  if (!m.field.empty()) out += "." + std::string(m.field);
  return out;
}

MetricRef find_metric(std::string_view name) {
  MetricRef ref;
  const std::size_t dot = name.find('.');
  ref.group = find_group(name.substr(0, dot));
  if (!ref.group) return {};
  const std::string_view rest =
      dot == std::string_view::npos ? std::string_view{} : name.substr(dot + 1);
  if (ref.group->scope == MetricScope::run) {
    ref.figure = find_figure(*ref.group, rest);
  } else {
    const std::size_t last = rest.rfind('.');
    if (last == std::string_view::npos) return {};
    ref.id = std::string(rest.substr(0, last));
    ref.figure = find_figure(*ref.group, rest.substr(last + 1));
  }
  return ref.figure ? ref : MetricRef{};
}

std::vector<std::string> metric_path_parts(std::string_view path) {
  std::vector<std::string> parts;
  const std::size_t dot = path.find('.');
  const MetricGroup* g = find_group(path.substr(0, dot));
  if (g && g->scope != MetricScope::run && dot != std::string_view::npos) {
    // The figure is the last part naming one of the group's figures (or its
    // `_ci95`); the id is what stands between.
    const std::string_view rest = path.substr(dot + 1);
    for (std::size_t cut = rest.rfind('.'); cut != std::string_view::npos && cut > 0;
         cut = rest.rfind('.', cut - 1)) {
      std::string_view field = rest.substr(cut + 1);
      if (const std::size_t sub = field.find('.'); sub != std::string_view::npos)
        field = field.substr(0, sub);
      if (field.ends_with("_ci95")) field.remove_suffix(5);
      if (!find_figure(*g, field)) continue;
      parts = {std::string(g->name), std::string(rest.substr(0, cut))};
      for (std::string_view tail = rest.substr(cut + 1);;) {
        const std::size_t d = tail.find('.');
        parts.emplace_back(tail.substr(0, d));
        if (d == std::string_view::npos) break;
        tail = tail.substr(d + 1);
      }
      return parts;
    }
  }
  for (std::size_t begin = 0;;) {
    const std::size_t d = path.find('.', begin);
    parts.emplace_back(
        path.substr(begin, d == std::string_view::npos ? std::string_view::npos : d - begin));
    if (d == std::string_view::npos) break;
    begin = d + 1;
  }
  return parts;
}

std::map<std::string, double> replication_metrics(const Scenario& sc,
                                                  const ReplicationResult& rep) {
  TripTally all;
  std::map<std::string, TripTally> by_worker;
  for (const auto& w : sc.workers) by_worker[w.id].min_separation = kAbsent;
  for (const auto& t : rep.trips) {
    count_trip(all, t);
    auto [it, added] = by_worker.try_emplace(t.worker);
    if (added) it->second.min_separation = kAbsent;
    count_trip(it->second, t);
  }
  for (const auto& c : rep.conflicts) {
    if (!c.residual) continue;
    double& m = by_worker[c.worker].min_separation;
    m = std::isnan(m) ? c.min_separation : std::min(m, c.min_separation);
  }
  // Stationary work counts like a trip's executed plan: its conflicts,
  // exposure and least separation (there is no plan to avoid them); not in
  // the run's trip figures (conflicts.*).
  for (const auto& st : rep.stations) {
    TripTally& f = by_worker[st.worker];
    f.residual_conflicts += st.conflicts;
    f.exposure += st.exposure;
    ++f.stations;
    f.station_exposure += st.exposure;
  }
  for (const auto& c : rep.station_conflicts) {
    double& m = by_worker[c.worker].min_separation;
    m = std::isnan(m) ? c.min_separation : std::min(m, c.min_separation);
  }
  const std::set<std::string> working = workers_with_stations(sc);
  std::map<std::string, double> out;
  const auto add = [&](const MetricGroup& g, const std::string& id, const MetricInput& in,
                       bool has_conditional) {
    for (const MetricDef& m : g.figures)
      if (!m.conditional || has_conditional) out[metric_name(g, id, m)] = m.value(in);
  };
  for (const MetricGroup& g : metric_groups()) {
    switch (g.scope) {
      case MetricScope::run:
        add(g, "", {rep, all}, false);
        break;
      case MetricScope::activity:
        for (const auto& a : rep.activities)
          add(g, a.id, {.rep = rep, .all_trips = all, .activity = &a}, false);
        break;
      case MetricScope::fleet:
        for (const auto& f : rep.fleets)
          add(g, f.id, {.rep = rep, .all_trips = all, .fleet = &f}, f.breaks_down);
        break;
      case MetricScope::equipment:
        for (const auto& e : rep.equipment)
          add(g, e.id, {.rep = rep, .all_trips = all, .equipment = &e}, true);
        break;
      case MetricScope::resource:
        for (const auto& x : rep.resources)
          add(g, x.id, {.rep = rep, .all_trips = all, .resource = &x}, false);
        break;
      case MetricScope::worker:
        for (const auto& [id, w] : by_worker)
          add(g, id, {.rep = rep, .all_trips = all, .worker = &w}, working.count(id) > 0);
        break;
    }
  }
  return out;
}

}  // namespace sitesim::activities
