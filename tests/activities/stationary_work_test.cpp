// Stationary work (work_at) and worker no-go areas (for: workers): hand cases
// whose figures follow from the geometry (the comments derive them), and
// seeded random sites checked by sampling the executed plans every 0.01 s.
#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"
#include "sitesim/planning/geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

namespace sitesim::activities {
namespace {

Scenario load(const std::string& text) {
  LoadResult r = load_scenario_text(text, "stationary.yaml");
  std::string why;
  for (const auto& d : r.diagnostics) why += d.message + "\n";
  EXPECT_TRUE(r.scenario) << why;
  return r.scenario ? *r.scenario : Scenario{};
}

double metric(const RunResult& r, const std::string& key) {
  auto it = r.metrics.find(key);
  EXPECT_NE(it, r.metrics.end()) << key;
  return it == r.metrics.end() ? -1.0 : it->second.mean;
}

// A truck of radius 2 drives y = 10 from x = 10 to 90 at 5 m/s (t = (x - 10) / 5).
const char* kTruck = R"(sitesim: 2
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
  obstacles:
    - {id: haul-road, rect: {min: [0, 6], max: [100, 11]}, for: workers}
equipment:
  - {id: truck, radius: 2, speed: 5, route: [[10, 10], [90, 10]], pattern: once}
planning: {safety_buffer: 1}
run: {horizon: 200}
)";

TEST(StationaryWork, AFlaggerBesideTheTruckRouteHasTheClosedFormConflict) {
  // Flagger r = 0.5 at (50, 12): R = 0.5 + 2 + 1 = 3.5 at 2 m off the route,
  // so a conflict while |x - 50| < sqrt(3.5^2 - 2^2); contact (2.5) at
  // |x - 50| = sqrt(2.5^2 - 2^2) = 1.5.
  const Scenario sc = load(std::string(kTruck) + R"(workers:
  - id: flagger
    radius: 0.5
    speed: 1.5
    work_at: {point: [50, 12], from: 0, until: 100}
)");
  const RunResult r = run_scenario(sc);
  ASSERT_EQ(r.replications.size(), 1u);
  const ReplicationResult& rep = r.replications[0];
  ASSERT_EQ(rep.stations.size(), 1u);
  ASSERT_EQ(rep.station_conflicts.size(), 1u);
  const double h = std::sqrt(3.5 * 3.5 - 4.0);
  const ConflictRecord& c = rep.station_conflicts[0];
  EXPECT_EQ(c.body, "truck");
  EXPECT_EQ(c.worker, "flagger");
  EXPECT_NEAR(c.begin, (50.0 - h - 10.0) / 5.0, 1e-6);
  EXPECT_NEAR(c.end, (50.0 + h - 10.0) / 5.0, 1e-6);
  EXPECT_NEAR(c.min_separation, 2.0, 1e-9);
  ASSERT_TRUE(c.ttc);
  EXPECT_NEAR(*c.ttc, (h - 1.5) / 5.0, 1e-6);
  EXPECT_EQ(rep.stations[0].conflicts, 1);
  EXPECT_NEAR(rep.stations[0].exposure, 2.0 * h / 5.0, 1e-6);
  EXPECT_NEAR(metric(r, "workers.flagger.conflicts"), 1.0, 0.0);
  EXPECT_NEAR(metric(r, "workers.flagger.exposure"), 2.0 * h / 5.0, 1e-6);
  EXPECT_NEAR(metric(r, "workers.flagger.station_exposure"), 2.0 * h / 5.0, 1e-6);
  EXPECT_NEAR(metric(r, "workers.flagger.stations"), 1.0, 0.0);
  EXPECT_NEAR(metric(r, "workers.flagger.min_separation"), 2.0, 1e-9);
  EXPECT_EQ(metric(r, "workers.flagger.trips"), 0.0);
}

TEST(StationaryWork, AFlaggerWhoLeavesBeforeTheTruckComesHasNoConflict) {
  // The truck reaches the flagger's reach at t = (50 - 2.87 - 10) / 5 = 7.4.
  const Scenario sc = load(std::string(kTruck) + R"(workers:
  - {id: flagger, radius: 0.5, speed: 1.5, work_at: {point: [50, 12], until: 7}}
)");
  const RunResult r = run_scenario(sc);
  EXPECT_TRUE(r.replications[0].station_conflicts.empty());
  EXPECT_EQ(r.replications[0].stations.at(0).exposure, 0.0);
}

TEST(StationaryWork, ACrewZoneThreeMetresOffTheRouteIsExposedWhileTheTruckPasses) {
  // Zone [40, 60] x [13, 20], its edge 3 above the route: R = 3.5, so a
  // conflict while x is in [40 - sqrt(3.5^2 - 3^2), 60 + sqrt(3.5^2 - 3^2)].
  const Scenario sc = load(std::string(kTruck) + R"(workers:
  - id: crew
    radius: 0.5
    speed: 1.5
    work_at: [{polygon: [[40, 13], [60, 13], [60, 20], [40, 20]]}]
)");
  const RunResult r = run_scenario(sc);
  const ReplicationResult& rep = r.replications[0];
  ASSERT_EQ(rep.station_conflicts.size(), 1u);
  const double h = std::sqrt(3.5 * 3.5 - 9.0);
  EXPECT_NEAR(rep.station_conflicts[0].begin, (40.0 - h - 10.0) / 5.0, 1e-6);
  EXPECT_NEAR(rep.station_conflicts[0].end, (60.0 + h - 10.0) / 5.0, 1e-6);
  EXPECT_NEAR(rep.station_conflicts[0].min_separation, 3.0, 1e-9);
  EXPECT_TRUE(rep.stations[0].area);
  EXPECT_EQ(rep.stations[0].until, 200.0);  // no activities: until the horizon
}

TEST(StationaryWork, ActivityWorkCountsFromTheActivityStartAndEndsAtItsFinish) {
  const Scenario sc = load(std::string(kTruck) + R"(workers:
  - {id: crew, radius: 0.5, speed: 1.5}
activities:
  - {id: prep, duration: 10s}
  - id: pour
    after: [prep]
    duration: 50s
    work_at:
      - {worker: crew, point: [20, 30], from: 5s}
      - {worker: crew, point: [30, 30], from: 20s, until: 90s}
      - {worker: crew, point: [40, 30], from: 60s}
)");
  const RunResult r = run_scenario(sc);
  const auto& st = r.replications[0].stations;
  ASSERT_EQ(st.size(), 2u);  // the third would start after pour's finish at 60
  EXPECT_EQ(st[0].from, 15.0);
  EXPECT_EQ(st[0].until, 60.0);
  EXPECT_EQ(st[1].from, 30.0);
  EXPECT_EQ(st[1].until, 60.0);  // cut at the finish
  EXPECT_EQ(st[0].activity, "pour");
  EXPECT_EQ(st[1].source, "activities[1].work_at[1]");
}

// A corridor 4 wide (y in [8, 12]) between x = 40 and 60; the flagger stands
// in its middle until t = 100, so a worker (r 0.5, buffer 1: 2 from the
// flagger's centre; 1 from the walls) cannot pass it.
const char* kCorridor = R"(sitesim: 2
site:
  boundary: [[0, 0], [100, 0], [100, 20], [0, 20]]
  obstacles:
    - {id: south, rect: {min: [40, 0], max: [60, 8]}}
    - {id: north, rect: {min: [40, 12], max: [60, 20]}}
workers:
  - {id: flagger, radius: 0.5, speed: 1.5, work_at: {point: [50, 10], until: 100}}
  - id: walker
    radius: 0.5
    speed: 1.0
    trips:
      - {from: [10, 10], to: [90, 10], depart: 0}
      - {from: [10, 10], to: [90, 10], depart: 200}
planning: {safety_buffer: 1}
run: {horizon: 1000}
)";

TEST(StationaryWork, AStandingFlaggerMakesTheOthersWaitUntilItLeaves) {
  // The walker reaches x = 48 (2 from the flagger) at t = 38, waits there
  // until 100, and walks the remaining 42 m: arrival 142, wait 62. The naive
  // walk meets the flagger over x in [48, 52], t in [38, 42].
  const RunResult r = run_scenario(load(kCorridor));
  const ReplicationResult& rep = r.replications[0];
  ASSERT_EQ(rep.trips.size(), 2u);
  EXPECT_EQ(rep.trips[0].status, planning::PlanStatus::safe);
  EXPECT_NEAR(rep.trips[0].arrive, 142.0, 1e-3);
  EXPECT_NEAR(rep.trips[0].wait, 62.0, 1e-3);
  EXPECT_EQ(rep.trips[0].residual_conflicts, 0);
  ASSERT_EQ(rep.conflicts.size(), 1u);
  EXPECT_EQ(rep.conflicts[0].body, "worker:flagger");
  EXPECT_FALSE(rep.conflicts[0].residual);
  EXPECT_NEAR(rep.conflicts[0].begin, 38.0, 1e-6);
  EXPECT_NEAR(rep.conflicts[0].end, 42.0, 1e-6);
  EXPECT_NEAR(rep.trips[1].wait, 0.0, 1e-9);                           // gone by then
  for (const auto& b : rep.bodies) EXPECT_NE(b.id, "worker:flagger");  // not equipment
}

TEST(StationaryWork, AWorkersOwnStationIsNotInItsWay) {
  std::string text = kCorridor;
  text.replace(text.find("id: walker"), 10,
               "id: walker\n    work_at: {point: [50, 10], until: 100}");
  text.replace(text.find("  - {id: flagger"),
               text.find("  - id: walker") - text.find("  - {id: flagger"), "");
  const RunResult r = run_scenario(load(text));
  EXPECT_NEAR(r.replications[0].trips[0].wait, 0.0, 1e-9);
  EXPECT_TRUE(r.replications[0].conflicts.empty());
}

// Monday 07:00 is t = 0; Monday and Tuesday 07:00-16:00 with a lunch break
// 12:00-13:00: working spans [0, 5h], [6h, 9h], [24h, 29h], [30h, 33h].
const char* kCalendar = R"(calendar:
  start: 2026-03-02 07:00
  hours: {mon: 07:00-16:00, tue: 07:00-16:00}
  breaks: [12:00-13:00]
)";

// kTruck on the calendar, its horizon two days.
std::string truck_on_calendar() {
  std::string text = kTruck;
  text.replace(text.find("run: {horizon: 200}"), 19, "run: {horizon: 2d}");
  return text + kCalendar;
}

TEST(StationaryWork, OnTheCalendarTheWorkIsThereInWorkingSpansOnly) {
  // The truck (on the calendar from its start at 0) passes the flagger at
  // t < 20 s, inside the first span; the flagger's work [0, 30h] is the
  // three working spans it meets, each its own station.
  const Scenario sc = load(truck_on_calendar() + R"(workers:
  - id: flagger
    radius: 0.5
    speed: 1.5
    work_at: {point: [50, 12], from: 0, until: 30h}
)");
  const RunResult r = run_scenario(sc);
  const auto& st = r.replications[0].stations;
  ASSERT_EQ(st.size(), 3u);
  const double h = 3600.0;
  const std::vector<std::pair<double, double>> spans{
      {0.0, 5 * h}, {6 * h, 9 * h}, {24 * h, 29 * h}};
  for (std::size_t k = 0; k < st.size(); ++k) {
    EXPECT_EQ(st[k].from, spans[k].first) << k;
    EXPECT_EQ(st[k].until, spans[k].second) << k;
    EXPECT_EQ(st[k].index, static_cast<std::int64_t>(k));
    EXPECT_EQ(st[k].source, "workers[0].work_at[0]");
  }
  EXPECT_EQ(st[0].conflicts, 1);
  EXPECT_EQ(st[1].conflicts + st[2].conflicts, 0);
  EXPECT_NEAR(metric(r, "workers.flagger.stations"), 3.0, 0.0);
  EXPECT_NEAR(metric(r, "workers.flagger.conflicts"), 1.0, 0.0);

  // calendar: none keeps the whole span.
  std::string text = truck_on_calendar() + R"(workers:
  - id: flagger
    radius: 0.5
    speed: 1.5
    work_at: {point: [50, 12], from: 0, until: 30h, calendar: none}
)";
  const RunResult all = run_scenario(load(text));
  ASSERT_EQ(all.replications[0].stations.size(), 1u);
  EXPECT_EQ(all.replications[0].stations[0].until, 30 * h);
}

TEST(StationaryWork, OnTheCalendarRandomSpansCoverExactlyTheWorkingTime) {
  // Oracle: the calendar's own count of working seconds in [from, until],
  // and its is_working at each station's midpoint.
  const Scenario base = load(truck_on_calendar() + R"(workers:
  - {id: flagger, radius: 0.5, speed: 1.5, work_at: {point: [50, 40], from: 0, until: 1h}}
)");
  ASSERT_TRUE(base.calendar);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> when(0.0, 9.0 * 86400.0);
  for (int n = 0; n < 40; ++n) {
    Scenario sc = base;
    double a = when(rng), b = when(rng);
    if (a > b) std::swap(a, b);
    sc.workers[0].work_at[0].from = a;
    sc.workers[0].work_at[0].until = b;
    sc.run.horizon = 10.0 * 86400.0;
    const auto& st = run_scenario(sc).replications[0].stations;
    double covered = 0.0, last = a;
    for (const auto& s : st) {
      EXPECT_LT(s.from, s.until);
      EXPECT_GE(s.from, last);  // sorted, disjoint, inside [from, until]
      EXPECT_LE(s.until, b);
      EXPECT_TRUE(base.calendar->is_working(0.5 * (s.from + s.until)));
      covered += s.until - s.from;
      last = s.until;
    }
    EXPECT_NEAR(covered, base.calendar->working_between(a, b), 1e-6) << a << " " << b;
  }
}

TEST(StationaryWork, OnTheCalendarAStandingFlaggerLeavesForLunch) {
  // As AStandingFlaggerMakesTheOthersWaitUntilItLeaves, but the flagger
  // stays until 30 h and its first span ends at lunch (5 h = 18000 s): the
  // walker departing at 17900 waits at x = 48 from 17938 to 18000 and
  // arrives 42 s later; one departing in the lunch break (5.5 h) passes
  // without waiting.
  std::string text = kCorridor;
  text.replace(text.find("until: 100"), 10, "until: 30h");
  text.replace(text.find("depart: 0"), 9, "depart: 17900");
  text.replace(text.find("depart: 200"), 11, "depart: 19800");
  text.replace(text.find("run: {horizon: 1000}"), 20,
               std::string("run: {horizon: 2d}\n") + kCalendar);
  const RunResult r = run_scenario(load(text));
  const ReplicationResult& rep = r.replications[0];
  ASSERT_EQ(rep.trips.size(), 2u);
  EXPECT_EQ(rep.trips[0].status, planning::PlanStatus::safe);
  EXPECT_NEAR(rep.trips[0].arrive, 18042.0, 1e-3);
  EXPECT_NEAR(rep.trips[0].wait, 62.0, 1e-3);
  EXPECT_NEAR(rep.trips[1].wait, 0.0, 1e-9);
}

TEST(NoGoArea, TripsGoRoundItAndEquipmentDrivesThroughIt) {
  // A no-go square [40, 60]^2 on the straight line from (10, 50) to (90, 50);
  // the truck's route runs through it (no load error: it is for workers only).
  const Scenario sc = load(R"(sitesim: 2
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  obstacles:
    - {id: crane-swing, rect: {min: [40, 40], max: [60, 60]}, for: workers}
equipment:
  - {id: truck, radius: 1, speed: 5, route: [[45, 5], [45, 95]], pattern: once, start: 1000}
workers:
  - {id: w, radius: 0.5, speed: 1, trips: [{from: [10, 50], to: [90, 50], depart: 0}]}
)");
  const RunResult r = run_scenario(sc);
  const TripRecord& t = r.replications[0].trips.at(0);
  ASSERT_EQ(t.status, planning::PlanStatus::safe);
  // Round the square keeping 1 (radius + margin) from it: at least the path
  // over its corners, 2 * hypot(30, 11) > 80.
  EXPECT_GT(t.length, 2.0 * std::hypot(30.0, 11.0) - 1e-6);
  const planning::Polygon sq{{40, 40}, {60, 40}, {60, 60}, {40, 60}};
  const auto& traj = r.replications[0].trajectories.at(0);
  for (double s = traj.start_time(); s <= traj.end_time(); s += 0.01)
    EXPECT_NE(planning::locate(traj.position(s), sq, 0.0), planning::Side::inside) << s;
}

// Seeded random sites: no-go squares, point stations, trucks; every trip's
// executed plan sampled every 0.01 s never enters a no-go area, and a safe
// trip never comes within r_worker + r_flagger + buffer of a standing worker.
TEST(NoGoArea, RandomSitesKeepTripsOutAndSafeTripsClearOfStandingWorkers) {
  std::mt19937_64 rng(4471);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int checked_trips = 0, near_stations = 0;
  for (int trial = 0; trial < 8; ++trial) {
    std::ostringstream y;
    y << "sitesim: 2\nsite:\n  boundary: [[0, 0], [120, 0], [120, 80], [0, 80]]\n  obstacles:\n";
    std::vector<planning::Polygon> nogo;
    for (int k = 0; k < 3; ++k) {
      const double x = 15 + 85 * u(rng), yy = 10 + 55 * u(rng), s = 5 + 8 * u(rng);
      y << "    - {id: ng" << k << ", rect: {min: [" << x << ", " << yy << "], max: [" << x + s
        << ", " << yy + s << "]}, for: workers}\n";
      nogo.push_back({{x, yy}, {x + s, yy}, {x + s, yy + s}, {x, yy + s}});
    }
    y << "equipment:\n  - {id: truck, radius: 1.5, speed: 4, route: [[5, " << 10 + 60 * u(rng)
      << "], [115, " << 10 + 60 * u(rng) << "]], pattern: back-and-forth}\n";
    y << "workers:\n";
    std::vector<planning::Vec2> posts;
    auto free_point = [&]() {
      for (;;) {
        const planning::Vec2 p(3 + 114 * u(rng), 3 + 74 * u(rng));
        bool ok = true;
        for (const auto& q : nogo)
          ok = ok && planning::boundary_distance(p, q) > 2.5 &&
               planning::locate(p, q) == planning::Side::outside;
        if (ok) return p;
      }
    };
    for (int k = 0; k < 2; ++k) {
      posts.push_back(free_point());
      y << "  - {id: flagger" << k << ", radius: 0.5, speed: 1, work_at: {point: ["
        << posts.back().x() << ", " << posts.back().y() << "], from: 0, until: 400}}\n";
    }
    y << "  - id: walker\n    radius: 0.5\n    speed: 1.2\n    trips:\n";
    for (int k = 0; k < 6; ++k) {
      const planning::Vec2 a = free_point(), b = free_point();
      y << "      - {from: [" << a.x() << ", " << a.y() << "], to: [" << b.x() << ", " << b.y()
        << "], depart: " << 20 * k << "}\n";
    }
    y << "planning: {safety_buffer: 0.5}\nrun: {horizon: 3000}\n";
    const Scenario sc = load(y.str());
    const RunResult r = run_scenario(sc);
    const ReplicationResult& rep = r.replications.at(0);
    for (std::size_t t = 0; t < rep.trips.size(); ++t) {
      const TripRecord& tr = rep.trips[t];
      if (tr.status == planning::PlanStatus::unreachable) continue;
      ++checked_trips;
      const auto& traj = rep.trajectories[t];
      for (double s = traj.start_time(); s <= traj.end_time(); s += 0.01) {
        const planning::Vec2 p = traj.position(s);
        for (const auto& q : nogo)
          ASSERT_FALSE(planning::locate(p, q, 0.0) == planning::Side::inside &&
                       planning::boundary_distance(p, q) > 1e-6)
              << "trial " << trial << " trip " << t << " t " << s;
        if (tr.status != planning::PlanStatus::safe || s > 400.0) continue;
        for (const auto& post : posts) {
          const double d = (p - post).norm();
          near_stations += d < 4.0 ? 1 : 0;
          ASSERT_GE(d, (0.5 + 0.5 + 0.5) * (1.0 - 1e-6))
              << "trial " << trial << " trip " << t << " t " << s;
        }
      }
    }
  }
  EXPECT_GT(checked_trips, 30);
  EXPECT_GT(near_stations, 0);  // some trips pass close to a station
}

}  // namespace
}  // namespace sitesim::activities
