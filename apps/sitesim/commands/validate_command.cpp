// sitesim validate FILE...: checks scenarios and prints every diagnostic.
#include "console_text.h"
#include "cli_util.h"
#include "command.h"

#include "sitesim/activities/loader.h"

#include <iostream>

namespace sitesim::cli {
namespace {

int run_validate(const Args& args) {
  if (args.positional().empty()) throw UsageError("no scenario file given");
  int failed = 0;
  for (const std::string& path : args.positional()) {
    const activities::LoadResult r = activities::load_scenario_file(path);
    for (const auto& d : r.diagnostics) std::cerr << console_text(d.to_string()) << "\n";
    if (!r.scenario) {
      ++failed;
      continue;
    }
    if (!args.flag("quiet")) {
      const auto& s = *r.scenario;
      std::cout << console_text(path) << ": ok (" << s.site.obstacles.size() << " obstacles, "
                << s.equipment.size() << " equipment, " << s.fleets.size() << " fleets, "
                << s.workers.size() << " workers, " << s.activities.size() << " activities)\n";
      if (s.version == 1) {
        std::cout
            << console_text(path)
            << ": note: format 1 plans trips on ranked candidate paths (the paper's method); with "
               "'sitesim: 2' they take the earliest safe arrival over the whole roadmap "
               "(docs/scenario-format.md, section 11.1)\n";
      }
    }
  }
  if (failed > 0) {
    std::cerr << failed << " of " << args.positional().size() << " scenario(s) have errors\n";
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace

Command validate_command() {
  return {"validate",
          "sitesim validate FILE... [--quiet]",
          "check scenarios against the format and print every diagnostic (exit 2 on any error)",
          "FILE",
          "scenario files (YAML) to check",
          {{"-q,--quiet", "", "print only the diagnostics, not the ok lines"}},
          run_validate};
}
}  // namespace sitesim::cli
