// sitesim sweep FILE --set KEY=VALUES...: every variant x replications, on
// all cores or as one shard of a cluster job (docs/sweeps.md).
#include "console_text.h"
#include "cli_util.h"
#include "command.h"
#include "merge_runs.h"
#include "output_set.h"
#include "progress.h"
#include "sweep_runner.h"

#include <filesystem>
#include <iostream>

namespace sitesim::cli {
namespace {

std::vector<std::size_t> selected_runs(const SweepPlan& plan, const std::optional<Shard>& shard) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < plan.runs(); ++i)
    if (!shard || shard->holds(i)) out.push_back(i);
  return out;
}

void list_runs(const SweepSetup& s, const std::vector<std::size_t>& runs) {
  std::cout << "run,variant,replication,seed";
  for (const auto& k : s.plan.keys()) std::cout << "," << console_text(k);
  std::cout << "\n";
  for (std::size_t i : runs) {
    const RunId id = run_id(s.plan, i);
    std::cout << i << "," << id.variant << "," << id.replication << ","
              << s.seed.value_or(s.variants[id.variant].run.seed);
    for (const auto& v : s.plan.values_of(id.variant)) std::cout << "," << console_text(v);
    std::cout << "\n";
  }
}

// Writes each record's file and reads it back, so that the table is made from
// exactly what `merge` would read.
std::vector<RunRecord> store(const std::vector<RunRecord>& records, const std::string& dir) {
  std::vector<RunRecord> out;
  for (const RunRecord& r : records) {
    const std::string text = to_json(r).dump(1) + "\n";
    write_file_atomic(dir + "/" + run_file_name(r.index), text);
    out.push_back(parse_record(text, run_file_name(r.index)));
  }
  return out;
}

int run_sweep(const std::vector<std::string>& argv) {
  const Args args(argv, {"set", "replications", "jobs", "output", "shard", "seed"}, {"list-runs", "quiet"},
                  {{"-o", "--output"}, {"-j", "--jobs"}, {"-q", "--quiet"}});
  if (args.positional().size() != 1) throw UsageError("expected exactly one scenario file");
  const bool quiet = args.flag("quiet");
  std::optional<int> reps;
  if (args.value("replications")) reps = replications_option(args);
  std::optional<std::uint64_t> seed;
  if (args.value("seed")) seed = static_cast<std::uint64_t>(args.integer("seed", 0, 0));
  const int jobs = jobs_option(args);
  std::optional<Shard> shard;
  if (auto s = args.value("shard")) shard = parse_shard(*s);
  const std::string& file = args.positional()[0];
  const SweepSetup setup = prepare_sweep(file, args.values("set"), reps, seed, quiet);
  const std::vector<std::size_t> runs = selected_runs(setup.plan, shard);
  if (args.flag("list-runs")) {
    list_runs(setup, runs);
    return kExitOk;
  }
  const std::string dir = args.output("output").value_or("out/" + std::filesystem::path(file).stem().string() + "-sweep");
  // A single-machine sweep owns DIR: its runs/ and summary files are one set,
  // replaced as a whole (so no stale run file of an earlier sweep survives).
  // Shards write their run files straight into DIR/runs/, one atomic file
  // each, since several shards may share one directory.
  std::optional<OutputSet> outputs;
  if (!shard) {
    std::vector<std::string> owned = kSweepSummaryFiles;
    owned.push_back("runs");
    outputs.emplace(dir, owned);
  }
  Progress bar("sweep runs", quiet);
  const auto records = run_records(setup, runs, jobs, [&](std::size_t d, std::size_t t) { bar.update(d, t); });
  bar.finish();
  const auto stored = store(records, outputs ? outputs->staging() : dir);
  if (shard) {
    if (!quiet)
      std::cout << "shard " << shard->k << "/" << shard->n << ": " << stored.size() << " of " << setup.plan.runs()
                << " runs written to " << console_text(dir) << "/runs/ (combine with: sitesim merge DIR... -o OUT)\n";
    return kExitOk;
  }
  const std::string table = write_sweep_outputs(stored, outputs->staging());
  outputs->commit();
  if (!quiet)
    std::cout << console_text(setup.title) << ": " << setup.plan.variants() << " variants x " << setup.plan.replications
              << " replications\n" << console_text(table, true) << "outputs in " << console_text(dir) << "/ (sweep.csv, sweep.svg, runs/)\n";
  return kExitOk;
}

const CommandRegistrar registrar{
    {"sweep",
     "sitesim sweep FILE --set KEY=VALUES... [--replications R] [--jobs J] [-o DIR] [--seed S] [--shard K/N] "
     "[--list-runs] [--quiet]",
     "run every combination of the --set values (a,b,c or lo..hi) x R replications; sweep.csv, sweep.svg", run_sweep}};

}  // namespace
}  // namespace sitesim::cli
