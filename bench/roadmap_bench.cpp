// Roadmap build and query times. Random sites of n non-overlapping
// rectangles on a grid of cells (one rectangle per cell, jittered), so the
// site area grows with n and obstacle density stays fixed; spacing 2.
#include "sitesim/planning/path_search.h"
#include "sitesim/planning/roadmap.h"

#include "bench_site.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <random>

namespace {

using sitesim::planning::Polygon;
using sitesim::planning::Vec2;

using sitesim::bench::BenchSite;

BenchSite random_site(int n, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  return sitesim::bench::random_site(n, g);
}

void BM_RoadmapBuild(benchmark::State& state) {
  const BenchSite s = random_site(static_cast<int>(state.range(0)), 42);
  std::size_t edges = 0;
  for (auto _ : state) {
    const auto r = sitesim::planning::build_roadmap(s.boundary, s.obstacles, {2.0, false});
    edges = r.edges().size();
    benchmark::DoNotOptimize(edges);
  }
  state.counters["edges"] = static_cast<double>(edges);
  state.counters["obstacles_per_s"] = benchmark::Counter(
      static_cast<double>(state.range(0)), benchmark::Counter::kIsIterationInvariantRate);
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_RoadmapBuild)
    ->RangeMultiplier(10)
    ->Range(10, 10000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity();

// Corner-to-corner queries on the 1000-obstacle roadmap (the longest routes);
// argument 1 = simplified path (the default), 0 = raw roadmap polyline.
void BM_RoadmapShortestPath(benchmark::State& state) {
  const BenchSite s = random_site(1000, 42);
  const auto r = sitesim::planning::build_roadmap(s.boundary, s.obstacles, {2.0, false});
  sitesim::planning::PathQuery q{{1.0, 1.0}, {s.side - 1.0, s.side - 1.0}, 1.0};
  q.simplify = state.range(0) != 0;
  std::size_t points = 0;
  for (auto _ : state) {
    auto p = sitesim::planning::shortest_path(r, q);
    points = p.points.size();
    benchmark::DoNotOptimize(p.length);
  }
  state.counters["points"] = static_cast<double>(points);
}
BENCHMARK(BM_RoadmapShortestPath)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Yen's k loopless paths, corner to corner; arguments: obstacles, k.
void BM_RoadmapKShortestPaths(benchmark::State& state) {
  const BenchSite s = random_site(static_cast<int>(state.range(0)), 42);
  const auto r = sitesim::planning::build_roadmap(s.boundary, s.obstacles, {2.0, false});
  const sitesim::planning::PathQuery q{{1.0, 1.0}, {s.side - 1.0, s.side - 1.0}, 1.0};
  for (auto _ : state) {
    auto p = sitesim::planning::k_shortest_paths(r, q, static_cast<int>(state.range(1)));
    benchmark::DoNotOptimize(p.size());
  }
}
BENCHMARK(BM_RoadmapKShortestPaths)->Args({100, 5})->Args({1000, 5})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
