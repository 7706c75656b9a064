#pragma once
/// Diagnostics for bad input: every message names file, line, column, key path,
/// what was expected and what was found.

#include <stdexcept>
#include <string>
#include <vector>

namespace sitesim::activities {

struct Diagnostic {
  enum class Severity { error, warning };
  Severity severity = Severity::error;
  std::string file;
  int line = 0;      ///< 1-based; 0 when unknown
  int column = 0;    ///< 1-based; 0 when unknown
  std::string path;  ///< key path such as `activities[2].duration`; may be empty
  std::string message;
  /// `file:line:column: error: path: message`
  std::string to_string() const;
};

/// Bad input: carries every diagnostic of the file (at least one error).
class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

/// True when any diagnostic is an error.
bool has_errors(const std::vector<Diagnostic>& diagnostics);

}  // namespace sitesim::activities
