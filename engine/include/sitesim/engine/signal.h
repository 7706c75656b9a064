#pragma once
// A signal processes wait on ("activity A finished", "layout changed").

#include <vector>

#include "sitesim/engine/process.h"
#include "sitesim/engine/simulation.h"

namespace sitesim::engine {

/// Latching signal: fire() wakes every waiter and stays fired, so a later
/// wait() completes at once (precedence: a successor that starts waiting after
/// its predecessor finished must not block). pulse() wakes the current waiters
/// without latching; reset() unlatches. Waiters resume at the firing instant,
/// in the order they started waiting, with kUrgentPriority.
class Signal {
 public:
  /// An unfired signal.
  explicit Signal(Simulation& sim) noexcept : sim_(&sim) {}
  Signal(const Signal&) = delete;
  Signal& operator=(const Signal&) = delete;

  /// Awaitable of wait().
  struct Awaiter {
    Signal* signal;
    PromiseBase* promise = nullptr;
    bool await_ready() const noexcept { return signal->fired_; }
    void await_suspend(ProcessHandle handle) {
      promise = handle.base;
      signal->waiters_.push_back(handle);
      promise->wait = WaitSlot{&withdraw, signal, {}};
    }
    void await_resume() const {
      if (promise != nullptr) promise->rethrow_interrupt();
    }
  };
  /// `co_await signal.wait()`: completes when fired (at once if already fired).
  Awaiter wait() noexcept { return Awaiter{this}; }

  /// Latches and wakes every waiter.
  void fire();
  /// Wakes every current waiter; does not latch.
  void pulse();
  /// Unlatches; later waits block until the next fire() or pulse().
  void reset() noexcept { fired_ = false; }
  /// True after fire() until reset().
  bool fired() const noexcept { return fired_; }
  /// Number of processes waiting.
  std::size_t waiting() const noexcept { return waiters_.size(); }
  /// Withdraws an interrupted waiter (WaitSlot::cancel).
  static void withdraw(WaitSlot& slot, ProcessHandle handle);

 private:
  Simulation* sim_;
  bool fired_ = false;
  std::vector<ProcessHandle> waiters_;
};

}  // namespace sitesim::engine
