#include "sitesim/engine/level.h"

#include <algorithm>

#include "sitesim/engine/assert.h"

namespace sitesim::engine {

Level::Level(Simulation& sim, double initial, double capacity)
    : sim_(&sim), amount_(initial), capacity_(capacity), history_(sim.now(), initial) {
  SITESIM_ENGINE_ASSERT(capacity > 0.0, "level capacity must be > 0");
  SITESIM_ENGINE_ASSERT(initial >= 0.0 && initial <= capacity,
                        "initial level outside [0, capacity]");
}

bool Level::fits(double amount, bool is_get) const noexcept {
  return is_get ? amount <= amount_ : amount_ + amount <= capacity_;
}

void Level::apply(double amount, bool is_get) {
  amount_ = is_get ? amount_ - amount : amount_ + amount;
  history_.update(sim_->now(), amount_);
}

bool Level::try_move(double amount, bool is_get) {
  SITESIM_ENGINE_ASSERT(amount >= 0.0 && amount <= capacity_, "amount outside [0, capacity]");
  const bool queue_empty = is_get ? getters_.empty() : putters_.empty();
  if (!queue_empty || !fits(amount, is_get)) return false;
  apply(amount, is_get);
  serve_waiters();  // a get makes room for putters, a put feeds getters
  return true;
}

void Level::enqueue(ProcessHandle handle, double amount, bool is_get) {
  (is_get ? getters_ : putters_).push_back(Waiter{amount, handle});
  handle.promise().wait = WaitSlot{&withdraw, this, {}};
}

void Level::withdraw(WaitSlot& slot, ProcessHandle handle) {
  auto* level = static_cast<Level*>(slot.object);
  if (slot.event.valid()) {
    level->sim_->cancel(slot.event);
    return;
  }
  for (std::deque<Waiter>* q : {&level->getters_, &level->putters_}) {
    auto it =
        std::find_if(q->begin(), q->end(), [&](const Waiter& w) { return w.handle == handle; });
    if (it != q->end()) q->erase(it);
  }
  level->serve_waiters();  // the withdrawn head may have blocked others
}

void Level::serve_waiters() {
  // Alternate sides until neither head can move: a served put may enable a
  // get and vice versa. Each served waiter resumes now, in service order.
  bool progress = true;
  while (progress) {
    progress = false;
    for (const bool is_get : {true, false}) {
      std::deque<Waiter>& q = is_get ? getters_ : putters_;
      while (!q.empty() && fits(q.front().amount, is_get)) {
        apply(q.front().amount, is_get);
        const ProcessHandle h = q.front().handle;
        h.promise().wait.event = sim_->resume_later(h, 0.0, kUrgentPriority);
        q.pop_front();
        progress = true;
      }
    }
  }
}

}  // namespace sitesim::engine
