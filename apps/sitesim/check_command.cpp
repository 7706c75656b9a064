// sitesim check FILE|DIR...: runs each scenario's `expect:` block.
// Exit 0 all pass, 1 an expectation failed, 2 a scenario does not load (bad input).
#include "check_run.h"
#include "console_text.h"
#include "cli_util.h"
#include "command.h"
#include "junit_xml.h"
#include "progress.h"

#include <iostream>

namespace sitesim::cli {
namespace {

int run_check(const Args& args) {
  if (args.positional().empty()) throw UsageError("no scenario file or directory given");
  const bool quiet = args.flag("quiet");
  const int jobs = jobs_option(args);
  const std::optional<std::string> junit = args.output("junit");
  const std::vector<std::string> files = collect_scenarios(args.positional());
  Progress bar("checking scenarios", quiet);
  const auto checks = check_all(files, jobs, [&](std::size_t d, std::size_t t) { bar.update(d, t); });
  bar.finish();
  std::size_t bad = 0, failed = 0, passed = 0, without = 0, expectations = 0;
  for (const auto& c : checks) {
    std::cerr << console_text(c.diagnostics, true);
    if (!c.loaded) ++bad;
    else if (c.outcomes.empty()) ++without;
    else if (c.failed()) ++failed;
    else ++passed;
    for (const auto& o : c.outcomes) {
      ++expectations;
      if (!o.pass) std::cerr << console_text(c.file) << ": " << console_text(o.message) << "\n";
    }
  }
  if (junit) write_file_atomic(*junit, junit_xml(checks));
  if (!quiet)
    std::cout << console_text(check_table(checks), true) << checks.size() << " scenarios, " << expectations << " expectations: " << passed
              << " passed, " << failed << " failed, " << without << " without expect:, " << bad << " do not load\n";
  if (bad > 0) return kExitBadInput;
  return failed > 0 ? kExitFound : kExitOk;
}

}  // namespace

Command check_command() {
  return {"check",
          "sitesim check FILE|DIR... [--junit OUT.xml] [--jobs J] [--quiet]",
          "run the scenarios' expect: blocks, print expected against got; exit 1 on any failed expectation",
          "PATH",
          "scenario files, or directories searched for *.yaml and *.yml",
          {{"--junit", "OUT.xml", "also write the results as JUnit XML (for CI)"},
           {"-j,--jobs", "J", "scenarios checked at a time, 1 to 256 (default 1)"},
           {"-q,--quiet", "", "no progress, table or summary line on stdout"}},
          run_check};
}
}  // namespace sitesim::cli
