#include "sitesim/engine/signal.h"

#include <algorithm>
#include <utility>

namespace sitesim::engine {

void Signal::fire() {
  fired_ = true;
  pulse();
}

void Signal::pulse() {
  // Swap first: a woken process may wait again, joining the next round.
  std::vector<ProcessHandle> woken = std::exchange(waiters_, {});
  for (ProcessHandle h : woken)
    h.promise().wait.event = sim_->resume_later(h, 0.0, kUrgentPriority);
}

void Signal::withdraw(WaitSlot& slot, ProcessHandle handle) {
  auto* signal = static_cast<Signal*>(slot.object);
  if (slot.event.valid()) {
    signal->sim_->cancel(slot.event);
    return;
  }
  auto& w = signal->waiters_;
  w.erase(std::remove(w.begin(), w.end(), handle), w.end());
}

}  // namespace sitesim::engine
