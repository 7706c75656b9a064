// Runs all replications of a scenario in bounded batches: the schedules of a
// batch, then all its trips planned in parallel (parallel.h: results by
// index, so the output is identical whatever the number of threads), then its
// replications handed on in order. Only the per-replication metric values
// outlive a batch, so memory follows the batch, not the replication count.
#include "sitesim/activities/runner.h"

#include "sitesim/activities/bodies.h"
#include "sitesim/activities/limits.h"
#include "sitesim/activities/metric_catalogue.h"
#include "sitesim/activities/metric_intervals.h"
#include "sitesim/activities/parallel.h"
#include "body_knots.h"
#include "calendar_motion.h"
#include "equipment_breakdowns.h"
#include "machine_timeline.h"
#include "schedule_model.h"
#include "stationary_work.h"
#include "trip_planner.h"

#include "sitesim/engine/random.h"
#include "sitesim/engine/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sitesim::activities {
namespace {

using detail::ScheduleOutcome;
using detail::TripRequest;

struct Replication {
  ScheduleOutcome outcome;
  std::vector<TripRequest> trips;
  std::unique_ptr<detail::BodyTimeline> bodies;
  std::vector<EquipmentRecord> equipment;        // failures of equipment with breakdowns
  std::vector<detail::PlannedStation> stations;  // stationary work, evaluated
};

/// Each metric's value in every replication so far, in replication order
/// (the figures of the metric catalogue, metric_catalogue.h).
class MetricValues {
 public:
  void add(const Scenario& sc, const ReplicationResult& r) {
    for (const auto& [key, v] : replication_metrics(sc, r)) values_[key].push_back(v);
  }
  std::map<std::string, Stat> summarise() const;

 private:
  std::map<std::string, std::vector<double>> values_;
};

std::map<std::string, Stat> MetricValues::summarise() const {
  std::map<std::string, Stat> out;
  for (const auto& [key, v] : values_) out[key] = summarise_metric(key, v);
  return out;
}

/// Replications per batch: a few per job (jobs counted up to 64, so that an
/// absurd --jobs cannot make one batch of the whole run), fewer when each
/// lists many trips (about kTripsPerBatch trips in flight at a time).
int batch_size(const Scenario& sc, int jobs, int n) {
  constexpr double kTripsPerBatch = 20000.0;
  const double per_rep = std::max(1.0, limits::trip_count_bound(sc));
  const double by_trips = std::max(1.0, std::floor(kTripsPerBatch / per_rep));
  const double by_jobs = 8.0 * std::clamp(jobs, 1, 64);
  return static_cast<int>(std::max(1.0, std::min({by_trips, by_jobs, static_cast<double>(n)})));
}

/// The schedule, trips and bodies of replication number `number`.
Replication schedule(const Scenario& sc, std::uint64_t seed, int number, bool trace) {
  Replication rep;
  rep.outcome = detail::simulate_schedule(sc, seed, number, trace);
  rep.trips = detail::list_trips(sc, rep.outcome);
  std::vector<detail::BodyTimeline::Entry> bodies;
  for (const Equipment& e : sc.equipment) {
    const auto heading = planning::first_leg_heading(route_motion(e));
    if (sc.calendar && e.on_calendar) {
      // On the calendar: an explicit trajectory with its stands outside working time.
      std::optional<engine::RandomStream> failures;
      if (e.breakdowns)
        failures = engine::make_stream(seed, static_cast<std::uint64_t>(number),
                                       "breakdowns/equipment/" + e.id);
      detail::FailingMotion m = detail::calendar_equipment(*sc.calendar, e, sc.run.horizon,
                                                           failures ? &*failures : nullptr);
      if (e.breakdowns) rep.equipment.push_back({e.id, m.breakdowns, m.repair_time});
      bodies.push_back(
          {{e.id, e.radius, std::move(m.trajectory), e.footprint, heading}, std::nullopt});
      bodies.back().body.reversing_zone = e.reversing_zone;
      continue;
    }
    if (!e.breakdowns) {
      bodies.push_back({{e.id, e.radius, {}, e.footprint, heading},
                        planning::RouteTimeline(route_motion(sc, e), sc.run.horizon)});
      planning::set_drive_allowances(bodies.back().body, e.dynamics);
      bodies.back().body.reversing_zone = e.reversing_zone;
      continue;
    }
    // Its own stream, made only for a body that fails: other streams keep their draws.
    engine::RandomStream failures = engine::make_stream(seed, static_cast<std::uint64_t>(number),
                                                        "breakdowns/equipment/" + e.id);
    detail::FailingMotion m =
        detail::failing_motion(e, failures, sc.run.horizon, speed_zones(sc.site));
    rep.equipment.push_back({e.id, m.breakdowns, m.repair_time});
    bodies.push_back(
        {{e.id, e.radius, std::move(m.trajectory), e.footprint, heading}, std::nullopt});
    planning::set_drive_allowances(bodies.back().body, e.dynamics);
    bodies.back().body.reversing_zone = e.reversing_zone;
  }
  for (auto& u : rep.outcome.units) bodies.push_back({std::move(u), std::nullopt});
  for (const MachineEntry& m : sc.machines) {
    for (auto& b : planning::machine_bodies(
             m.id,
             detail::build_machine(m, rep.outcome,
                                   sc.calendar && m.on_calendar ? &*sc.calendar : nullptr,
                                   sc.run.horizon),
             0.0, sc.run.horizon))
      bodies.push_back({std::move(b), std::nullopt});
  }
  // Workers standing at a point are bodies for the others' trips (after the
  // equipment, so body indices of equipment do not move).
  const std::vector<detail::StationRequest> stations = detail::list_stations(sc, rep.outcome);
  std::vector<std::string> owners;
  detail::add_station_bodies(sc, stations, bodies, owners);
  rep.bodies = std::make_unique<detail::BodyTimeline>(std::move(bodies), rep.outcome.offsite_point,
                                                      std::move(owners));
  for (std::size_t k = 0; k < stations.size(); ++k) {
    rep.stations.push_back(detail::evaluate_station(sc, stations[k], *rep.bodies));
    rep.stations.back().record.index = static_cast<std::int64_t>(k);
    for (auto& c : rep.stations.back().conflicts) c.trip = static_cast<std::int64_t>(k);
  }
  return rep;
}

/// The time windows the report's replay reads: each trip, `pad` s either
/// side, merged (sorted, disjoint); without trips, the first hour.
std::vector<std::pair<double, double>> replay_windows(
    const std::vector<detail::PlannedTrip>& planned, double makespan, double pad) {
  std::vector<std::pair<double, double>> ws;
  for (const auto& p : planned) {
    const TripRecord& t = p.record;
    ws.emplace_back(std::max(0.0, t.depart - pad),
                    std::max({t.depart, t.arrive, t.naive_arrive}) + pad);
  }
  if (ws.empty()) ws.emplace_back(0.0, std::min(std::max(makespan, 1.0), 3600.0));
  std::sort(ws.begin(), ws.end());
  std::vector<std::pair<double, double>> merged;
  for (const auto& w : ws) {
    if (!merged.empty() && w.first <= merged.back().second) {
      merged.back().second = std::max(merged.back().second, w.second);
    } else {
      merged.push_back(w);
    }
  }
  return merged;
}

/// The knots of `route` that the windows need, in time order: each window's
/// knots (with the one before and after it); a knot two windows share, or
/// one older than the last kept, is the same knot of the one motion and is
/// kept once.
planning::Trajectory windowed(const planning::RouteTimeline& route,
                              const std::vector<std::pair<double, double>>& ws) {
  planning::Trajectory out;
  for (const auto& [t0, t1] : ws) {
    for (const planning::Knot& k : route.window(t0, t1).knots) {
      if (!out.knots.empty()) {
        const planning::Knot& last = out.knots.back();
        if (k.t < last.t || (k.t == last.t && k.p == last.p)) continue;
      }
      out.knots.push_back(k);
    }
  }
  return out;
}

/// The result record of a scheduled and planned replication (takes its parts).
ReplicationResult finish(Replication& rep, std::vector<detail::PlannedTrip>& planned, int number,
                         std::uint64_t seed, bool with_bodies, const RunOptions& options) {
  ReplicationResult rr;
  rr.replication = number;
  rr.seed = seed;
  ScheduleOutcome& o = rep.outcome;
  rr.finished = o.finished;
  rr.makespan = o.makespan;
  rr.activities = std::move(o.activities);
  rr.epochs = std::move(o.epochs);
  rr.fleets = std::move(o.fleets);
  rr.equipment = std::move(rep.equipment);
  rr.resources = std::move(o.resources);
  rr.trace = std::move(o.trace);
  // The report's replay and equipment.csv read bodies only around trips:
  // scripted equipment gets the knots of those windows from its period, never the horizon's.
  const auto windows = replay_windows(planned, o.makespan, options.replay_pad);
  if (options.body_knots)
    rr.body_knots = detail::body_knots(*rep.bodies, windows);  // no standing workers
  for (auto& st : rep.stations) {
    rr.stations.push_back(std::move(st.record));
    for (auto& c : st.conflicts) rr.station_conflicts.push_back(std::move(c));
  }
  if (with_bodies) {
    for (std::size_t i = 0; i < rep.bodies->entries().size(); ++i) {
      const auto& e = rep.bodies->entries()[i];
      if (!rep.bodies->owner(i).empty()) continue;
      if (!e.route) {
        rr.bodies.push_back(e.body);
        continue;
      }
      rr.bodies.push_back(
          {e.body.id, e.body.radius, windowed(*e.route, windows), e.body.box,
           e.body.box && !windows.empty()
               ? std::optional(detail::heading_before(e.body, &*e.route, windows.front().first))
               : std::nullopt});
      rr.bodies.back().slack = e.body.slack;
      rr.bodies.back().turns_in_place = e.body.turns_in_place;
      rr.bodies.back().reversing_zone = e.body.reversing_zone;
    }
  }
  for (auto& p : planned) {
    rr.trips.push_back(std::move(p.record));
    rr.trajectories.push_back(std::move(p.trajectory));
    for (auto& c : p.conflicts) rr.conflicts.push_back(std::move(c));
  }
  return rr;
}

/// Trip number `t` of a scheduled replication, as trips.csv numbers it.
detail::PlannedTrip plan_numbered(const Scenario& sc, const Replication& rep, std::size_t t,
                                  planning::RoadmapCache& cache) {
  detail::PlannedTrip p =
      detail::plan_trip(sc, rep.trips[t], rep.outcome.epochs, *rep.bodies, cache);
  p.record.index = static_cast<std::int64_t>(t);
  for (auto& c : p.conflicts) c.trip = static_cast<std::int64_t>(t);
  return p;
}

/// The cache of every layout's roadmap (built on first use).
planning::RoadmapCache layout_cache(const Scenario& sc) {
  std::vector<planning::Polygon> all;
  for (const auto& o : sc.site.obstacles) all.push_back(o.polygon);
  return planning::RoadmapCache(sc.site.boundary, all);
}

/// Every trip of a batch planned on `jobs` threads; results by replication and trip index.
std::vector<std::vector<detail::PlannedTrip>> plan_batch(
    const Scenario& sc, const std::vector<Replication>& reps, planning::RoadmapCache& cache,
    int jobs, const std::function<void(std::size_t, std::size_t)>& progress) {
  std::vector<std::pair<std::size_t, std::size_t>> work;
  for (std::size_t r = 0; r < reps.size(); ++r)
    for (std::size_t t = 0; t < reps[r].trips.size(); ++t) work.emplace_back(r, t);
  std::vector<std::vector<detail::PlannedTrip>> planned(reps.size());
  for (std::size_t r = 0; r < reps.size(); ++r) planned[r].resize(reps[r].trips.size());
  parallel_for(
      work.size(), jobs,
      [&](std::size_t i) {
        const auto [r, t] = work[i];
        planned[r][t] = plan_numbered(sc, reps[r], t, cache);
      },
      progress);
  return planned;
}

}  // namespace

Stat summarise_present(const std::vector<double>& values) {
  std::vector<double> present;
  for (double v : values)
    if (!std::isnan(v)) present.push_back(v);
  if (present.empty()) return {0.0, 0.0, 0.0, 0.0, 0};
  const engine::Summary s = engine::summarise(present);
  const double half = present.size() > 1 ? s.ci95_halfwidth : 0.0;  // one value has no spread
  return {s.mean, s.sd, s.mean - half, s.mean + half, present.size()};
}

std::string to_string(planning::PlanStatus status) {
  switch (status) {
    case planning::PlanStatus::safe:
      return "safe";
    case planning::PlanStatus::unavoidable:
      return "unavoidable";
    case planning::PlanStatus::unreachable:
      return "unreachable";
  }
  return "unreachable";
}

RunResult run_scenario(const Scenario& sc, const RunOptions& options, const ReplicationSink& sink) {
  const std::uint64_t seed = options.seed.value_or(sc.run.seed);
  const int n = options.replications.value_or(sc.run.replications);
  const int batch = batch_size(sc, options.jobs, n);
  planning::RoadmapCache cache = layout_cache(sc);
  MetricValues metrics;
  RunResult out;
  out.scenario = sc.name;
  out.seed = seed;
  out.replication_count = n;
  for (int first = 0; first < n; first += batch) {
    const int count = std::min(batch, n - first);
    // 1. The schedules (discrete-event model), one per replication.
    std::vector<Replication> reps(static_cast<std::size_t>(count));
    parallel_for(reps.size(), options.jobs, [&](std::size_t i) {
      reps[i] = schedule(sc, seed, options.first_replication + first + static_cast<int>(i),
                         options.trace);
    });
    // 2. Every trip of the batch, planned against known motion.
    // One batch: progress in trips, as before; several: in replications.
    const bool one_batch = count == n;
    auto planned =
        plan_batch(sc, reps, cache, options.jobs,
                   one_batch ? options.progress : std::function<void(std::size_t, std::size_t)>{});
    // 3. Handed on in replication order.
    for (std::size_t r = 0; r < reps.size(); ++r) {
      const int index = first + static_cast<int>(r);
      const bool bodies = !options.bodies_of || *options.bodies_of == index;
      ReplicationResult rr =
          finish(reps[r], planned[r], options.first_replication + index, seed, bodies, options);
      rr.roadmaps = cache.size();
      metrics.add(sc, rr);
      out.finished = out.finished && rr.finished;
      for (const FleetRecord& fr : rr.fleets)
        if (fr.lane_waiting > 0) ++out.lane_waiting[fr.id];
      reps[r] = Replication{};
      planned[r].clear();
      sink(std::move(rr));
      if (!one_batch && options.progress)
        options.progress(static_cast<std::size_t>(index + 1), static_cast<std::size_t>(n));
    }
  }
  out.metrics = metrics.summarise();
  return out;
}

RunResult run_scenario(const Scenario& sc, const RunOptions& options) {
  std::vector<ReplicationResult> reps;
  RunResult out =
      run_scenario(sc, options, [&](ReplicationResult&& r) { reps.push_back(std::move(r)); });
  // Every record names the layouts of the whole run, as the last one does.
  for (auto& r : reps) r.roadmaps = reps.empty() ? 0 : reps.back().roadmaps;
  out.replications = std::move(reps);
  return out;
}

std::vector<LayoutEpoch> layout_epochs(const Scenario& sc, std::uint64_t seed, int replication) {
  return detail::simulate_schedule(sc, seed, replication, false).epochs;
}

TripReplay replay_trip(const Scenario& sc, std::uint64_t seed, int replication, std::int64_t trip,
                       const std::string& source) {
  TripReplay out;
  Replication rep = schedule(sc, seed, replication, false);
  out.trips = rep.trips.size();
  std::size_t t = 0;
  if (!source.empty()) {
    while (t < rep.trips.size() && rep.trips[t].source != source) ++t;
  } else if (trip >= 0) {
    t = static_cast<std::size_t>(trip);
  } else {
    t = rep.trips.size();
  }
  if (t >= rep.trips.size()) return out;
  planning::RoadmapCache cache = layout_cache(sc);
  detail::PlannedTrip p = plan_numbered(sc, rep, t, cache);
  out.found = true;
  const double end = std::max({p.record.depart, p.record.arrive, p.record.naive_arrive});
  out.bodies = rep.bodies->window(p.record.depart, end + 0.25 * (end - p.record.depart) + 60.0);
  out.record = std::move(p.record);
  out.conflicts = std::move(p.conflicts);
  out.trajectory = std::move(p.trajectory);
  return out;
}

}  // namespace sitesim::activities
