// The project runner: precedence against a critical-path oracle, trip
// departures, layout epochs and their roadmaps, and a brute-force check that
// no trip reported safe ever comes too close to a body.
#include "sitesim/activities/bodies.h"
#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"
#include "sitesim/planning/roadmap.h"

#include "plan_position.h"
#include "scenario_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

namespace sitesim::activities {
namespace {

using test::load_text;

Scenario load_shipped(const std::string& name) {
  return load_scenario_or_throw(std::string(SITESIM_SOURCE_DIR) + "/scenarios/" + name);
}

const char* kSite = "sitesim: 1\nsite: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}\n";

TEST(Runner, FixedDurationScheduleMatchesTheCriticalPath) {
  // Random DAGs of fixed durations with lags: the earliest start of each
  // activity is max over predecessors of (finish + lag), computed here.
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 2 + static_cast<int>(rng() % 12);
    std::vector<double> dur(static_cast<std::size_t>(n)), start(static_cast<std::size_t>(n)),
        finish(static_cast<std::size_t>(n));
    std::ostringstream y;
    y << kSite << "activities:\n";
    for (int i = 0; i < n; ++i) {
      dur[static_cast<std::size_t>(i)] = static_cast<double>(1 + rng() % 100);
      double s = 0.0;
      y << "  - {id: a" << i << ", duration: " << dur[static_cast<std::size_t>(i)] << ", after: [";
      for (int j = 0; j < i; ++j) {
        if (rng() % 3 != 0) continue;
        const double lag = static_cast<double>(rng() % 20);
        y << "{id: a" << j << ", lag: " << lag << "}, ";
        s = std::max(s, finish[static_cast<std::size_t>(j)] + lag);
      }
      y << "]}\n";
      start[static_cast<std::size_t>(i)] = s;
      finish[static_cast<std::size_t>(i)] = s + dur[static_cast<std::size_t>(i)];
    }
    const RunResult r = run_scenario(load_text(y.str()), {});
    const auto& acts = r.replications.at(0).activities;
    double makespan = 0.0;
    for (int i = 0; i < n; ++i) {
      EXPECT_DOUBLE_EQ(acts[static_cast<std::size_t>(i)].start, start[static_cast<std::size_t>(i)])
          << trial << " a" << i;
      EXPECT_DOUBLE_EQ(acts[static_cast<std::size_t>(i)].finish,
                       finish[static_cast<std::size_t>(i)])
          << trial << " a" << i;
      makespan = std::max(makespan, finish[static_cast<std::size_t>(i)]);
    }
    EXPECT_DOUBLE_EQ(r.replications[0].makespan, makespan);
  }
}

TEST(Runner, HorizonCutsAnUnfinishedSchedule) {
  const RunResult r = run_scenario(
      load_text(std::string(kSite) +
                "activities:\n  - {id: a, duration: 2d}\n  - {id: b, after: [a], duration: 1h}\n"
                "run: {horizon: 1d}\n"),
      {});
  const auto& rep = r.replications.at(0);
  EXPECT_FALSE(rep.finished);
  EXPECT_DOUBLE_EQ(rep.makespan, 86400.0);
  EXPECT_TRUE(rep.activities[0].started);
  EXPECT_FALSE(rep.activities[0].finished);
  EXPECT_FALSE(rep.activities[1].started);
}

TEST(Runner, RecurringAndActivityTripsDepartOnSchedule) {
  const RunResult r = run_scenario(load_text(std::string(kSite) + R"(  # site ends above
workers:
  - id: w
    radius: 0.5
    speed: 1
    trips:
      - {from: [10, 10], to: [90, 90], depart: 5}
      - {from: [10, 10], to: [90, 90], every: 10min, start: 1min, until: 1h}
activities:
  - {id: a, duration: 1h}
  - id: b
    after: [a]
    duration: 30min
    trips: [{worker: w, from: [90, 90], to: [10, 10], every: 7min, start: 2min}]
)"),
                                   {});
  std::vector<double> departs;
  for (const auto& t : r.replications[0].trips) departs.push_back(t.depart);
  // One-off at 5; recurring at 60, 660, ..., 3060 (6 trips, < 3600); activity b runs
  // [3600, 5400): 3720, 4140, 4560, 4980.
  const std::vector<double> expected{5, 60, 660, 1260, 1860, 2460, 3060, 3720, 4140, 4560, 4980};
  EXPECT_EQ(departs, expected);
  for (const auto& t : r.replications[0].trips) {
    EXPECT_EQ(t.status, planning::PlanStatus::safe);
    EXPECT_NEAR(t.length, std::sqrt(2.0) * 80.0, 1e-9);  // an empty site: the straight line
  }
}

using test::worker_at;

void expect_safe_trips_are_safe(const Scenario& sc, const RunResult& r) {
  int checked = 0;
  for (const auto& rep : r.replications) {
    for (const auto& trip : rep.trips) {
      if (trip.status != planning::PlanStatus::safe) {
        if (trip.status == planning::PlanStatus::unavoidable) {
          EXPECT_GT(trip.residual_conflicts, 0);
        }
        continue;
      }
      EXPECT_EQ(trip.residual_conflicts, 0);
      const double rw = sc.worker(trip.worker)->radius;
      for (double t = trip.depart; t <= trip.arrive; t += 0.05) {
        const Vec2 w = worker_at(trip, t);
        for (const auto& b : rep.bodies) {
          const double need = rw + b.radius + sc.planning.safety_buffer;
          ASSERT_GE((w - b.trajectory.position(t)).norm(), need * (1 - 1e-6))
              << trip.source << " departing " << trip.depart << " vs " << b.id << " at t = " << t;
        }
      }
      ++checked;
    }
    for (const auto& c : rep.conflicts)
      if (c.residual) {
        const bool safe =
            rep.trips.at(static_cast<std::size_t>(c.trip)).status == planning::PlanStatus::safe;
        EXPECT_FALSE(safe) << "residual conflict on a safe trip";
      }
  }
  EXPECT_GT(checked, 0);
}

TEST(Runner, NoTripReportedSafeComesTooCloseToABodyEarthmoving) {
  const Scenario sc = load_shipped("earthmoving.yaml");
  expect_safe_trips_are_safe(sc,
                             run_scenario(sc, {std::nullopt, 2, 0, 2, false, {}, std::nullopt}));
}

TEST(Runner, NoTripReportedSafeComesTooCloseToABodyBuildingProject) {
  const Scenario sc = load_shipped("building-project.yaml");
  expect_safe_trips_are_safe(sc, run_scenario(sc, {}));
}

// A shipped scenario in format 2 (the roadmap search): version 2, the
// `alternatives` line dropped.
Scenario load_shipped_v2(const std::string& name) {
  std::ifstream in(std::string(SITESIM_SOURCE_DIR) + "/scenarios/" + name);
  std::string text, line;
  while (std::getline(in, line)) {
    if (line.rfind("sitesim: 1", 0) == 0) line = "sitesim: 2";
    if (line.find("alternatives:") == std::string::npos) text += line + "\n";
  }
  Scenario sc = load_text(text);
  EXPECT_EQ(sc.planning.search, SearchMode::roadmap);
  return sc;
}

TEST(Runner, NoTripReportedSafeComesTooCloseToABodyEarthmovingRoadmapSearch) {
  const Scenario sc = load_shipped_v2("earthmoving.yaml");
  expect_safe_trips_are_safe(sc,
                             run_scenario(sc, {std::nullopt, 2, 0, 2, false, {}, std::nullopt}));
}

TEST(Runner, NoTripReportedSafeComesTooCloseToABodyBuildingProjectRoadmapSearch) {
  const Scenario sc = load_shipped_v2("building-project.yaml");
  expect_safe_trips_are_safe(sc, run_scenario(sc, {}));
}

TEST(Runner, BuildingProjectChangesItsRoadmapBetweenPhases) {
  const Scenario sc = load_shipped("building-project.yaml");
  const RunResult r = run_scenario(sc, {});
  const auto& epochs = r.replications[0].epochs;
  ASSERT_GE(epochs.size(), 4u);
  EXPECT_EQ(epochs[0].start, 0.0);
  std::size_t open_site_edges = 0, pit_edges = 0;
  for (std::size_t e = 0; e < epochs.size(); ++e) {
    if (e > 0) {
      EXPECT_GT(epochs[e].start, epochs[e - 1].start);
      EXPECT_NE(epochs[e].present, epochs[e - 1].present);
    }
    const auto rm =
        planning::build_roadmap(sc.site.boundary, layout_polygons(sc, epochs[e].present),
                                {sc.planning.sample_spacing, false});
    if (e == 0) open_site_edges = rm.edges().size();
    if (e == 1) pit_edges = rm.edges().size();
    // Every roadmap vertex is free in its own layout.
    for (const auto& v : rm.vertices()) EXPECT_TRUE(rm.is_free(v));
  }
  // The pit (epoch 1) reshapes the roadmap of the open site (epoch 0).
  EXPECT_GT(open_site_edges, 0u);
  EXPECT_NE(open_site_edges, pit_edges);
  // Trips of the excavation phase are planned on its epoch.
  bool saw_phase_trip = false;
  for (const auto& t : r.replications[0].trips) {
    if (t.activity != "excavation") continue;
    saw_phase_trip = true;
    EXPECT_GE(t.depart, epochs[1].start);
    EXPECT_GE(t.epoch, 1);
  }
  EXPECT_TRUE(saw_phase_trip);
}

TEST(Runner, UnreachableGoalIsCountedNotFatal) {
  // A wall from the bottom to the top boundary splits the site in two.
  const RunResult r = run_scenario(load_text(R"(sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  obstacles:
    - {id: wall, rect: {min: [48, 0], max: [52, 100]}}
workers:
  - id: w
    radius: 0.5
    speed: 1
    trips: [{from: [10, 50], to: [90, 50]}, {from: [10, 50], to: [10, 90]}]
)"),
                                   {});
  const auto& trips = r.replications[0].trips;
  ASSERT_EQ(trips.size(), 2u);
  EXPECT_EQ(trips[0].status, planning::PlanStatus::unreachable);
  EXPECT_FALSE(trips[0].reason.empty());
  EXPECT_EQ(trips[1].status, planning::PlanStatus::safe);
  EXPECT_DOUBLE_EQ(r.metrics.at("trips.unreachable").mean, 1.0);
}

TEST(Runner, SameSeedSameResultsWhateverTheThreadCount) {
  const Scenario sc = load_shipped("earthmoving.yaml");
  RunOptions one{std::nullopt, 3, 0, 1, false, {}, std::nullopt}, two = one;
  two.jobs = 2;
  const RunResult a = run_scenario(sc, one), b = run_scenario(sc, two);
  ASSERT_EQ(a.replications.size(), b.replications.size());
  for (std::size_t i = 0; i < a.replications.size(); ++i) {
    EXPECT_EQ(a.replications[i].makespan, b.replications[i].makespan);
    ASSERT_EQ(a.replications[i].trips.size(), b.replications[i].trips.size());
    for (std::size_t k = 0; k < a.replications[i].trips.size(); ++k)
      EXPECT_EQ(a.replications[i].trips[k].arrive, b.replications[i].trips[k].arrive);
  }
  EXPECT_NE(a.replications[0].makespan, a.replications[1].makespan);  // replications differ
}

TEST(Runner, ReplicationKIsTheSameWhenRunAlone) {
  const Scenario sc = load_shipped("earthmoving.yaml");
  const RunResult all = run_scenario(sc, {std::nullopt, 3, 0, 1, false, {}, std::nullopt});
  const RunResult third = run_scenario(sc, {std::nullopt, 1, 2, 1, false, {}, std::nullopt});
  EXPECT_EQ(third.replications.at(0).replication, 2);
  EXPECT_EQ(third.replications[0].makespan, all.replications[2].makespan);
}

}  // namespace
}  // namespace sitesim::activities
