// The schedule pass of a breakdown-heavy fleet model: 20 trucks, one loader,
// 5,000 haul cycles, a failure about every second cycle (exponential times
// between failures and repairs), no worker trips. Reports engine events/s,
// beside the same model without breakdowns (the plain hot path).
#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>

namespace {

std::string fleet_yaml(bool breakdowns) {
  return std::string(
             "sitesim: 1\nsite:\n  boundary: [[0, 0], [1000, 0], [1000, 200], [0, 200]]\n"
             "  points: {pit: [20, 100], gate: [500, 150], dump: [980, 100]}\n"
             "resources: {loader: {capacity: 2}}\n"
             "fleets:\n  - id: trucks\n    count: 20\n    radius: 2\n    speed: 8\n    start_at: "
             "pit\n") +
         (breakdowns ? "    breakdowns: {every: {exponential: {mean: 600}}, repair: {exponential: "
                       "{mean: 300}}}\n"
                     : "") +
         "    cycle:\n      - {use: loader, duration: {exponential: {mean: 60}}}\n"
         "      - {travel: [pit, gate, dump]}\n      - {delay: {triangular: {min: 40, mode: 60, "
         "max: 90}}}\n"
         "      - {travel: [dump, gate, pit]}\n"
         "activities:\n  - {id: haul, work: {fleet: trucks, cycles: 5000}}\n"
         "run: {seed: 1, replications: 1, horizon: 1000d}\n";
}

void BM_FleetSchedule(benchmark::State& state) {
  const bool breakdowns = state.range(0) != 0;
  const auto loaded = sitesim::activities::load_scenario_text(fleet_yaml(breakdowns), "fleet.yaml");
  if (!loaded.scenario) {
    state.SkipWithError(loaded.diagnostics.empty() ? "load failed"
                                                   : loaded.diagnostics[0].to_string().c_str());
    return;
  }
  // The events of one run, counted once from its trace (one record each).
  sitesim::activities::RunOptions traced;
  traced.trace = true;
  const double events = static_cast<double>(
      sitesim::activities::run_scenario(*loaded.scenario, traced).replications.at(0).trace.size());
  std::int64_t failures = 0;
  for (auto _ : state) {
    const auto r = sitesim::activities::run_scenario(*loaded.scenario, {});
    failures = r.replications.at(0).fleets.at(0).breakdowns;
    benchmark::DoNotOptimize(r.metrics.size());
  }
  state.counters["events"] = events;
  state.counters["breakdowns"] = static_cast<double>(failures);
  state.counters["events/s"] = benchmark::Counter(events * static_cast<double>(state.iterations()),
                                                  benchmark::Counter::kIsRate);
}
// 0: without breakdowns, 1: with.
BENCHMARK(BM_FleetSchedule)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
