#pragma once
// A container of a continuous quantity (soil volume in a stockpile, concrete
// in a hopper): processes put and get amounts, waiting while the level is too
// low or the container too full. Served strictly in arrival order per side
// (as SimPy's Container): a large get at the head blocks smaller ones behind it.

#include <deque>
#include <limits>

#include "sitesim/engine/process.h"
#include "sitesim/engine/simulation.h"
#include "sitesim/engine/statistics.h"

namespace sitesim::engine {

/// Quantity in [0, capacity]; amounts are exact doubles (no tolerance), so
/// use quantities that add exactly (integers, or multiples of a power of 2)
/// where a test depends on an exact match.
class Level {
 public:
  /// Starts holding `initial` in [0, capacity]; capacity > 0 (may be +inf).
  Level(Simulation& sim, double initial = 0.0,
        double capacity = std::numeric_limits<double>::infinity());
  Level(const Level&) = delete;
  Level& operator=(const Level&) = delete;

  /// Awaitable of get() and put(): completes when the amount has moved.
  struct Awaiter {
    Level* level;
    double amount;
    bool is_get;
    PromiseBase* promise = nullptr;
    bool await_ready() const noexcept { return level->try_move(amount, is_get); }
    void await_suspend(ProcessHandle handle) {
      promise = handle.base;
      level->enqueue(handle, amount, is_get);
    }
    void await_resume() const {
      if (promise != nullptr) promise->rethrow_interrupt();
    }
  };
  /// `co_await level.get(x)`: take x in [0, capacity] once available.
  Awaiter get(double amount) noexcept { return Awaiter{this, amount, true}; }
  /// `co_await level.put(x)`: add x in [0, capacity] once it fits.
  Awaiter put(double amount) noexcept { return Awaiter{this, amount, false}; }

  /// Current quantity.
  double amount() const noexcept { return amount_; }
  /// Maximum quantity.
  double capacity() const noexcept { return capacity_; }
  /// Time-average quantity since construction or reset_statistics().
  double mean_amount() const noexcept { return history_.mean(sim_->now()); }
  /// Processes waiting to get.
  std::size_t getters_waiting() const noexcept { return getters_.size(); }
  /// Processes waiting to put.
  std::size_t putters_waiting() const noexcept { return putters_.size(); }
  /// Restarts the time-average at now().
  void reset_statistics() noexcept { history_.reset(sim_->now()); }

  /// Moves the amount now if possible and nobody on that side waits (awaiters).
  bool try_move(double amount, bool is_get);
  /// Queues a suspended caller (awaiters).
  void enqueue(ProcessHandle handle, double amount, bool is_get);
  /// Withdraws an interrupted caller from its queue (WaitSlot::cancel); an
  /// amount already moved for it at this instant stays moved.
  static void withdraw(WaitSlot& slot, ProcessHandle handle);

 private:
  struct Waiter {
    double amount;
    ProcessHandle handle;
  };
  bool fits(double amount, bool is_get) const noexcept;
  void apply(double amount, bool is_get);
  void serve_waiters();

  Simulation* sim_;
  double amount_;
  double capacity_;
  std::deque<Waiter> getters_;
  std::deque<Waiter> putters_;
  TimeWeighted history_;
};

}  // namespace sitesim::engine
