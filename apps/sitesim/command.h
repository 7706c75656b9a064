#pragma once
// The subcommand registry. Each <name>_command.cpp defines one command and
// registers it with a file-scope `const CommandRegistrar registrar{{...}};`.

#include <string>
#include <vector>

namespace sitesim::cli {

/// Exit codes (docs/cli.md): 0 success, 1 the check found what it looks for,
/// 2 bad input or usage.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFound = 1;
inline constexpr int kExitBadInput = 2;

struct Command {
  std::string name;
  std::string usage;    ///< one line: `sitesim validate FILE...`
  std::string summary;  ///< one sentence for `sitesim --help`
  int (*run)(const std::vector<std::string>& args);  ///< args after the command name
};

/// All registered commands, sorted by name.
const std::vector<Command>& commands();

struct CommandRegistrar {
  explicit CommandRegistrar(Command command);
};

}  // namespace sitesim::cli
