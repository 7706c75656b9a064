// sitesim merge DIR... -o OUT: combines the shards of one sweep into the
// sweep.csv, intervals.csv, sweep.svg and report.html that the single-machine sweep writes.
#include "console_text.h"
#include "cli_util.h"
#include "command.h"
#include "merge_runs.h"
#include "output_set.h"
#include "sweep_runner.h"

#include <iostream>

namespace sitesim::cli {
namespace {

int run_merge(const Args& args) {
  if (args.positional().empty()) throw UsageError("expected at least one shard directory");
  const std::string out = args.required_output("output");
  // OUT may be a shard directory itself: its runs/ is kept across the swap.
  OutputSet outputs(out, kSweepSummaryFiles, {"runs"});
  const std::vector<RunRecord> records = collect_runs(args.positional());
  const std::string table = write_sweep_outputs(records, outputs.staging());
  outputs.commit();
  if (!args.flag("quiet"))
    std::cout << console_text(records.front().fingerprint.name) << ": " << records.size()
              << " runs merged from " << args.positional().size() << " director"
              << (args.positional().size() == 1 ? "y" : "ies") << "\n"
              << console_text(table, true) << "outputs in " << console_text(out)
              << "/ (sweep.csv, intervals.csv, sweep.svg, report.html)\n";
  return kExitOk;
}

}  // namespace

Command merge_command() {
  return {
      "merge",
      "sitesim merge DIR... -o OUT [--quiet]",
      "combine the shard outputs of one sweep into sweep.csv, intervals.csv, sweep.svg and "
      "report.html",
      "DIR",
      "shard output directories (each holding runs/)",
      {{"-o,--output", "OUT", "output directory (required); may be one of the shard directories"},
       {"-q,--quiet", "", "no console table"}},
      run_merge};
}
}  // namespace sitesim::cli
