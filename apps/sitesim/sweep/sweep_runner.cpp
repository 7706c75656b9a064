#include "sweep_runner.h"

#include "sitesim/activities/parallel.h"

#include "console_text.h"
#include "cli_util.h"
#include "command.h"
#include "sweep_reading.h"
#include "sweep_svg.h"
#include "report_html.h"
#include "scenario_hash.h"
#include "sweep_table.h"

#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"

#include <exception>
#include <fstream>
#include <limits>
#include <iostream>
#include <set>
#include <sstream>

namespace sitesim::cli {
namespace {

std::string variant_text(const SweepPlan& plan, std::size_t v) {
  std::string out;
  for (const auto& o : plan.overrides_of(v))
    out += (out.empty() ? "--set " : " --set ") + o.key + "=" + o.value;
  return out;
}

// Loads every variant; returns false after printing the diagnostics when any fails.
bool load_variants(SweepSetup& setup, bool quiet) {
  std::set<std::string> printed;
  bool ok = true;
  std::size_t failed = 0;
  for (std::size_t v = 0; v < setup.plan.variants(); ++v) {
    activities::LoadResult r =
        activities::load_scenario_file(setup.file, setup.plan.overrides_of(v));
    for (const auto& d : r.diagnostics) {
      const bool error = d.severity == activities::Diagnostic::Severity::error;
      if ((error || !quiet) && printed.insert(d.to_string()).second)
        std::cerr << console_text(d.to_string()) << "\n";
    }
    if (!r.scenario) {
      // Name the variant: the loader's message may point into the file only.
      if (failed++ < 5)
        std::cerr << "sitesim sweep: variant " << v << " ("
                  << console_text(variant_text(setup.plan, v)) << ") has errors\n";
      ok = false;
      continue;
    }
    setup.variants.push_back(std::move(*r.scenario));
  }
  if (failed > 5)
    std::cerr << "sitesim sweep: ... and " << failed - 5 << " more variants with errors\n";
  return ok;
}

RunRecord run_one(const SweepSetup& s, std::size_t index) {
  const RunId id = run_id(s.plan, index);
  const activities::Scenario& sc = s.variants[id.variant];
  activities::RunOptions opts;
  opts.seed = s.seed.value_or(sc.run.seed);
  opts.replications = 1;
  opts.first_replication = id.replication;
  opts.bodies_of = -1;  // a record keeps figures only
  const activities::RunResult result = activities::run_scenario(sc, opts);
  RunRecord r{s.fingerprint,
              index,
              id.variant,
              id.replication,
              *opts.seed,
              s.plan.values_of(id.variant),
              {}};
  // NaN: the figure does not exist in this replication (a cut run's makespan); written as null.
  for (const auto& [k, stat] : result.metrics)
    r.metrics[k] = stat.n > 0 ? stat.mean : std::numeric_limits<double>::quiet_NaN();
  return r;
}

}  // namespace

SweepSetup prepare_sweep(const std::string& file, const std::vector<std::string>& specs,
                         std::optional<int> replications, std::optional<std::uint64_t> seed,
                         bool quiet) {
  const activities::Scenario base = load_or_exit(file, true);
  SweepSetup s;
  s.file = file;
  s.title = base.name;
  s.seed = seed;
  s.plan = make_plan(specs, replications.value_or(base.run.replications));
  if (!load_variants(s, quiet)) {
    std::cerr << "sitesim sweep: the sweep's variants have errors (see above); nothing was run\n";
    throw ExitWith{kExitBadInput};
  }
  s.fingerprint = {file,
                   base.name,
                   scenario_hash(base),
                   s.plan.specs(),
                   s.plan.replications,
                   seed.value_or(base.run.seed),
                   seed.has_value(),
                   SITESIM_VERSION,
                   s.plan.runs()};
  return s;
}

std::vector<RunRecord> run_records(const SweepSetup& setup, const std::vector<std::size_t>& indices,
                                   int jobs, const std::function<void(const RunRecord&)>& done,
                                   const std::function<void(std::size_t, std::size_t)>& progress) {
  std::vector<RunRecord> out(indices.size());
  // Each run is single-threaded; parallelism is across runs (they are independent).
  activities::parallel_for(
      indices.size(), jobs,
      [&](std::size_t i) {
        out[i] = run_one(setup, indices[i]);
        if (done) done(out[i]);
      },
      progress);
  return out;
}

std::string write_sweep_outputs(const std::vector<RunRecord>& records, const std::string& dir) {
  const SweepFingerprint& f = records.front().fingerprint;
  const SweepTable table = aggregate(swept_keys(f), records);
  write_file_atomic(dir + "/sweep.csv", sweep_csv(table));
  write_file_atomic(dir + "/intervals.csv",
                    intervals_csv(table));  // how each _ci95 pair was computed
  const std::string svg = sweep_svg(table, f.name);
  write_file_atomic(dir + "/sweep.svg", svg);
  // The trade-off chart in the report's page style, for the safety manager.
  write_file_atomic(dir + "/report.html", render_svg_page("sitesim sweep: " + f.name, svg,
                                                          sweep_reading(table), interval_legend()));
  return sweep_console(table);
}

}  // namespace sitesim::cli
