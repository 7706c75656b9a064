// The whole runner on a large generated project: >= 50 trucks,
// 200 workers, 30 simulated days, >= 100,000 worker trips. Reports wall time,
// time per trip and peak memory (ru_maxrss).
#include "project_generator.h"

#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <thread>

namespace {

void BM_LargeProjectRun(benchmark::State& state) {
  sitesim::bench::LargeProject p;
  p.days = static_cast<int>(state.range(0));
  p.format = static_cast<int>(state.range(2));
  const auto loaded =
      sitesim::activities::load_scenario_text(sitesim::bench::large_project_yaml(p), "large.yaml");
  if (!loaded.scenario) {
    state.SkipWithError(loaded.diagnostics.empty() ? "load failed"
                                                   : loaded.diagnostics[0].to_string().c_str());
    return;
  }
  sitesim::activities::RunOptions opts;
  opts.jobs = static_cast<int>(state.range(1));
  std::size_t trips = 0;
  for (auto _ : state) {
    const auto result = sitesim::activities::run_scenario(*loaded.scenario, opts);
    trips = result.replications.at(0).trips.size();
    benchmark::DoNotOptimize(result.metrics.size());
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["trips"] = static_cast<double>(trips);
  state.counters["trips_per_s"] =
      benchmark::Counter(static_cast<double>(trips) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
  state.counters["peak_rss_MiB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
}
// (days, jobs, format): the 30-day target case with 1 and 2 threads, and a
// 3-day case, in format 1 (one ranked path) and format 2 (the roadmap search,
// its default).
BENCHMARK(BM_LargeProjectRun)
    ->Args({1, 1, 1})
    ->Args({3, 2, 1})
    ->Args({30, 1, 1})
    ->Args({30, 2, 1})
    ->Args({3, 2, 2})
    ->Args({30, 2, 2})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace
