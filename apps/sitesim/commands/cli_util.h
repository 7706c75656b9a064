#pragma once
// Shared CLI plumbing: parsed arguments and their value checks, scenario
// loading with diagnostics,
// atomic output files.

#include "sitesim/activities/scenario.h"

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sitesim::cli {

/// Bad command-line usage; main() prints it with the command's usage line, exit 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A parsed command line (filled by parse_command_line() from CLI11's
/// results, command.h): `--name value` options by long name, switches,
/// positionals. Options may repeat (`--set A=1 --set B=2`).
class Args {
 public:
  void add_value(const std::string& name, const std::string& value) {
    values_[name].push_back(value);
  }
  void add_flag(const std::string& name) { flags_.push_back(name); }
  void add_positional(const std::string& value) { positional_.push_back(value); }

  bool flag(const std::string& name) const;
  std::optional<std::string> value(const std::string& name) const;  ///< last occurrence
  std::vector<std::string> values(const std::string& name) const;   ///< all occurrences
  std::string required(const std::string& name) const;              ///< UsageError if absent
  /// An output path option: like value(), but an empty path is a UsageError.
  std::optional<std::string> output(const std::string& name) const;
  /// An output path option that must be given (UsageError if absent or empty).
  std::string required_output(const std::string& name) const;
  const std::vector<std::string>& positional() const { return positional_; }

  /// Parse helpers that throw UsageError naming the option on bad values.
  long long integer(const std::string& name, long long fallback, long long min_value) const;
  double number(const std::string& name, double fallback) const;

 private:
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> flags_;
  std::vector<std::string> positional_;
};

/// `--replications R`: 1 to the format's maximum (limits.h), else UsageError.
int replications_option(const Args& args);

/// The most threads --jobs may ask for (docs/cli.md).
inline constexpr int kMaxJobs = 256;
/// --jobs (default 1), 1..kMaxJobs; UsageError outside.
int jobs_option(const Args& args);

/// Loads a scenario; on any error prints every diagnostic to stderr and throws
/// ExitWith{2}. Warnings are printed unless `quiet`.
activities::Scenario load_or_exit(const std::string& path, bool quiet = false);

/// Thrown to end a command with an exit code after its message was printed.
struct ExitWith {
  int code;
};

/// Writes `content` to a fresh temporary file beside `path` (mkstemp, so never
/// through a planted name), fsyncs it and renames it over `path`, so that an
/// interrupted run never leaves a half-written file; a replaced file keeps its
/// permissions. A character device (/dev/null) is written into, never
/// replaced; a directory, FIFO, socket or block device at `path` is refused.
/// Creates missing parent directories. Throws std::runtime_error "cannot write
/// PATH: <OS reason>" on failure (atomic_file.cpp), UsageError for an empty path.
void write_file_atomic(const std::string& path, const std::string& content);

/// Resolves a point given as a name from site.points or as `x,y`.
/// Throws UsageError naming `option` when it is neither.
planning::Vec2 parse_point(const activities::Scenario& scenario, const std::string& text,
                           const std::string& option);

}  // namespace sitesim::cli
