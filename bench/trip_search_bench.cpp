// One worker trip by the roadmap search (planning.search: roadmap) on the
// 1000-obstacle site of roadmap_bench (640 x 640, spacing 2) among 100 moving
// and 20 standing bodies. The standing bodies' roadmap (the layout plus their
// footprints, as activities/src/trip_search.cpp builds it) is built once
// outside the timed loop and timed on its own (BM_StandingSetRoadmapBuild):
// the runner caches it across trips.
#include "sitesim/planning/roadmap.h"
#include "sitesim/planning/roadmap_search.h"
#include "sitesim/planning/velocity_plan.h"

#include "bench_site.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>

namespace {

using namespace sitesim::planning;

struct Scene {
  Polygon boundary;
  std::vector<Polygon> obstacles;  // the layout, then the 20 footprints
  std::vector<MovingBody> bodies;  // 100 moving, then 20 standing
  double side = 0.0;
};

Polygon footprint(const Vec2& c, double rho) {
  Polygon p;
  const double pi = std::acos(-1.0), outer = rho / std::cos(pi / 16);
  for (int i = 0; i < 16; ++i)
    p.emplace_back(c.x() + outer * std::cos(pi * i / 8), c.y() + outer * std::sin(pi * i / 8));
  return p;
}

// roadmap_bench's site (cells of 20 x 20, one rectangle each), 100 trucks
// shuttling between random points at 2-5 m/s, 20 bodies standing in the
// corridors (cell corners), safety buffer 1.
Scene make_scene(bool goal_blocked) {
  std::mt19937_64 g(42);
  sitesim::bench::BenchSite site = sitesim::bench::random_site(1000, g);
  Scene s;
  s.side = site.side;
  s.boundary = std::move(site.boundary);
  s.obstacles = std::move(site.obstacles);
  s.bodies = sitesim::bench::random_trucks(100, g);
  for (int b = 0; b < 20; ++b) {
    const Vec2 c = b == 0 && goal_blocked ? Vec2(220, 220)
                                          : Vec2(20.0 * static_cast<double>(2 + g() % 10),
                                                 20.0 * static_cast<double>(2 + g() % 10));
    s.bodies.push_back({"parked" + std::to_string(b), 2.0, {{{0.0, c}}}});
    if (!(b == 0 && goal_blocked)) s.obstacles.push_back(footprint(c, 2.0 + 1.0));
  }
  return s;
}

const RoadmapTrip kTrip{0.5, 1.3, 1.0, 0.0, 0.0};

void run_trip(benchmark::State& state, bool goal_blocked, std::size_t routes = 1) {
  const Scene s = make_scene(goal_blocked);
  const Roadmap roadmap = build_roadmap(s.boundary, s.obstacles, {2.0, false});
  const PathQuery q{{21, 21}, {220, 220}, 1.0};
  RoadmapTrip trip = kTrip;
  std::size_t expanded = 0;
  int safe = 0;
  double exposure = 0.0, planned = 0.0;
  for (auto _ : state) {
    RoadmapSearch search(roadmap, q);
    trip.horizon = 2.0 * search.shortest().length / trip.worker_speed + 300.0;  // the short window
    const auto route = search.earliest(s.bodies, trip);
    expanded = search.expanded();
    if (route) {
      // The executed plan comes with the route (planned and checked by the search).
      safe = route->plan.status == PlanStatus::safe;
      benchmark::DoNotOptimize(route->plan.arrive);
    } else {
      // As the runner: the long window, then the least-exposure plan of the shortest route.
      const double walk = search.shortest().length / trip.worker_speed;
      trip.horizon = std::max(10.0 * walk, walk + 3600.0);
      if (search.earliest(s.bodies, trip)) state.SkipWithError("a plan in the long window");
      // No plan on any route: the least-exposure plan over the roadmap's
      // loopless routes, the first `routes` of them by length (1: the
      // shortest route's only, as before least exposure over the roadmap).
      const auto least = least_exposure_route(search, s.bodies, trip, routes);
      const auto& plan = least.route.plan;
      exposure = least.exposure;
      planned = static_cast<double>(least.routes);
      benchmark::DoNotOptimize(plan.arrive);
    }
  }
  state.counters["expanded"] = static_cast<double>(expanded);
  state.counters["safe"] = safe;
  if (goal_blocked) {
    state.counters["exposure"] = exposure;
    state.counters["planned"] = planned;  // routes given a least-exposure plan
  }
}

void BM_TripSearchSafe(benchmark::State& state) { run_trip(state, false); }
BENCHMARK(BM_TripSearchSafe)->Unit(benchmark::kMillisecond);

// The goal under a parked body for the whole window: no safe plan.
// Argument: the routes the least-exposure plan is chosen among (the runner's
// count is kExposureRoutes in activities/src/trip_search.cpp).
void BM_TripSearchUnavoidable(benchmark::State& state) {
  run_trip(state, true, static_cast<std::size_t>(state.range(0)));
}
BENCHMARK(BM_TripSearchUnavoidable)->Arg(1)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);

void BM_StandingSetRoadmapBuild(benchmark::State& state) {
  const Scene s = make_scene(false);
  for (auto _ : state) {
    const auto r = build_roadmap(s.boundary, s.obstacles, {2.0, false});
    benchmark::DoNotOptimize(r.edges().size());
  }
}
BENCHMARK(BM_StandingSetRoadmapBuild)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
