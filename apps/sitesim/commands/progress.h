#pragma once
// Progress on stderr: a redrawn bar on a terminal, a plain line every 10% otherwise,
// nothing when quiet (docs/cli.md).

#include <chrono>
#include <string>

namespace sitesim::cli {

class Progress {
 public:
  Progress(std::string label, bool quiet);
  /// Reports done of total units; cheap to call often (redraws at most 10 times a second).
  void update(std::size_t done, std::size_t total);
  /// Ends the bar's line.
  void finish();

 private:
  std::string label_;
  bool quiet_;
  bool tty_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point last_draw_{};
  bool drawn_ = false;
};

}  // namespace sitesim::cli
