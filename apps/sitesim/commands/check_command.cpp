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

std::string counted(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// "12 expectations in 3 scenarios: 11 passed, 1 failed", then the scenarios
// that could not be judged.
std::string summary_line(std::size_t scenarios, std::size_t expectations, std::size_t failed,
                         std::size_t without, std::size_t bad) {
  std::string line = counted(expectations, "expectation", "expectations") + " in " +
                     counted(scenarios, "scenario", "scenarios") + ": " +
                     std::to_string(expectations - failed) + " passed, " + std::to_string(failed) +
                     " failed";
  if (without > 0) line += "; " + counted(without, "scenario", "scenarios") + " without expect:";
  if (bad > 0) line += "; " + counted(bad, "scenario does", "scenarios do") + " not load";
  return line + "\n";
}

int run_check(const Args& args) {
  if (args.positional().empty()) throw UsageError("no scenario file or directory given");
  const bool quiet = args.flag("quiet");
  const int jobs = jobs_option(args);
  const std::optional<std::string> junit = args.output("junit");
  const std::vector<std::string> files = collect_scenarios(args.positional());
  Progress bar("checking scenarios", quiet);
  const auto checks =
      check_all(files, jobs, [&](std::size_t d, std::size_t t) { bar.update(d, t); });
  bar.finish();
  std::size_t bad = 0, failed = 0, without = 0, expectations = 0, expectations_failed = 0;
  for (const auto& c : checks) {
    std::cerr << console_text(c.diagnostics, true);
    if (!c.loaded)
      ++bad;
    else if (c.outcomes.empty())
      ++without;
    else if (c.failed())
      ++failed;
    for (const auto& o : c.outcomes) {
      ++expectations;
      if (o.pass) continue;
      ++expectations_failed;
      std::cerr << console_text(c.file) << ": " << console_text(o.message) << "\n";
    }
  }
  if (junit) write_file_atomic(*junit, junit_xml(checks));
  if (!quiet)
    std::cout << console_text(check_table(checks), true)
              << summary_line(checks.size(), expectations, expectations_failed, without, bad);
  if (bad > 0) return kExitBadInput;
  return failed > 0 ? kExitFound : kExitOk;
}

}  // namespace

Command check_command() {
  return {"check",
          "sitesim check FILE|DIR... [--junit OUT.xml] [--jobs J] [--quiet]",
          "run the scenarios' expect: blocks, print expected against got; exit 1 on any failed "
          "expectation",
          "PATH",
          "scenario files, or directories searched for *.yaml and *.yml",
          {{"--junit", "OUT.xml", "also write the results as JUnit XML (for CI)"},
           {"-j,--jobs", "J", "scenarios checked at a time, 1 to 256 (default 1)"},
           {"-q,--quiet", "", "no progress, table or summary line on stdout"}},
          run_check};
}
}  // namespace sitesim::cli
