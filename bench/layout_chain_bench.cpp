// The chained roadmaps of a window's layouts (roadmap_chain.h) on the
// 1000-obstacle site of roadmap_bench (640 x 640, spacing 2): four fences
// across the corridors the trip (21, 21) -> (220, 220) crosses, put up and
// taken down so that the window sees four layouts; the chained roadmap of
// those four plus the obstacles present all along and every obstacle of the
// window (six parts, as activities/src/trip_search.cpp asks the cache for),
// built once per set of layouts, against one layout's roadmap; and one trip's
// search among 100 moving bodies on the chained roadmap against the same
// search on one layout's roadmap.
#include "sitesim/planning/roadmap.h"
#include "sitesim/planning/roadmap_chain.h"
#include "sitesim/planning/roadmap_search.h"

#include "bench_site.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <utility>

namespace {

using namespace sitesim::planning;

struct Site {
  Polygon boundary;
  std::vector<Polygon> base;    // present all along
  std::vector<Polygon> fences;  // changing
  std::vector<MovingBody> bodies;
};

// roadmap_bench's site and trip_search_bench's 100 trucks (bench_site.h);
// fences 1 m thick across four corridor crossings on the trip's diagonal.
Site make_site() {
  std::mt19937_64 g(42);
  sitesim::bench::BenchSite site = sitesim::bench::random_site(1000, g);
  Site s;
  s.boundary = std::move(site.boundary);
  s.base = std::move(site.obstacles);
  for (int k = 0; k < 4; ++k) {
    const double c = 60.0 + 40.0 * k;  // a corridor crossing (x = y = c)
    s.fences.push_back({{c - 0.5, c - 3}, {c + 0.5, c - 3}, {c + 0.5, c + 3}, {c - 0.5, c + 3}});
  }
  s.bodies = sitesim::bench::random_trucks(100, g);
  return s;
}

std::vector<Polygon> layout(const Site& s, std::initializer_list<int> fences) {
  std::vector<Polygon> out = s.base;
  for (int f : fences) out.push_back(s.fences[static_cast<std::size_t>(f)]);
  return out;
}

// The window's layouts: fences {0, 1}, {1}, {1, 2}, {2, 3}; present all
// along: none of them; every: all four.
struct Parts {
  std::vector<Roadmap> roadmaps;
  std::vector<Polygon> every;
};

Parts make_parts(const Site& s) {
  Parts p;
  for (const auto& l : {layout(s, {0, 1}), layout(s, {1}), layout(s, {1, 2}), layout(s, {2, 3}),
                        layout(s, {}), layout(s, {0, 1, 2, 3})})
    p.roadmaps.push_back(build_roadmap(s.boundary, l, {2.0, false}));
  p.every = layout(s, {0, 1, 2, 3});
  return p;
}

Roadmap chain(const Site& s, const Parts& p) {
  std::vector<const Roadmap*> ptrs;
  for (const Roadmap& r : p.roadmaps) ptrs.push_back(&r);
  return chain_roadmaps(s.boundary, s.base, p.every, ptrs, {2.0, false});
}

void BM_LayoutRoadmapBuild(benchmark::State& state) {
  const Site s = make_site();
  const auto l = layout(s, {0, 1});
  for (auto _ : state) benchmark::DoNotOptimize(build_roadmap(s.boundary, l, {2.0, false}));
}
BENCHMARK(BM_LayoutRoadmapBuild)->Unit(benchmark::kMillisecond);

void BM_ChainedRoadmapBuild(benchmark::State& state) {
  const Site s = make_site();
  const Parts p = make_parts(s);
  std::size_t edges = 0;
  for (auto _ : state) {
    const Roadmap r = chain(s, p);
    edges = r.edges().size();
    benchmark::DoNotOptimize(edges);
  }
  state.counters["edges"] = static_cast<double>(edges);
  state.counters["part_edges"] = static_cast<double>(p.roadmaps[0].edges().size());
}
BENCHMARK(BM_ChainedRoadmapBuild)->Unit(benchmark::kMillisecond);

// One trip's join, shortest route and search (short window) on `roadmap`;
// the roadmap and its thinned chains are warm after the first iteration, as
// for the runner's later trips.
void search(benchmark::State& state, const Roadmap& roadmap,
            const std::vector<MovingBody>& bodies) {
  const PathQuery q{{21, 21}, {220, 220}, 1.0};
  RoadmapTrip trip{0.5, 1.3, 1.0, 0.0, 0.0};
  double arrive = 0.0;
  for (auto _ : state) {
    RoadmapSearch search(roadmap, q);
    trip.horizon = 2.0 * search.shortest().length / trip.worker_speed + 300.0;
    const auto r = search.earliest(bodies, trip);
    arrive = r ? r->arrive : -1.0;
    benchmark::DoNotOptimize(arrive);
  }
  state.counters["arrive"] = arrive;
}

void BM_TripSearchOneLayout(benchmark::State& state) {
  const Site s = make_site();
  const Roadmap r = build_roadmap(s.boundary, layout(s, {}), {2.0, false});
  search(state, r, s.bodies);
}
BENCHMARK(BM_TripSearchOneLayout)->Unit(benchmark::kMillisecond);

void BM_TripSearchChained(benchmark::State& state) {
  const Site s = make_site();
  const Parts p = make_parts(s);
  const Roadmap r = chain(s, p);
  search(state, r, s.bodies);
}
BENCHMARK(BM_TripSearchChained)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
