// Space-time planning benchmarks: one worker trip (forbidden regions through the
// R-tree, exact STOP/MOVE search, final safety check) against many bodies.
// Target: a 100-segment path vs 100 bodies with 50-segment
// trajectories over a one-hour horizon in <= 1 ms.
#include "sitesim/planning/moving_body.h"
#include "sitesim/planning/velocity_plan.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <string>

namespace {

using namespace sitesim::planning;

/// A 1 km x 1 km site: the worker zig-zags across it in `segments` legs; each
/// body drives a random walk of 50 legs (up to 150 m each, about 1.5 m/s)
/// spread over [0, 3600] s.
struct Scene {
  WorkerPath path;
  std::vector<MovingBody> bodies;
};

Scene make_scene(int segments, int bodies, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> xy(0.0, 1000.0), jitter(-4.0, 4.0);
  std::vector<Vec2> pts;
  for (int i = 0; i <= segments; ++i) {
    const double f = static_cast<double>(i) / segments;
    pts.emplace_back(50.0 + 900.0 * f + jitter(rng),
                     500.0 + 60.0 * std::sin(12.0 * f) + jitter(rng));
  }
  Scene s{WorkerPath(pts), {}};
  for (int b = 0; b < bodies; ++b) {
    Trajectory tr;
    Vec2 at(xy(rng), xy(rng));
    std::uniform_real_distribution<double> step(-150.0, 150.0);
    for (int k = 0; k <= 50; ++k) {
      tr.knots.push_back({3600.0 * k / 50.0, at});
      at = (at + Vec2(step(rng), step(rng))).cwiseMax(0.0).cwiseMin(1000.0);
    }
    s.bodies.push_back({"b" + std::to_string(b), 3.0, tr});
  }
  return s;
}

void run_plan(benchmark::State& state, const Scene& scene) {
  std::size_t waited = 0;
  for (auto _ : state) {
    const VelocityPlan p =
        plan_velocity(scene.path, scene.bodies, 0.5, 1.5, 600.0,
                      {.mode = PlanMode::exact, .safety_buffer = 1.0, .horizon = 3600.0});
    waited += p.wait > 0.0;
    benchmark::DoNotOptimize(p.arrive);
  }
  state.counters["waits"] = static_cast<double>(waited) / static_cast<double>(state.iterations());
  state.counters["plans/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void run_plan(benchmark::State& state, int segments, int bodies) {
  run_plan(state, make_scene(segments, bodies, 42));
}

void BM_PlanVelocityBodies(benchmark::State& state) {
  run_plan(state, 100, static_cast<int>(state.range(0)));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_PlanVelocityBodies)
    ->RangeMultiplier(2)
    ->Range(8, 256)
    ->Complexity()
    ->Unit(benchmark::kMicrosecond);

void BM_PlanVelocitySegments(benchmark::State& state) {
  run_plan(state, static_cast<int>(state.range(0)), 100);
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_PlanVelocitySegments)
    ->RangeMultiplier(2)
    ->Range(8, 256)
    ->Complexity()
    ->Unit(benchmark::kMicrosecond);

/// The target point itself: 100 segments x 100 bodies (<= 1 ms wanted).
void BM_PlanVelocityTarget(benchmark::State& state) { run_plan(state, 100, 100); }
BENCHMARK(BM_PlanVelocityTarget)->Unit(benchmark::kMicrosecond);

/// The target scene with every body an oriented box 6 m x 2.5 m instead of a
/// 3 m disk (same trajectories): the rounded-rectangle regions' cost against
/// the ellipses' (wanted: <= 2x BM_PlanVelocityTarget).
void BM_PlanVelocityTargetBoxes(benchmark::State& state) {
  Scene scene = make_scene(100, 100, 42);
  for (MovingBody& b : scene.bodies) {
    b.radius = 0.0;
    b.box = BoxFootprint{6.0, 2.5};
  }
  run_plan(state, scene);
}
BENCHMARK(BM_PlanVelocityTargetBoxes)->Unit(benchmark::kMicrosecond);

void BM_ForbiddenRegions(benchmark::State& state) {
  const Scene scene = make_scene(100, 100, 42);
  for (auto _ : state) {
    benchmark::DoNotOptimize(forbidden_regions(scene.path, scene.bodies,
                                               {.worker_radius = 0.5,
                                                .safety_buffer = 1.0,
                                                .worker_speed = 1.5,
                                                .depart = 600.0,
                                                .horizon = 3600.0}));
  }
}
BENCHMARK(BM_ForbiddenRegions)->Unit(benchmark::kMicrosecond);

/// A haul road: 50 trucks driving back and forth along 400 m at 5-15 m/s with
/// dwells, over an hour; the worker walks 75 m along the road (there is no
/// safe plan: the exact search proves it, then the least-exposure fallback runs).
Scene haul_road(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Scene s{WorkerPath({Vec2(100, 3), Vec2(175, 3)}), {}};
  for (int b = 0; b < 50; ++b) {
    RouteMotion m;
    m.route = {Vec2(0, 0.5 * u(rng)), Vec2(400, 0.5 * u(rng))};
    m.speed = 5.0 + 10.0 * u(rng);
    m.pattern = MotionPattern::back_and_forth;
    m.start = 600.0 * u(rng);
    m.dwell = 30.0 * u(rng);
    s.bodies.push_back({"truck" + std::to_string(b), 2.5, route_trajectory(m, 3600.0)});
  }
  return s;
}

void BM_PlanVelocityHaulRoad(benchmark::State& state) {
  const Scene scene = haul_road(7);
  std::size_t unavoidable = 0;
  for (auto _ : state) {
    const VelocityPlan p =
        plan_velocity(scene.path, scene.bodies, 0.5, 1.5, 600.0,
                      {.mode = PlanMode::exact, .safety_buffer = 1.0, .horizon = 3600.0});
    unavoidable += p.status == PlanStatus::unavoidable;
    benchmark::DoNotOptimize(p.arrive);
  }
  state.counters["unavoidable"] =
      static_cast<double>(unavoidable) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_PlanVelocityHaulRoad)->Unit(benchmark::kMicrosecond);

/// A worker crossing a haul road at x = 200 (40 m across) while 20 trucks
/// drive back and forth along it (400 m, 5-15 m/s, dwells) for an hour; the
/// accelerating variant gives every truck accel 1, decel 1.5 m/s^2
/// (docs/spacetime.md, "Accelerating bodies": chord sub-pieces of at most
/// sqrt(8 x 0.02 / 1.5) = 0.33 s on each speeding-up and slowing-down phase).
Scene haul_crossing(unsigned seed, bool accelerating) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Scene s{WorkerPath({Vec2(200, -20), Vec2(200, 20)}), {}};
  for (int b = 0; b < 20; ++b) {
    RouteMotion m;
    m.route = {Vec2(0, 4.0 * u(rng) - 2.0), Vec2(400, 4.0 * u(rng) - 2.0)};
    m.speed = 5.0 + 10.0 * u(rng);
    m.pattern = MotionPattern::back_and_forth;
    m.start = 600.0 * u(rng);
    m.dwell = 30.0 * u(rng);
    if (accelerating) m.dynamics = {1.0, 1.5, 0.0};
    MovingBody body{"truck" + std::to_string(b), 2.5, route_trajectory(m, 3600.0)};
    set_drive_allowances(body, m.dynamics);
    s.bodies.push_back(body);
  }
  return s;
}

void run_crossing(benchmark::State& state, bool accelerating) {
  const Scene scene = haul_crossing(11, accelerating);
  std::size_t knots = 0, safe = 0;
  for (const MovingBody& b : scene.bodies) knots += b.trajectory.knots.size();
  for (auto _ : state) {
    const VelocityPlan p =
        plan_velocity(scene.path, scene.bodies, 0.5, 1.5, 1200.0, {PlanMode::exact, 1.0, 3600.0});
    safe += p.status == PlanStatus::safe;
    benchmark::DoNotOptimize(p.arrive);
  }
  state.counters["knots"] = static_cast<double>(knots);
  state.counters["safe"] = static_cast<double>(safe) / static_cast<double>(state.iterations());
}

void BM_PlanVelocityCrossing(benchmark::State& state) { run_crossing(state, false); }
BENCHMARK(BM_PlanVelocityCrossing)->Unit(benchmark::kMicrosecond);

void BM_PlanVelocityCrossingAccel(benchmark::State& state) { run_crossing(state, true); }
BENCHMARK(BM_PlanVelocityCrossingAccel)->Unit(benchmark::kMicrosecond);

}  // namespace
