// One worker trip (the exact STOP/MOVE plan) among 10 swinging excavators
// and 2 tower cranes (docs/spacetime.md, "Articulated machines"): the
// machines' slices are built inside the timed plan, as a trip's window does.
// Site 200 x 60; excavators every 18 m along y = 30 (reach 9, swing 90 deg at
// 30 deg/s), cranes at x = 50 and 150 (jib 30, slewing 120 deg at 6 deg/s).
// The safe trip walks 4 legs from (0, 24) to (200, 48): under the row, across
// the sweeps of four booms (six metres from their bases), up through a fifth
// and under both cranes' loads. The unavoidable one is the first version of
// this bench: its second leg passes 1.8 m from excavator 4's base, inside its
// house's tail at every angle, so no safe plan exists and the time is that of
// the least-exposure fallback (docs/performance.md, "Articulated machines").
#include "sitesim/planning/forbidden_region.h"
#include "sitesim/planning/machine.h"
#include "sitesim/planning/velocity_plan.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>

namespace {

using namespace sitesim::planning;

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kDepart = 100.0, kWindow = 600.0;
constexpr double kRadius = 0.5, kBuffer = 0.5, kSpeed = 1.5;

/// Excavator i of the row: bases 18 m apart, the even ones digging at -90
/// deg (boom down) and dumping at 0, the odd ones at 90 and 180.
ExcavatorSpec row_excavator(int i) {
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
  return e;
}

/// Crane i: mast at x = 50 + 100 i, lifting a 4 x 2 load from 25 m west of
/// it to 25 m at 60 deg (a 120 deg slew).
CraneSpec site_crane(int i) {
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
  return c;
}

/// The 24 part bodies over the trip's window (excavators' cycles offset at random).
std::vector<MovingBody> site_machines() {
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<MovingBody> out;
  auto add = [&](const std::string& id, const std::shared_ptr<const Machine>& m) {
    for (auto& b : machine_bodies(id, m, kDepart, kDepart + kWindow)) out.push_back(std::move(b));
  };
  for (int i = 0; i < 10; ++i)
    add("excavator-" + std::to_string(i),
        std::make_shared<const Machine>(row_excavator(i),
                                        CycleSchedule{15.0 * u(g), std::nullopt, {}}, 0.25));
  for (int i = 0; i < 2; ++i)
    add("crane-" + std::to_string(i),
        std::make_shared<const Machine>(site_crane(i), CycleSchedule{10.0 * i, std::nullopt, {}},
                                        0.25));
  return out;
}

WorkerPath safe_path() {
  return WorkerPath({{0.0, 24.0}, {95.0, 24.0}, {100.0, 42.0}, {150.0, 44.0}, {200.0, 48.0}});
}
WorkerPath unavoidable_path() {
  return WorkerPath({{0.0, 12.0}, {60.0, 20.0}, {100.0, 40.0}, {150.0, 44.0}, {200.0, 48.0}});
}

void trip(benchmark::State& state, const WorkerPath& path) {
  const std::vector<MovingBody> bodies = site_machines();
  PlanOptions opt;
  opt.safety_buffer = kBuffer;
  opt.horizon = kDepart + kWindow;
  VelocityPlan plan;
  for (auto _ : state) {
    plan = plan_velocity(path, bodies, kRadius, kSpeed, kDepart, opt);
    benchmark::DoNotOptimize(plan.arrive);
  }
  state.counters["wait_s"] = plan.wait;
  state.counters["safe"] = plan.status == PlanStatus::safe ? 1.0 : 0.0;
  state.counters["bodies"] = static_cast<double>(bodies.size());
}

void BM_TripAmongMachines(benchmark::State& state) { trip(state, safe_path()); }
BENCHMARK(BM_TripAmongMachines)->Unit(benchmark::kMillisecond);

void BM_TripAmongMachinesUnavoidable(benchmark::State& state) { trip(state, unavoidable_path()); }
BENCHMARK(BM_TripAmongMachinesUnavoidable)->Unit(benchmark::kMillisecond);

// The safe trip's forbidden regions alone (the slices and their pair-index
// queries), with the number of region pieces the sweep then reads.
void BM_MachineRegions(benchmark::State& state) {
  const WorkerPath path = safe_path();
  const std::vector<MovingBody> bodies = site_machines();
  const RegionQuery query{kRadius, kBuffer, kSpeed, kDepart, kDepart + kWindow};
  std::size_t pieces = 0;
  for (auto _ : state) {
    const std::vector<RegionPiece> regions = forbidden_regions(path, bodies, query);
    pieces = regions.size();
    benchmark::DoNotOptimize(regions.data());
  }
  state.counters["pieces"] = static_cast<double>(pieces);
}
BENCHMARK(BM_MachineRegions)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
