#pragma once
// The subcommands. Each <name>_command.cpp defines one `Command` (its
// options, each with a help line, and the function that runs it); main.cpp
// lists them all in its command table, and parse_command_line() turns that
// table into a CLI11 parser (command.cpp), so `sitesim COMMAND --help` and the
// option tables of docs/cli.md come from one definition (a test keeps the two
// in step).

#include "cli_util.h"

#include <string>
#include <vector>

namespace sitesim::cli {

/// Exit codes (docs/cli.md): 0 success, 1 the check found what it looks for,
/// 2 bad input or usage.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFound = 1;
inline constexpr int kExitBadInput = 2;

/// One option of a command.
struct OptionSpec {
  std::string names;    ///< CLI11 form, long name last: `-o,--output`, `--seed`
  std::string value;    ///< the value's name in the help (`DIR`); empty for a switch
  std::string help;     ///< one line
  bool hidden = false;  ///< accepted but not listed (a retired option that explains itself)
};

struct Command {
  std::string name;
  std::string usage;            ///< one line: `sitesim validate FILE... [--quiet]`
  std::string summary;          ///< one sentence for `sitesim --help`
  std::string positional;       ///< the positional arguments' name in the help: `FILE`, `DIR`
  std::string positional_help;  ///< their help line
  std::vector<OptionSpec> options;
  int (*run)(const Args& args);
};

/// The commands, one per <name>_command.cpp.
Command check_command();
Command merge_command();
Command plan_command();
Command roadmap_command();
Command run_command();
Command sweep_command();
Command validate_command();

/// What the command line asks for.
struct CommandLine {
  enum class Action { run, help, version, usage_error } action = Action::usage_error;
  const Command* command =
      nullptr;  ///< the command named (null for top-level help, version, errors)
  Args args;
  std::string text;  ///< the help or version text, or the one-line error
};

/// Parses `argv` (argv[0] is the program) against `commands` with CLI11.
/// Never throws for bad usage: that is Action::usage_error with `text`.
CommandLine parse_command_line(const std::vector<Command>& commands,
                               const std::vector<std::string>& argv);

}  // namespace sitesim::cli
