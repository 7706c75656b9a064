// sitesim: struck-by hazard simulation for construction sites.
#include "console_text.h"
#include "cli_util.h"
#include "command.h"

#include "sitesim/activities/allocator.h"

#include <exception>
#include <iostream>
#include <new>

namespace {

// The command table: every subcommand, in the order `sitesim --help` lists them.
const std::vector<sitesim::cli::Command>& command_table() {
  using namespace sitesim::cli;
  static const std::vector<Command> table{check_command(),   merge_command(), plan_command(),
                                          roadmap_command(), run_command(),   sweep_command(),
                                          validate_command()};
  return table;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sitesim::cli;
  sitesim::activities::keep_freed_memory();
  const CommandLine line =
      parse_command_line(command_table(), std::vector<std::string>(argv, argv + argc));
  switch (line.action) {
    case CommandLine::Action::help:
    case CommandLine::Action::version:
      std::cout << line.text << (line.text.empty() || line.text.back() == '\n' ? "" : "\n");
      return kExitOk;
    case CommandLine::Action::usage_error:
      if (!line.command) {
        std::cerr << "sitesim: error: " << console_text(line.text, true) << "\n\n"
                  << parse_command_line(command_table(), {"sitesim", "--help"}).text;
        return kExitBadInput;
      }
      std::cerr << "sitesim " << line.command->name << ": error: " << console_text(line.text, true)
                << "\nusage: " << line.command->usage << "  (sitesim " << line.command->name
                << " --help)\n";
      return kExitBadInput;
    case CommandLine::Action::run:
      break;
  }
  const Command& c = *line.command;
  try {
    return c.run(line.args);
  } catch (const ExitWith& e) {
    return e.code;
  } catch (const UsageError& e) {
    std::cerr << "sitesim " << c.name << ": error: " << console_text(e.what(), true)
              << "\nusage: " << c.usage << "  (sitesim " << c.name << " --help)\n";
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    // A scenario within the hard limits can still exceed a tight ulimit;
    // say so plainly instead of the library's "std::bad_alloc".
    std::cerr
        << "sitesim " << c.name
        << ": error: out of memory: this run needs more memory than the process "
        << "may use (ulimit -v, or the machine); docs/runner.md gives a run's memory budget\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "sitesim " << c.name << ": error: " << console_text(e.what(), true) << "\n";
    return kExitBadInput;
  }
}
