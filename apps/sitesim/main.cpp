// sitesim: struck-by hazard simulation for construction sites.
#include "console_text.h"
#include "cli_util.h"
#include "command.h"

#include "sitesim/activities/allocator.h"

#include <exception>
#include <iostream>
#include <new>

namespace {

void print_help(std::ostream& out) {
  out << "sitesim: finds struck-by hazards on construction sites before the work starts.\n\n"
         "usage: sitesim COMMAND [ARGS...]   (sitesim COMMAND --help for details)\n\ncommands:\n";
  for (const auto& c : sitesim::cli::commands()) out << "  " << c.usage << "\n      " << c.summary << "\n";
  out << "\nexit codes: 0 success, 1 a check failed, 2 bad input or usage\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sitesim::cli;
  sitesim::activities::keep_freed_memory();
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    print_help(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? kExitBadInput : kExitOk;
  }
  if (std::string(argv[1]) == "--version") {
    std::cout << "sitesim " << SITESIM_VERSION << "\n";
    return kExitOk;
  }
  const std::string name = argv[1];
  for (const auto& c : commands()) {
    if (c.name != name) continue;
    for (int i = 2; i < argc; ++i) {
      if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
        std::cout << "usage: " << c.usage << "\n  " << c.summary << "\n(see docs/cli.md for every option)\n";
        return kExitOk;
      }
    }
    try {
      return c.run(std::vector<std::string>(argv + 2, argv + argc));
    } catch (const ExitWith& e) {
      return e.code;
    } catch (const UsageError& e) {
      std::cerr << "sitesim " << name << ": " << console_text(e.what(), true) << "\nusage: " << c.usage << "\n";
      return kExitBadInput;
    } catch (const std::bad_alloc&) {
      // A scenario within the hard limits can still exceed a tight ulimit;
      // say so plainly instead of the library's "std::bad_alloc".
      std::cerr << "sitesim " << name << ": error: out of memory: this run needs more memory than the process "
                << "may use (ulimit -v, or the machine); docs/runner.md gives a run's memory budget\n";
      return kExitBadInput;
    } catch (const std::exception& e) {
      std::cerr << "sitesim " << name << ": error: " << console_text(e.what(), true) << "\n";
      return kExitBadInput;
    }
  }
  std::cerr << "sitesim: unknown command '" << console_text(name) << "'\n\n";
  print_help(std::cerr);
  return kExitBadInput;
}
