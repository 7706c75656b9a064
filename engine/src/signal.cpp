#include "sitesim/engine/signal.h"

#include <utility>

namespace sitesim::engine {

void Signal::fire() {
  fired_ = true;
  pulse();
}

void Signal::pulse() {
  // Swap first: a woken process may wait again, joining the next round.
  std::vector<ProcessHandle> woken = std::exchange(waiters_, {});
  for (ProcessHandle h : woken) sim_->resume_later(h, 0.0, kUrgentPriority);
}

}  // namespace sitesim::engine
