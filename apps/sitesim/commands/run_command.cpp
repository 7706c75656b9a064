// sitesim run FILE: the whole schedule end to end.
#include "console_text.h"
#include "cli_util.h"
#include "command.h"
#include "geojson_writer.h"
#include "output_set.h"
#include "progress.h"
#include "report_html.h"
#include "run_outputs.h"

#include "sitesim/activities/runner.h"

#include <filesystem>
#include <iostream>
#include <optional>
#include <thread>

namespace sitesim::cli {
namespace {

// Every file `run` may write: -o DIR is replaced as a whole, so it may hold only these.
const std::vector<std::string> kRunFiles{
    "summary.json",  "activities.csv",    "trips.csv",        "conflicts.csv", "epochs.csv",
    "events.csv",    "report.html",       "trajectories.csv", "equipment.csv", "site.geojson",
    "paths.geojson", "conflicts.geojson", "stations.csv"};

// --geojson report|all|none (--no-geojson = none): which replications the GeoJSON files hold.
GeojsonMode geojson_option(const Args& args) {
  if (args.flag("no-geojson")) {
    if (args.value("geojson") && *args.value("geojson") != "none")
      throw UsageError("--no-geojson and --geojson " + *args.value("geojson") +
                       " contradict each other");
    return GeojsonMode::none;
  }
  const std::string v = args.value("geojson").value_or("report");
  if (const auto m = parse_geojson_mode(v)) return *m;
  throw UsageError("--geojson: expected report, all or none, found '" + v + "'");
}

int run_run(const Args& args) {
  if (args.positional().size() != 1) throw UsageError("expected exactly one scenario file");
  const bool quiet = args.flag("quiet");
  const activities::Scenario sc = load_or_exit(args.positional()[0], quiet);
  activities::RunOptions opts;
  if (args.value("seed")) opts.seed = static_cast<std::uint64_t>(args.integer("seed", 0, 0));
  if (args.value("replications")) opts.replications = replications_option(args);
  opts.jobs = jobs_option(args);
  opts.trace = args.flag("trace");
  // Which replication report.html shows (0 = the first); checked before the run.
  ReportOptions report;
  report.replication = static_cast<int>(args.integer("report-replication", 0, 0));
  const int replications = opts.replications.value_or(sc.run.replications);
  if (report.replication >= replications) {
    throw UsageError("--report-replication " + std::to_string(report.replication) +
                     ": the run has " + std::to_string(replications) + " replication" +
                     (replications == 1 ? "" : "s") + " (0.." + std::to_string(replications - 1) +
                     ")");
  }
  const GeojsonMode geojson = geojson_option(args);
  const std::string dir = args.output("output").value_or(
      "out/" + std::filesystem::path(args.positional()[0]).stem().string());
  OutputSet staged(dir, kRunFiles);  // before the run: a refused directory costs nothing
  Progress bar("planning trips", quiet);
  opts.progress = [&](std::size_t done, std::size_t total) { bar.update(done, total); };
  // Rows are written as replications arrive; only the one the report shows is kept.
  RunOutputStream outputs(sc, staged.staging(), opts.trace);
  std::optional<GeojsonStream> geo;
  if (geojson != GeojsonMode::none)
    geo.emplace(sc, staged.staging(), geojson, opts.first_replication + report.replication);
  // Only the replication report.html shows carries its bodies (none without a report).
  opts.bodies_of = args.flag("no-report") ? -1 : report.replication;
  opts.replay_pad = report.window_pad;
  opts.body_knots =
      true;  // equipment.csv: every replication's bodies, scripted ones in the same windows
  activities::ReplicationResult shown;
  activities::RunResult result =
      activities::run_scenario(sc, opts, [&](activities::ReplicationResult&& r) {
        outputs.add(r);
        if (geo) geo->add(r);
        r.body_knots = {};  // written: the report reads its own windowed bodies
        if (r.replication == opts.first_replication + report.replication) shown = std::move(r);
      });
  bar.finish();
  outputs.finish(result);
  if (geo) geo->finish();
  result.replications.push_back(std::move(shown));
  report.replication = 0;
  if (!quiet)
    std::cerr << console_text(horizon_cut_warning(sc, result) + past_horizon_warning(sc, result) +
                                  lane_waiting_warning(result),
                              true);
  if (!args.flag("no-report")) write_report(sc, result, staged.staging(), report);
  staged.commit();
  if (!quiet) {
    std::cout << console_text(sc.name) << " (" << result.replication_count << " replication"
              << (result.replication_count == 1 ? "" : "s") << ", seed " << result.seed << ")\n"
              << summary_table(result) << "outputs in " << console_text(dir) << "/\n";
  }
  return kExitOk;
}

}  // namespace

Command run_command() {
  return {
      "run",
      "sitesim run FILE [-o DIR] [--seed S] [--replications R] [--jobs J] [--trace] [--no-report] "
      "[--report-replication K] [--geojson report|all|none] [--no-geojson] [--quiet]",
      "run the project schedule end to end and write summary.json, activities/trips/conflicts "
      "CSVs, GeoJSON",
      "FILE",
      "the scenario file (YAML)",
      {{"-o,--output", "DIR",
        "output directory, replaced as a whole (default out/<scenario file stem>)"},
       {"--seed", "S", "base seed of the run (default run.seed)"},
       {"--replications", "R", "replications to run, 1 to 100000 (default run.replications)"},
       {"-j,--jobs", "J", "threads, 1 to 256 (default 1); the outputs do not depend on it"},
       {"--trace", "", "also write events.csv, every engine event"},
       {"--no-report", "", "do not write report.html"},
       {"--report-replication", "K", "the replication report.html shows, 0 to R-1 (default 0)"},
       {"--geojson", "MODE",
        "which replications the GeoJSON files hold: report (default), all or none"},
       {"--no-geojson", "", "do not write the GeoJSON files (as --geojson none)"},
       {"-q,--quiet", "", "no progress, warnings or console table"}},
      run_run};
}
}  // namespace sitesim::cli
