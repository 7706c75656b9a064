// Per-worker figures (workers.<id>.* of summary.json, docs/cli.md): against
// hand-derived values of the regression scenarios (their descriptions give
// the derivations), and against a recomputation from the trip and conflict
// records on a run with many workers, trips and replications.
#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace sitesim::activities {
namespace {

Scenario load(const std::string& rel) {
  return load_scenario_or_throw(std::string(SITESIM_SOURCE_DIR) + "/" + rel);
}

const Stat& metric(const RunResult& r, const std::string& key) {
  static const Stat none{0, 0, 0, 0, 0};
  auto it = r.metrics.find(key);
  EXPECT_NE(it, r.metrics.end()) << key;
  return it == r.metrics.end() ? none : it->second;
}

TEST(WorkerFigures, CrossingTheTruckWaitsTwoRootFiveAndHasNoResidualConflict) {
  const RunResult r =
      run_scenario(load("scenarios/suites/regression/crossing_right_angle_exact.yaml"));
  EXPECT_EQ(metric(r, "workers.crew.trips").mean, 1.0);
  EXPECT_EQ(metric(r, "workers.crew.unreachable").mean, 0.0);
  EXPECT_EQ(metric(r, "workers.crew.unavoidable").mean, 0.0);
  EXPECT_NEAR(metric(r, "workers.crew.total_wait").mean, 2 * std::sqrt(5.0),
              0.01 * 2 * std::sqrt(5.0));
  EXPECT_NEAR(metric(r, "workers.crew.mean_wait").mean, 2 * std::sqrt(5.0),
              0.01 * 2 * std::sqrt(5.0));
  EXPECT_EQ(metric(r, "workers.crew.conflicts").mean, 0.0);
  EXPECT_EQ(metric(r, "workers.crew.exposure").mean, 0.0);
  EXPECT_EQ(metric(r, "workers.crew.min_separation").n, 0u);  // no conflict in the executed plan
}

TEST(WorkerFigures, TheParkedTruckIsUnavoidableTwoMetresOff) {
  const RunResult r =
      run_scenario(load("scenarios/suites/regression/parked_truck_unavoidable.yaml"));
  EXPECT_EQ(metric(r, "workers.crew.unavoidable").mean, 1.0);
  EXPECT_EQ(metric(r, "workers.crew.conflicts").mean, 1.0);
  EXPECT_NEAR(metric(r, "workers.crew.exposure").mean, 2 * std::sqrt(12.0),
              0.02 * 2 * std::sqrt(12.0));
  EXPECT_NEAR(metric(r, "workers.crew.min_separation").mean, 2.0,
              1e-6);  // the path runs 2 m from the truck
  EXPECT_EQ(metric(r, "workers.crew.min_separation").n, 1u);
}

TEST(WorkerFigures, TripsAcrossTheWallAreAllUnreachable) {
  const RunResult r = run_scenario(load("scenarios/suites/regression/wall_unreachable.yaml"));
  EXPECT_EQ(metric(r, "workers.crew.trips").mean, 10.0);
  EXPECT_EQ(metric(r, "workers.crew.unreachable").mean, 10.0);
  EXPECT_EQ(metric(r, "workers.crew.total_wait").mean, 0.0);
  EXPECT_EQ(metric(r, "workers.crew.mean_wait").mean,
            0.0);  // no planned trip: 0, as trips.mean_wait
}

TEST(WorkerFigures, AWorkerWithoutTripsHasZerosAndNoSeparation) {
  Scenario sc = load("scenarios/suites/regression/crossing_right_angle_exact.yaml");
  sc.workers.push_back(Worker{"idle", 0.5, 1.0, {}, {}, {}});
  const RunResult r = run_scenario(sc);
  for (const char* k :
       {"trips", "unreachable", "unavoidable", "total_wait", "mean_wait", "conflicts", "exposure"})
    EXPECT_EQ(metric(r, std::string("workers.idle.") + k).mean, 0.0) << k;
  EXPECT_EQ(metric(r, "workers.idle.min_separation").n, 0u);
}

// Every worker's figures, recomputed from the records, for each replication;
// the run's figure is their mean over the replications.
TEST(WorkerFigures, AgreeWithTheRecordsOverReplications) {
  Scenario sc =
      load("scenarios/flagship.yaml");  // four workers, waits, unavoidable trips, conflicts
  RunOptions o;
  o.replications = 3;
  o.seed = 7;
  const RunResult r = run_scenario(sc, o);
  ASSERT_EQ(r.replications.size(), 3u);
  int conflicts_seen = 0;
  for (const Worker& w : sc.workers) {
    std::map<std::string, std::vector<double>> per_rep;
    for (const ReplicationResult& rep : r.replications) {
      double trips = 0, unreachable = 0, unavoidable = 0, planned = 0, wait = 0, conflicts = 0,
             exposure = 0;
      double sep = NAN;
      for (const TripRecord& t : rep.trips) {
        if (t.worker != w.id) continue;
        ++trips;
        if (t.status == planning::PlanStatus::unreachable) {
          ++unreachable;
          continue;
        }
        ++planned;
        unavoidable += t.status == planning::PlanStatus::unavoidable;
        wait += t.wait;
        conflicts += t.residual_conflicts;
        exposure += t.exposure;
      }
      for (const ConflictRecord& c : rep.conflicts)
        if (c.worker == w.id && c.residual)
          sep = std::isnan(sep) ? c.min_separation : std::min(sep, c.min_separation);
      conflicts_seen += static_cast<int>(conflicts);
      per_rep["trips"].push_back(trips);
      per_rep["unreachable"].push_back(unreachable);
      per_rep["unavoidable"].push_back(unavoidable);
      per_rep["total_wait"].push_back(wait);
      per_rep["mean_wait"].push_back(planned > 0 ? wait / planned : 0.0);
      per_rep["conflicts"].push_back(conflicts);
      per_rep["exposure"].push_back(exposure);
      per_rep["min_separation"].push_back(sep);
    }
    for (const auto& [k, values] : per_rep) {
      const Stat want = summarise_present(values);
      const Stat& got = metric(r, "workers." + w.id + "." + k);
      EXPECT_EQ(got.n, want.n) << w.id << "." << k;
      EXPECT_NEAR(got.mean, want.mean, 1e-12 * std::max(1.0, std::abs(want.mean)))
          << w.id << "." << k;
    }
  }
  // The per-worker trips add up to the run's.
  double trips = 0;
  for (const Worker& w : sc.workers) trips += metric(r, "workers." + w.id + ".trips").mean;
  EXPECT_NEAR(trips, metric(r, "trips.count").mean, 1e-9);
  EXPECT_GE(sc.workers.size(), 2u);
  EXPECT_GT(conflicts_seen, 0);  // min_separation is exercised
}

}  // namespace
}  // namespace sitesim::activities
