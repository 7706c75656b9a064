// The metric catalogue against a count written out by hand: on seeded random
// replications (trips of every status, conflicts of both kinds, fleets with
// and without breakdowns) every figure equals a brute-force recount, every
// name resolves back to its group and figure, and summary paths split at
// the figure, so ids may hold dots.
#include "sitesim/activities/metric_catalogue.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

namespace sitesim::activities {
namespace {

struct Case {
  Scenario sc;
  ReplicationResult rep;
};

ConflictRecord conflict(std::int64_t trip, const std::string& worker, bool residual,
                        double separation) {
  ConflictRecord k;
  k.trip = trip;
  k.worker = worker;
  k.body = "b";
  k.residual = residual;
  k.min_separation = separation;
  return k;
}

Case random_case(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> small(0, 4);
  std::uniform_real_distribution<double> time(0.0, 500.0);
  Case c;
  c.rep.finished = rng() % 2 == 0;
  c.rep.makespan = time(rng);
  const int workers = 1 + small(rng);
  for (int w = 0; w < workers; ++w) {
    Worker wk;
    wk.id = "crew." + std::to_string(w);  // a dot inside an id
    c.sc.workers.push_back(wk);
  }
  const int trips = small(rng) * 3;
  for (int t = 0; t < trips; ++t) {
    TripRecord r;
    r.index = t;
    r.worker = c.sc.workers[rng() % c.sc.workers.size()].id;
    r.status = static_cast<planning::PlanStatus>(rng() % 3);
    if (r.status != planning::PlanStatus::unreachable) {
      r.wait = time(rng);
      r.exposure = time(rng) / 10.0;
      r.reason = rng() % 4 == 0 ? "past_horizon" : "";
      for (int k = small(rng); k > 0; --k)
        c.rep.conflicts.push_back(conflict(t, r.worker, false, time(rng)));
      for (int k = small(rng) / 2; k > 0; --k)
        c.rep.conflicts.push_back(conflict(t, r.worker, true, time(rng)));
      for (const auto& k : c.rep.conflicts)
        if (k.trip == t) (k.residual ? r.residual_conflicts : r.naive_conflicts) += 1;
    }
    c.rep.trips.push_back(r);
  }
  // Stationary work for every other worker (work_at in the scenario), with
  // a few conflicts each.
  for (std::size_t w = 0; w < c.sc.workers.size(); w += 2) {
    c.sc.workers[w].work_at.push_back({});
    for (int k = small(rng); k > 0; --k) {
      StationRecord st;
      st.index = static_cast<std::int64_t>(c.rep.stations.size());
      st.worker = c.sc.workers[w].id;
      st.exposure = time(rng) / 10.0;
      st.conflicts = small(rng);
      for (int j = 0; j < st.conflicts; ++j) {
        c.rep.station_conflicts.push_back(conflict(st.index, st.worker, false, time(rng)));
      }
      c.rep.stations.push_back(st);
    }
  }
  for (int f = 0; f < 2; ++f) {
    FleetRecord fr;
    fr.id = "fleet" + std::to_string(f);
    fr.count = 1 + small(rng);
    fr.cycles = small(rng);
    fr.worked = f == 0 ? 0.0 : time(rng);
    fr.utilization = 0.5;
    fr.breaks_down = f == 1;
    fr.breakdowns = small(rng);
    c.rep.fleets.push_back(fr);
  }
  return c;
}

TEST(MetricCatalogue, EveryFigureEqualsAHandCount) {
  for (std::uint32_t seed = 1; seed <= 200; ++seed) {
    const Case c = random_case(seed);
    const auto fig = replication_metrics(c.sc, c.rep);
    int unreachable = 0, naive = 0, residual = 0, past = 0;
    double wait = 0.0;
    for (const auto& t : c.rep.trips) {
      unreachable += t.status == planning::PlanStatus::unreachable;
      past += t.reason == "past_horizon";
      wait += t.wait;
    }
    for (const auto& k : c.rep.conflicts) (k.residual ? residual : naive) += 1;
    EXPECT_EQ(fig.at("trips.count"), static_cast<double>(c.rep.trips.size()));
    EXPECT_EQ(fig.at("trips.unreachable"), unreachable);
    EXPECT_EQ(fig.at("trips.past_horizon"), past);
    EXPECT_NEAR(fig.at("trips.total_wait"), wait, 1e-9);
    EXPECT_EQ(fig.at("conflicts.naive"), naive);
    EXPECT_EQ(fig.at("conflicts.residual"), residual);
    EXPECT_EQ(fig.at("finished_fraction"), c.rep.finished ? 1.0 : 0.0);
    EXPECT_EQ(std::isnan(fig.at("makespan")), !c.rep.finished);
    // A fleet that never worked has no utilisation; only a failing fleet has breakdown figures.
    EXPECT_TRUE(std::isnan(fig.at("fleets.fleet0.utilization")));
    EXPECT_EQ(fig.count("fleets.fleet0.breakdowns"), 0u);
    EXPECT_EQ(fig.at("fleets.fleet1.breakdowns"), static_cast<double>(c.rep.fleets[1].breakdowns));
    for (const auto& w : c.sc.workers) {
      int trips = 0, conflicts = 0, stations = 0;
      double min_sep = INFINITY, station_exposure = 0.0, exposure = 0.0;
      for (const auto& t : c.rep.trips) {
        trips += t.worker == w.id;
        if (t.worker == w.id && t.status != planning::PlanStatus::unreachable)
          exposure += t.exposure;
      }
      for (const auto& k : c.rep.conflicts)
        if (k.residual && k.worker == w.id) {
          ++conflicts;
          min_sep = std::min(min_sep, k.min_separation);
        }
      // A station's conflicts are the worker's too (stations.csv, conflicts.csv kind station).
      for (const auto& k : c.rep.station_conflicts)
        if (k.worker == w.id) {
          ++conflicts;
          min_sep = std::min(min_sep, k.min_separation);
        }
      for (const auto& st : c.rep.stations)
        if (st.worker == w.id) {
          ++stations;
          station_exposure += st.exposure;
        }
      exposure += station_exposure;
      const std::string p = "workers." + w.id + ".";
      EXPECT_EQ(fig.at(p + "trips"), trips);
      EXPECT_EQ(fig.at(p + "conflicts"), conflicts);
      EXPECT_NEAR(fig.at(p + "exposure"), exposure, 1e-9);
      // Only a worker with work_at has the station figures.
      EXPECT_EQ(fig.count(p + "stations"), w.work_at.empty() ? 0u : 1u);
      if (!w.work_at.empty()) {
        EXPECT_EQ(fig.at(p + "stations"), stations);
        EXPECT_NEAR(fig.at(p + "station_exposure"), station_exposure, 1e-9);
      }
      if (conflicts == 0)
        EXPECT_TRUE(std::isnan(fig.at(p + "min_separation")));
      else
        EXPECT_EQ(fig.at(p + "min_separation"), min_sep);
    }
  }
}

TEST(MetricCatalogue, EveryNameResolvesToItsFigure) {
  const Case c = random_case(7);
  for (const auto& [name, value] : replication_metrics(c.sc, c.rep)) {
    const MetricRef ref = find_metric(name);
    ASSERT_NE(ref.figure, nullptr) << name;
    EXPECT_EQ(metric_name(*ref.group, ref.id, *ref.figure), name);
  }
  EXPECT_EQ(find_metric("trips.nonsense").figure, nullptr);
  EXPECT_EQ(find_metric("nonsense").figure, nullptr);
  EXPECT_EQ(find_metric("workers.a").figure, nullptr);
}

TEST(MetricCatalogue, NamesAreUniqueAndGroupsAreSummaryRoots) {
  std::set<std::string> seen;
  const auto roots = summary_roots();
  for (const auto& g : metric_groups()) {
    EXPECT_NE(std::find(roots.begin(), roots.end(), std::string(g.name)), roots.end());
    for (const auto& m : g.figures)
      EXPECT_TRUE(seen.insert(std::string(g.name) + "." + std::string(m.field)).second);
  }
}

TEST(MetricCatalogue, PathsSplitAtTheFigure) {
  using V = std::vector<std::string>;
  EXPECT_EQ(metric_path_parts("workers.crew.1.mean_wait"), (V{"workers", "crew.1", "mean_wait"}));
  EXPECT_EQ(metric_path_parts("workers.crew.1.mean_wait_ci95"),
            (V{"workers", "crew.1", "mean_wait_ci95"}));
  EXPECT_EQ(metric_path_parts("fleets.trucks.utilization"), (V{"fleets", "trucks", "utilization"}));
  EXPECT_EQ(metric_path_parts("makespan.sd"), (V{"makespan", "sd"}));
  EXPECT_EQ(metric_path_parts("trips.count"), (V{"trips", "count"}));
  EXPECT_EQ(metric_path_parts("fleets.trucks"), (V{"fleets", "trucks"}));
  EXPECT_EQ(metric_path_parts("seed"), (V{"seed"}));
}

}  // namespace
}  // namespace sitesim::activities
