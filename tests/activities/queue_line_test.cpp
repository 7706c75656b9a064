// Queues in line and off-site legs (docs/scenario-format.md, "Queues in line",
// "Off-site legs") against closed forms: N units at spacing d occupy the N
// places of the line; a deterministic cycle with an off-site leg takes the sum
// of its steps; a unit away from the site is no body for a worker.
#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>

namespace sitesim::activities {
namespace {

Scenario load(const std::string& text) {
  LoadResult r = load_scenario_text(text, "queue.yaml");
  EXPECT_TRUE(r.scenario) << (r.diagnostics.empty() ? "" : r.diagnostics[0].to_string());
  if (!r.scenario) return Scenario{};
  return *r.scenario;
}

// Linear interpolation of a unit's knots at t (clamped; the later knot of a jump).
Vec2 at_time(const std::vector<BodyKnot>& k, double t) {
  if (t <= k.front().t) return k.front().p;
  for (std::size_t i = 1; i < k.size(); ++i) {
    if (k[i].t < t) continue;
    if (k[i].t == k[i - 1].t) return k[i].p;
    const double f = (t - k[i - 1].t) / (k[i].t - k[i - 1].t);
    return k[i - 1].p + (k[i].p - k[i - 1].p) * f;
  }
  return k.back().p;
}

// `n` trucks (box l x w, speed v) start behind a pump's line and all join it at
// t = 0; the pump serves each for `service` s.
std::string pump_line(int n, double d, double l, double w, double v, double service,
                      const std::string& approach, const std::string& at = "[100, 50]") {
  std::ostringstream y;
  y << std::setprecision(17);  // the scenario holds exactly the drawn numbers
  y << "sitesim: 1\nsite:\n  boundary: [[0, 0], [300, 0], [300, 300], [0, 300]]\n"
    << "resources:\n  pump: {at: " << at << ", approach: " << approach << ", spacing: " << d
    << "}\n"
    << "fleets:\n  - id: trucks\n    count: " << n << "\n    footprint: {length: " << l
    << ", width: " << w << "}\n    speed: " << v << "\n    start_at: [2, 50]\n    cycle:\n"
    << "      - {use: pump, duration: " << service
    << "}\n      - {travel: [[100, 50], [150, 50], [150, 90], [2, 90], [2, 50]]}\n"
    << "activities:\n  - {id: pour, work: {fleet: trucks, cycles: " << n << "}}\n"
    << "run: {horizon: 30d}\n";
  return y.str();
}

TEST(QueueLine, NUnitsAtSpacingDOccupyTheNPlacesOfTheLine) {
  std::mt19937 gen(7);
  for (int c = 0; c < 30; ++c) {
    const int n = std::uniform_int_distribution<int>(1, 9)(gen);
    const double l = std::uniform_real_distribution<double>(2.0, 8.0)(gen);
    const double d = l * std::uniform_real_distribution<double>(1.0, 1.5)(gen);
    const double v = std::uniform_real_distribution<double>(1.0, 10.0)(gen);
    const Scenario sc = load(pump_line(n, d, l, 2.5, v, 5000, "[1, 0]"));
    RunOptions o;
    o.body_knots = true;
    const RunResult r = run_scenario(sc, o);
    const auto& bodies = r.replications.at(0).body_knots;
    ASSERT_EQ(bodies.size(), static_cast<std::size_t>(n));
    // Once all have driven up (at most 100 / v s each, in line), unit k stands at place k.
    const double t = 2.0 * 100.0 / v + 10.0;
    std::vector<double> xs;
    for (const auto& b : bodies) {
      const Vec2 p = at_time(b.knots, t);
      EXPECT_NEAR(p.y(), 50.0, 1e-9);
      xs.push_back(p.x());
    }
    std::sort(xs.begin(), xs.end());
    for (int k = 0; k < n; ++k)
      EXPECT_NEAR(xs[static_cast<std::size_t>(n - 1 - k)], 100.0 - k * d, 1e-9) << "case " << c;
  }
}

TEST(QueueLine, APolylineLineHoldsItsPlacesAtArcLengthSpacing) {
  // Line from (100, 50) back to (60, 50), then up to (60, 150): places every 10.
  const Scenario sc = load(pump_line(7, 10, 6, 2, 4, 5000, "[[60, 50], [60, 150]]"));
  RunOptions o;
  o.body_knots = true;
  const RunResult r = run_scenario(sc, o);
  std::vector<Vec2> got;
  for (const auto& b : r.replications.at(0).body_knots) got.push_back(at_time(b.knots, 400.0));
  const std::vector<Vec2> want{{100, 50}, {90, 50}, {80, 50}, {70, 50},
                               {60, 50},  {60, 60}, {60, 70}};
  for (const Vec2& w : want)
    EXPECT_TRUE(std::any_of(got.begin(), got.end(), [&](const Vec2& g) {
      return (g - w).norm() < 1e-9;
    })) << w.transpose();
}

TEST(QueueLine, UnitsOnTheLineNeverOverlapAndMoveUpAtTheirSpeed) {
  // Random lines, spacings, speeds and service times: sampled every 0.05 s,
  // two trucks on the line keep their boxes apart (centre distance along a
  // straight line >= spacing), and every move-up of d takes d / v.
  std::mt19937 gen(11);
  for (int c = 0; c < 20; ++c) {
    const int n = std::uniform_int_distribution<int>(2, 6)(gen);
    const double l = std::uniform_real_distribution<double>(2.0, 6.0)(gen);
    const double d = l * std::uniform_real_distribution<double>(1.0, 1.3)(gen);
    const double v = std::uniform_real_distribution<double>(2.0, 8.0)(gen);
    const double service = std::uniform_real_distribution<double>(1.0, 30.0)(gen);
    const Scenario sc = load(pump_line(n, d, l, 2.0, v, service, "[1, 0]"));
    RunOptions o;
    o.body_knots = true;
    const RunResult r = run_scenario(sc, o);
    const auto& bodies = r.replications.at(0).body_knots;
    for (double t = 0.0; t < r.replications[0].makespan; t += 0.05) {
      std::vector<double> on_line;
      for (const auto& b : bodies) {
        const Vec2 p = at_time(b.knots, t);
        if (std::abs(p.y() - 50.0) < 1e-9 && p.x() <= 100.0 + 1e-9 && p.x() > 2.0)
          on_line.push_back(p.x());
      }
      std::sort(on_line.begin(), on_line.end());
      for (std::size_t i = 1; i < on_line.size(); ++i)
        ASSERT_GE(on_line[i] - on_line[i - 1], d - 1e-6) << "case " << c << " t " << t;
    }
    for (const auto& b : bodies)
      for (std::size_t i = 1; i < b.knots.size(); ++i) {
        const double len = (b.knots[i].p - b.knots[i - 1].p).norm(),
                     dt = b.knots[i].t - b.knots[i - 1].t;
        if (len > 1e-9) {
          EXPECT_NEAR(dt, len / v, 1e-6);  // every drive at the fleet's speed
        }
      }
    EXPECT_EQ(r.replications[0].resources.at(0).grants, static_cast<std::uint64_t>(n));
  }
}

TEST(QueueLine, SpacingShorterThanTheFootprintIsALocatedError) {
  LoadResult r = load_scenario_text(pump_line(3, 5, 6, 2, 4, 10, "[1, 0]"), "short.yaml");
  ASSERT_FALSE(r.scenario);
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_NE(r.diagnostics[0].to_string().find("resources.pump.spacing"), std::string::npos)
      << r.diagnostics[0].to_string();
  EXPECT_NE(r.diagnostics[0].to_string().find("footprint length 6"), std::string::npos);
}

// The finite-source haul of runner_queueing_test with the loader's queue in
// line: every cycle is served once, and the queue figures agree with each
// other (time-average queue length x makespan = total waiting time).
TEST(QueueLine, FiniteSourceWithPositionsServesEveryCycleAndKeepsLittlesLaw) {
  for (int trucks : {1, 3, 5, 8}) {
    std::ostringstream y;
    y << "sitesim: 1\nsite:\n  boundary: [[0, 0], [400, 0], [400, 100], [0, 100]]\n"
      << "  points: {pit: [10, 50], dump: [310, 50], tail: [200, 50]}\n"
      << "resources: {loader: {capacity: 1, at: pit, approach: [-1, 0], spacing: 5}}\nfleets:\n  - "
         "id: trucks\n"
      << "    count: " << trucks
      << "\n    radius: 2\n    speed: 10\n    start_at: tail\n    cycle:\n"
      << "      - {use: loader, duration: {exponential: {mean: 60}}}\n      - {travel: [pit, [10, "
         "20], dump]}\n"
      << "      - {delay: 30}\n      - {travel: [dump, tail]}\n"
      << "activities:\n  - {id: haul, work: {fleet: trucks, cycles: 400}}\nrun: {seed: 3, "
         "replications: 4, horizon: 100d}\n";
    const Scenario sc = load(y.str());
    const RunResult r = run_scenario(sc, {});
    for (const auto& rep : r.replications) {
      EXPECT_EQ(rep.fleets.at(0).cycles, 400);
      EXPECT_EQ(rep.resources.at(0).grants, 400u);
      const double total_wait = rep.resources[0].mean_wait * 400.0;
      EXPECT_NEAR(rep.resources[0].mean_queue * rep.makespan, total_wait, 1e-6 * rep.makespan)
          << trucks;
      EXPECT_LE(rep.resources[0].utilization, 1.0);
    }
  }
}

TEST(QueueLine, DeterministicLoaderBoundHaulAddsTheMoveUpToEachService) {
  // Loader-bound (the line never empties): after a truck leaves, the next one
  // waits until the leaver is a spacing away (d / v) and drives up (d / v):
  // each load takes load + 2 d / v.
  const double load = 60, d = 8, v = 4;
  std::ostringstream y;
  y << "sitesim: 1\nsite:\n  boundary: [[0, 0], [400, 0], [400, 100], [0, 100]]\n"
    << "resources: {loader: {at: [100, 50], approach: [1, 0], spacing: " << d
    << "}}\nfleets:\n  - id: trucks\n"
    << "    count: 4\n    radius: 2\n    speed: " << v << "\n    start_at: [60, 50]\n    cycle:\n"
    << "      - {use: loader, duration: " << load
    << "}\n      - {travel: [[100, 50], [110, 50], [110, 80], [60, 80], [60, 50]]}\n"
    << "activities:\n  - {id: haul, work: {fleet: trucks, cycles: 40}}\n";
  const Scenario sc = load_scenario_text(y.str(), "bound.yaml").scenario.value();
  const RunResult r = run_scenario(sc, {});
  const double step = load + 2 * d / v;
  // The first truck reaches the place at 40 / v; 40 loads then follow back to
  // back; the last cycle ends with its 120 m drive back.
  EXPECT_NEAR(r.replications[0].makespan, 40.0 / v + load + 39 * step + 120.0 / v, 1e-6);
}

std::string offsite_haul(const std::string& leg) {
  return "sitesim: 1\nsite:\n  boundary: [[0, 0], [200, 0], [200, 100], [0, 100]]\n"
         "  points: {plant_gate: [190, 50], pump: [20, 50]}\n"
         "fleets:\n  - id: mixers\n    count: 1\n    radius: 2\n    speed: 5\n    start_at: pump\n "
         "   cycle:\n"
         "      - {travel: [pump, plant_gate]}\n      - " +
         leg +
         "\n      - {travel: [plant_gate, pump]}\n"
         "      - {delay: 120}\n"
         "activities:\n  - {id: pour, work: {fleet: mixers, cycles: 3}}\n"
         "workers:\n  - id: w\n    radius: 0.5\n    speed: 1\n    trips:\n"
         "      - {path: [[190, 10], [190, 90]], depart: 100}\n";
}

TEST(OffsiteLeg, CycleTimeIsTheSumOfItsStepsAndTheUnitIsOffTheSite) {
  const Scenario sc = load(offsite_haul("{offsite: {duration: 30min}}"));
  RunOptions o;
  o.body_knots = true;
  const RunResult r = run_scenario(sc, o);
  const double cycle = 170.0 / 5 + 1800 + 170.0 / 5 + 120;
  EXPECT_DOUBLE_EQ(r.replications[0].makespan, 3 * cycle);
  const auto& k = r.replications[0].body_knots.at(0).knots;
  // Off the site from 34 s to 1834 s: listed at the gate, not on the site.
  int off = 0;
  for (const auto& x : k) {
    if (x.on_site) continue;
    ++off;
    EXPECT_EQ(x.p, Vec2(190, 50));
  }
  EXPECT_EQ(off, 6);  // two knots per leg, three legs
  EXPECT_FALSE(std::any_of(k.begin(), k.end(), [](const BodyKnot& x) { return x.p.x() > 200.0; }));
  // The walk across the gate at 100 s..180 s meets no body: the mixer is away.
  EXPECT_EQ(r.replications[0].trips.at(0).naive_conflicts, 0);
  // The same cycle with the leg spent standing at the gate is a body there.
  const RunResult parked = run_scenario(load(offsite_haul("{delay: 30min}")), {});
  EXPECT_DOUBLE_EQ(parked.replications[0].makespan, 3 * cycle);
  EXPECT_GT(parked.replications[0].trips.at(0).naive_conflicts, 0);
}

}  // namespace
}  // namespace sitesim::activities
