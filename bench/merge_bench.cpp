// `sitesim merge` on many run records: the whole command (process start,
// reading and checking every record, the table, sweep.csv/svg/report.html),
// timed from outside on 1,000 and 10,000 records. The records are one real
// record of earthmoving.yaml (its real metric set) cloned into a sweep of
// `fleets.trucks.count=1..100` x R replications with varied figures.
#include "sweep_record.h"

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace {

namespace fs = std::filesystem;
using sitesim::cli::RunRecord;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

RunRecord template_record(const fs::path& root) {
  const std::string cmd = std::string(SITESIM_EXE) + " sweep " + SITESIM_SOURCE_DIR +
                          "/scenarios/earthmoving.yaml --set fleets.trucks.count=1 --replications "
                          "1 -q --shard 1/1 -o " +
                          (root / "template").string();
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("cannot run " + cmd);
  const fs::path file = root / "template" / sitesim::cli::run_file_name(0);
  return sitesim::cli::record_from_json(nlohmann::json::parse(slurp(file)), file.string());
}

// DIR/runs/ with `runs` records (100 variants x runs/100 replications).
fs::path make_records(std::size_t runs) {
  const fs::path root = fs::temp_directory_path() / ("sitesim-merge-bench-" + std::to_string(runs));
  fs::remove_all(root);
  const RunRecord base = template_record(root);
  RunRecord r = base;
  const int reps = static_cast<int>(runs / 100);
  r.fingerprint.sets = {"fleets.trucks.count=1..100"};
  r.fingerprint.replications = reps;
  r.fingerprint.runs = runs;
  fs::create_directories(root / "d/runs");
  for (std::size_t i = 0; i < runs; ++i) {
    r.index = i;
    r.variant = i / static_cast<std::size_t>(reps);
    r.replication = static_cast<int>(i % static_cast<std::size_t>(reps));
    r.values = {std::to_string(r.variant + 1)};
    for (auto& [name, v] : r.metrics)
      v = base.metrics.at(name) * (1.0 + 1e-3 * static_cast<double>(i % 97));
    std::ofstream(root / "d" / sitesim::cli::run_file_name(i))
        << sitesim::cli::to_json(r).dump(1) << "\n";
  }
  return root;
}

void BM_MergeRecords(benchmark::State& state) {
  const auto runs = static_cast<std::size_t>(state.range(0));
  const fs::path root = make_records(runs);
  const std::string cmd = std::string(SITESIM_EXE) + " merge " + (root / "d").string() + " -q -o " +
                          (root / "out").string();
  for (auto _ : state)
    if (std::system(cmd.c_str()) != 0) state.SkipWithError("merge failed");
  state.counters["records"] = static_cast<double>(runs);
  state.counters["us_per_record"] = benchmark::Counter(
      static_cast<double>(runs) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
  fs::remove_all(root);
}
BENCHMARK(BM_MergeRecords)
    ->Arg(1000)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
