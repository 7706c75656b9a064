// sitesim sweep FILE --set KEY=VALUES...: every variant x replications, on
// all cores or as one shard of a cluster job (docs/sweeps.md).
#include "console_text.h"
#include "cli_util.h"
#include "command.h"
#include "merge_runs.h"
#include "output_set.h"
#include "progress.h"
#include "sweep_resume.h"
#include "sweep_runner.h"
#include "sweep_slurm.h"

#include <algorithm>
#include <filesystem>
#include <iostream>

namespace sitesim::cli {
namespace {

namespace fs = std::filesystem;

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

// One record file, written atomically as soon as its run has finished: a
// killed sweep leaves complete records or none, never a partial one.
void write_record(const std::string& dir, const RunRecord& r) {
  write_file_atomic(dir + "/" + run_file_name(r.index), to_json(r).dump(1) + "\n");
}

// The runs still to do, after --resume has looked for complete records.
ResumeState plan_resume(const SweepSetup& s, const std::string& dir,
                        const std::vector<std::size_t>& wanted, bool resume, bool quiet,
                        const std::string& what) {
  if (!resume) return {wanted, {}, {}};
  ResumeState state = find_complete_records(dir, s.fingerprint, wanted);
  if (!quiet)
    std::cout << "resume: " << state.kept.size() << " of " << wanted.size() << " runs of " << what
              << " have a complete record in " << console_text(dir) << "/runs/; running "
              << state.todo.size() << "\n";
  return state;
}

void run_and_write(const SweepSetup& s, const std::vector<std::size_t>& todo, int jobs, bool quiet,
                   const std::string& dir) {
  Progress bar("sweep runs", quiet);
  run_records(
      s, todo, jobs, [&](const RunRecord& r) { write_record(dir, r); },
      [&](std::size_t d, std::size_t t) { bar.update(d, t); });
  bar.finish();
}

// Shards write their run files straight into DIR/runs/, one atomic file
// each, since several shards may share one directory.
int run_shard(const SweepSetup& s, const Shard& shard, const std::string& dir, int jobs, bool quiet,
              bool resume) {
  const auto wanted = selected_runs(s.plan, shard);
  const std::string what = "shard " + std::to_string(shard.k) + "/" + std::to_string(shard.n);
  const ResumeState state = plan_resume(s, dir, wanted, resume, quiet, what);
  run_and_write(s, state.todo, jobs, quiet, dir);
  if (!quiet)
    std::cout << what << ": " << wanted.size() << " of " << s.plan.runs() << " runs in "
              << console_text(dir) << "/runs/ (combine with: sitesim merge DIR... -o OUT)\n";
  return kExitOk;
}

// A single-machine sweep owns DIR: its runs/ and summary files are one set,
// replaced as a whole (so no stale run file of an earlier sweep survives).
// The table is made from the records read back as `merge` reads them.
int run_whole(const SweepSetup& s, const std::string& dir, int jobs, bool quiet, bool resume) {
  std::vector<std::string> owned = kSweepSummaryFiles;
  owned.push_back("runs");
  OutputSet outputs(dir, owned);
  const ResumeState state =
      plan_resume(s, dir, selected_runs(s.plan, std::nullopt), resume, quiet, "the sweep");
  for (std::size_t k = 0; k < state.kept.size(); ++k)
    write_file_atomic(outputs.staging() + "/" + run_file_name(state.kept[k].index), state.texts[k]);
  run_and_write(s, state.todo, jobs, quiet, outputs.staging());
  std::vector<RunRecord> stored;
  for (std::size_t i = 0; i < s.plan.runs(); ++i) {
    const std::string path = outputs.staging() + "/" + run_file_name(i);
    stored.push_back(parse_record(read_record_text(path), path));
  }
  const std::string table = write_sweep_outputs(stored, outputs.staging());
  outputs.commit();
  if (!quiet)
    std::cout << console_text(s.title) << ": " << s.plan.variants() << " variants x "
              << s.plan.replications << " replications\n"
              << console_text(table, true) << "outputs in " << console_text(dir)
              << "/ (sweep.csv, intervals.csv, sweep.svg, report.html, runs/)\n";
  return kExitOk;
}

// --slurm: the submission script for this sweep, with absolute paths.
int print_slurm(const Args& args, const SweepSetup& s, const std::string& dir) {
  const std::size_t runs = s.plan.runs();
  const auto tasks = static_cast<std::size_t>(
      args.integer("tasks", static_cast<long long>(std::min<std::size_t>(runs, 1000)), 1));
  if (tasks > runs)
    throw UsageError("--tasks " + std::to_string(tasks) + " is more than the sweep's " +
                     std::to_string(runs) + " runs (each task runs at least one)");
  SlurmSweep sw;
  sw.binary = fs::read_symlink("/proc/self/exe").string();
  sw.version = SITESIM_VERSION;
  sw.scenario = fs::absolute(s.file).lexically_normal().string();
  sw.sets = s.plan.specs();
  sw.replications = s.plan.replications;
  sw.seed = args.value("seed") ? std::optional<std::uint64_t>(s.fingerprint.seed) : std::nullopt;
  sw.out_dir = fs::absolute(dir).lexically_normal().string();
  if (sw.out_dir.size() > 1 && sw.out_dir.back() == '/') sw.out_dir.pop_back();
  sw.job_name = fs::path(s.file).stem().string() + "-sweep";
  sw.runs = runs;
  sw.tasks = tasks;
  std::cout << slurm_script(sw);
  return kExitOk;
}

// Options that contradict each other are refused before anything loads.
void check_combinations(const Args& args) {
  const bool slurm = args.flag("slurm"), list = args.flag("list-runs");
  if (args.value("tasks") && !slurm)
    throw UsageError("--tasks goes with --slurm (the number of array tasks)");
  if (slurm && args.value("shard"))
    throw UsageError("--slurm writes the script for every shard; drop --shard");
  if (slurm && list) throw UsageError("--slurm and --list-runs cannot be combined");
  if (args.flag("resume") && (slurm || list))
    throw UsageError(
        "--resume runs the missing runs; it cannot be combined with --slurm or --list-runs");
}

int run_sweep(const Args& args) {
  if (args.positional().size() != 1) throw UsageError("expected exactly one scenario file");
  check_combinations(args);
  const bool quiet = args.flag("quiet") || args.flag("slurm");
  std::optional<int> reps;
  if (args.value("replications")) reps = replications_option(args);
  std::optional<std::uint64_t> seed;
  if (args.value("seed")) seed = static_cast<std::uint64_t>(args.integer("seed", 0, 0));
  const int jobs = jobs_option(args);
  std::optional<Shard> shard;
  if (auto s = args.value("shard")) shard = parse_shard(*s);
  const std::string& file = args.positional()[0];
  const SweepSetup setup = prepare_sweep(file, args.values("set"), reps, seed, quiet);
  if (args.flag("list-runs")) {
    list_runs(setup, selected_runs(setup.plan, shard));
    return kExitOk;
  }
  const std::string dir =
      args.output("output").value_or("out/" + fs::path(file).stem().string() + "-sweep");
  if (args.flag("slurm")) return print_slurm(args, setup, dir);
  if (shard) return run_shard(setup, *shard, dir, jobs, quiet, args.flag("resume"));
  return run_whole(setup, dir, jobs, quiet, args.flag("resume"));
}

}  // namespace

Command sweep_command() {
  return {
      "sweep",
      "sitesim sweep FILE --set KEY=VALUES... [--replications R] [--jobs J] [-o DIR] [--seed S] "
      "[--shard K/N] "
      "[--resume] [--list-runs] [--slurm [--tasks T]] [--quiet]",
      "run every combination of the --set values (a,b,c or lo..hi) x R replications; sweep.csv, "
      "intervals.csv, "
      "sweep.svg, report.html",
      "FILE",
      "the scenario file (YAML)",
      {{"--set", "KEY=VALUES",
        "a swept key and its values a,b,c or lo..hi (repeat for more axes; also --set KEY VALUES)"},
       {"--replications", "R",
        "replications of every variant, 1 to 100000 (default run.replications)"},
       {"-j,--jobs", "J", "threads, 1 to 256 (default 1); the outputs do not depend on it"},
       {"-o,--output", "DIR", "output directory (default out/<scenario file stem>-sweep)"},
       {"--seed", "S", "base seed (default run.seed)"},
       {"--shard", "K/N", "run only slice K of N, writing DIR/runs/ (combine with merge)"},
       {"--resume", "", "run only the runs without a complete record in DIR/runs/"},
       {"--list-runs", "", "print the run index (run,variant,replication,seed,KEY...) and exit"},
       {"--slurm", "", "print a Slurm job-array script for the sweep instead of running it"},
       {"--tasks", "T", "with --slurm: the number of array tasks (default the runs, at most 1000)"},
       {"-q,--quiet", "", "no progress or console table"}},
      run_sweep};
}
}  // namespace sitesim::cli
