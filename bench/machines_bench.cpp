// One worker trip (the exact STOP/MOVE plan) among 10 swinging excavators
// and 2 tower cranes (docs/spacetime.md, "Articulated machines"): the
// machines' slices are built inside the timed plan, as a trip's window does.
// Site 200 x 60; excavators every 18 m along y = 30 (reach 9, swing 90 deg at
// 30 deg/s), cranes at x = 50 and 150 (jib 30, slewing 120 deg at 6 deg/s);
// the worker walks 4 legs from (0, 12) to (200, 48).
#include "sitesim/planning/machine.h"
#include "sitesim/planning/velocity_plan.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>

namespace {

using namespace sitesim::planning;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::vector<MovingBody> site_machines(double t0, double t1) {
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<MovingBody> out;
  for (int i = 0; i < 10; ++i) {
    ExcavatorSpec e;
    e.base = Vec2(12.0 + 18.0 * i, 30.0);
    e.dig = (i % 2 ? 90.0 : -90.0) * kDeg;
    e.dump = e.dig + 90.0 * kDeg;
    e.swing_rate = 30.0 * kDeg;
    e.dwell_dig = 6.0;
    e.dwell_dump = 3.0;
    e.tail_radius = 3.0;
    e.house_width = 3.0;
    e.reach = 9.0;
    e.boom_width = 1.2;
    auto m = std::make_shared<const Machine>(e, CycleSchedule{15.0 * u(g), std::nullopt, {}}, 0.25);
    for (auto& b : machine_bodies("excavator-" + std::to_string(i), m, t0, t1)) out.push_back(std::move(b));
  }
  for (int i = 0; i < 2; ++i) {
    CraneSpec c;
    c.mast = Vec2(50.0 + 100.0 * i, 30.0);
    c.jib = 30.0;
    c.pick = c.mast + Vec2(-25.0, 0.0);
    c.place = c.mast + Vec2(25.0 * std::cos(60.0 * kDeg), 25.0 * std::sin(60.0 * kDeg));
    c.slew_rate = 6.0 * kDeg;
    c.trolley_speed = 0.5;
    c.dwell_pick = 20.0;
    c.dwell_place = 20.0;
    c.load_length = 4.0;
    c.load_width = 2.0;
    c.drop_radius = 4.0;
    auto m = std::make_shared<const Machine>(c, CycleSchedule{10.0 * i, std::nullopt, {}}, 0.25);
    for (auto& b : machine_bodies("crane-" + std::to_string(i), m, t0, t1)) out.push_back(std::move(b));
  }
  return out;
}

void BM_TripAmongMachines(benchmark::State& state) {
  const double depart = 100.0;
  const WorkerPath path({{0.0, 12.0}, {60.0, 20.0}, {100.0, 40.0}, {150.0, 44.0}, {200.0, 48.0}});
  const std::vector<MovingBody> bodies = site_machines(depart, depart + 600.0);
  PlanOptions opt;
  opt.safety_buffer = 0.5;
  opt.horizon = depart + 600.0;
  double wait = 0.0;
  for (auto _ : state) {
    const VelocityPlan plan = plan_velocity(path, bodies, 0.5, 1.5, depart, opt);
    wait = plan.wait;
    benchmark::DoNotOptimize(plan.arrive);
  }
  state.counters["wait_s"] = wait;
  state.counters["bodies"] = static_cast<double>(bodies.size());
}
BENCHMARK(BM_TripAmongMachines)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
