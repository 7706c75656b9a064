// Runs all replications of a scenario: the schedule of each replication, then
// all trips of all replications planned in parallel (parallel.h: results by
// index, so the output is identical whatever the number of threads).
#include "sitesim/activities/runner.h"

#include "sitesim/activities/bodies.h"
#include "sitesim/activities/parallel.h"
#include "schedule_model.h"
#include "trip_planner.h"

#include "sitesim/engine/statistics.h"

#include <algorithm>

namespace sitesim::activities {
namespace {

using detail::ScheduleOutcome;
using detail::TripRequest;

struct Replication {
  ScheduleOutcome outcome;
  std::vector<TripRequest> trips;
  std::unique_ptr<detail::BodyTimeline> bodies;
};

void add_metric(std::map<std::string, std::vector<double>>& m, const std::string& key, double v) { m[key].push_back(v); }

std::map<std::string, Stat> summarise(const std::vector<ReplicationResult>& reps) {
  std::map<std::string, std::vector<double>> values;
  for (const auto& r : reps) {
    add_metric(values, "makespan", r.makespan);
    for (const auto& a : r.activities) {
      add_metric(values, "activities." + a.id + ".start", a.start);
      add_metric(values, "activities." + a.id + ".finish", a.finish);
    }
    for (const auto& f : r.fleets) {
      add_metric(values, "fleets." + f.id + ".count", static_cast<double>(f.count));
      add_metric(values, "fleets." + f.id + ".cycles", static_cast<double>(f.cycles));
      add_metric(values, "fleets." + f.id + ".utilization", f.utilization);
    }
    for (const auto& x : r.resources) {
      add_metric(values, "resources." + x.id + ".utilization", x.utilization);
      add_metric(values, "resources." + x.id + ".mean_queue", x.mean_queue);
      add_metric(values, "resources." + x.id + ".mean_wait", x.mean_wait);
    }
    double total_wait = 0.0, exposure = 0.0;
    int unreachable = 0, naive = 0, residual = 0, planned = 0;
    for (const auto& t : r.trips) {
      if (t.status == TripStatus::unreachable) {
        ++unreachable;
        continue;
      }
      ++planned;
      total_wait += t.wait;
      exposure += t.exposure;
      naive += t.naive_conflicts;
      residual += t.residual_conflicts;
    }
    add_metric(values, "trips.count", static_cast<double>(r.trips.size()));
    add_metric(values, "trips.unreachable", unreachable);
    add_metric(values, "trips.total_wait", total_wait);
    add_metric(values, "trips.mean_wait", planned > 0 ? total_wait / planned : 0.0);
    add_metric(values, "conflicts.naive", naive);
    add_metric(values, "conflicts.residual", residual);
    add_metric(values, "conflicts.exposure", exposure);
  }
  std::map<std::string, Stat> out;
  for (const auto& [key, v] : values) {
    const engine::Summary s = engine::summarise(v);
    const double half = v.size() > 1 ? s.ci95_halfwidth : 0.0;
    out[key] = {s.mean, s.sd, s.mean - half, s.mean + half};
  }
  return out;
}

}  // namespace

std::string to_string(TripStatus status) {
  switch (status) {
    case TripStatus::safe: return "safe";
    case TripStatus::unavoidable: return "unavoidable";
    case TripStatus::unreachable: return "unreachable";
  }
  return "unreachable";
}

RunResult run_scenario(const Scenario& sc, const RunOptions& options) {
  const std::uint64_t seed = options.seed.value_or(sc.run.seed);
  const int n = options.replications.value_or(sc.run.replications);
  std::vector<Replication> reps(static_cast<std::size_t>(n));

  // 1. The schedules (discrete-event model), one per replication.
  parallel_for(
      reps.size(), options.jobs,
      [&](std::size_t i) {
        Replication& rep = reps[i];
        rep.outcome = detail::simulate_schedule(sc, seed, options.first_replication + static_cast<int>(i), options.trace);
        rep.trips = detail::list_trips(sc, rep.outcome);
        double horizon = 0.0;
        for (const auto& t : rep.trips) horizon = std::max(horizon, t.depart);
        auto bodies = scripted_bodies(sc, std::min(sc.run.horizon, horizon + 86400.0));
        for (auto& u : rep.outcome.units) bodies.push_back(std::move(u));
        rep.bodies = std::make_unique<detail::BodyTimeline>(std::move(bodies));
      });

  // 2. Every trip of every replication, planned against known motion.
  std::vector<std::pair<std::size_t, std::size_t>> work;
  for (std::size_t r = 0; r < reps.size(); ++r)
    for (std::size_t t = 0; t < reps[r].trips.size(); ++t) work.emplace_back(r, t);
  std::vector<detail::PlannedTrip> planned(work.size());
  std::vector<planning::Polygon> all;
  for (const auto& o : sc.site.obstacles) all.push_back(o.polygon);
  planning::RoadmapCache cache(sc.site.boundary, all);
  parallel_for(
      work.size(), options.jobs,
      [&](std::size_t i) {
        const auto [r, t] = work[i];
        planned[i] = detail::plan_trip(sc, reps[r].trips[t], reps[r].outcome.epochs, *reps[r].bodies, cache);
        planned[i].record.index = static_cast<std::int64_t>(t);
        for (auto& c : planned[i].conflicts) c.trip = static_cast<std::int64_t>(t);
      },
      options.progress);

  RunResult out;
  out.scenario = sc.name;
  out.seed = seed;
  std::size_t w = 0;
  for (std::size_t r = 0; r < reps.size(); ++r) {
    ReplicationResult rr;
    rr.replication = options.first_replication + static_cast<int>(r);
    rr.seed = seed;
    const ScheduleOutcome& o = reps[r].outcome;
    rr.finished = o.finished;
    rr.makespan = o.makespan;
    rr.activities = o.activities;
    rr.epochs = o.epochs;
    rr.fleets = o.fleets;
    rr.resources = o.resources;
    rr.trace_csv = o.trace_csv;
    rr.bodies = reps[r].bodies->all();
    for (std::size_t t = 0; t < reps[r].trips.size(); ++t, ++w) {
      rr.trips.push_back(std::move(planned[w].record));
      for (auto& c : planned[w].conflicts) rr.conflicts.push_back(std::move(c));
    }
    out.replications.push_back(std::move(rr));
  }
  for (auto& rr : out.replications) rr.roadmaps = cache.size();
  out.metrics = summarise(out.replications);
  return out;
}

}  // namespace sitesim::activities
