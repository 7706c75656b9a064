#pragma once
// The simulation clock and executor: schedules callbacks and resumes
// processes in (time, priority, insertion sequence) order.

#include <any>
#include <cstdint>
#include <exception>
#include <limits>
#include <string>
#include <vector>

#include "sitesim/engine/callback.h"
#include "sitesim/engine/event.h"
#include "sitesim/engine/event_queue.h"
#include "sitesim/engine/process.h"
#include "sitesim/engine/trace.h"

namespace sitesim::engine {

/// Default priority of scheduled callbacks and timeouts.
inline constexpr int kNormalPriority = 0;
/// Priority of internal wake-ups (resource grants, signals, joins, process
/// starts, interrupts): at one instant they run before timeouts, as SimPy's
/// URGENT events do, so a process woken "now" acts before the next timer of
/// that instant. (Event-based primitives, event.h, process triggered events at
/// kNormalPriority, as SimPy does.)
inline constexpr int kUrgentPriority = -1;

/// A discrete-event simulation. Time is in seconds from 0 and never
/// decreases. Not thread-safe: one Simulation per thread (a sweep runs one per
/// replication). Destroying it destroys every unfinished process and pending
/// callback; objects the processes use (Resource, Level, Signal) may be
/// destroyed before or after it.
class Simulation {
 public:
  Simulation();
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Current simulated time, seconds.
  double now() const noexcept { return now_; }

  /// Runs `callback` at now() + delay; delay >= 0 (seconds). Lower priority
  /// values run first among equal times. `label` (static string or one that
  /// outlives the event; may be null) names the event in a trace.
  EventId schedule(double delay, Callback callback, int priority = kNormalPriority,
                   const char* label = nullptr);
  /// Runs `callback` at absolute `time` >= now().
  EventId schedule_at(double time, Callback callback, int priority = kNormalPriority,
                      const char* label = nullptr);
  /// Cancels a pending event; false when it already ran or was cancelled.
  bool cancel(EventId id) noexcept { return queue_.cancel(id); }

  /// Executes every event with time <= t, then sets now() = t (when t is
  /// finite and later than now()). An exception from a callback or process
  /// propagates to the caller after the event is removed; the simulation stays
  /// usable.
  void run_until(double t);
  /// Executes events until none is pending; now() is the last event's time.
  void run();
  /// Executes the next event if any; returns false when the queue is empty.
  bool step();
  /// Makes the running run()/run_until() return after the current event
  /// (SimPy's StopSimulation); the next run call clears it.
  void stop() noexcept { limit_ = -std::numeric_limits<double>::infinity(); }
  /// SimPy's `run(until=t)`: stops at time t before anything else due at t
  /// (an URGENT stop event scheduled now), then sets now() = t.
  void run_before(double t);

  /// Number of pending (live) events.
  std::size_t pending() const noexcept { return queue_.size(); }
  /// Number of events executed so far.
  std::uint64_t executed() const noexcept { return executed_; }

  /// Takes ownership of `process` and schedules its first step at now().
  template <class T>
  ProcessId start(BasicProcess<T> process, std::string name = {}) {
    return start_handle(process.release(), std::move(name));
  }
  /// SimPy's `process.interrupt(cause)`: at now(), with kUrgentPriority, the
  /// wait the process is suspended on is withdrawn (timer cancelled, queue
  /// place or callback removed, a unit granted but not yet taken returned)
  /// and Interrupt(cause) is thrown from its co_await. Precondition: the
  /// process is alive. Ignored when it has finished by the time the
  /// interrupt is delivered.
  void interrupt(ProcessId id, std::any cause = {});
  /// The completion event of a running process (SimPy's Process event):
  /// triggered at kNormalPriority when it returns, with the value of
  /// `co_return x;` (empty for a Process), failed when it throws. Ask while
  /// the process is alive; for a finished one it is an empty processed event.
  Event completion(ProcessId id);
  /// True while the process has not finished (false for an invalid id).
  bool is_alive(ProcessId id) const noexcept;
  /// Number of started processes that have not finished.
  std::size_t live_processes() const noexcept { return live_processes_; }

  /// Attaches a trace sink (null detaches); it sees every executed event.
  void set_trace(TraceSink* sink) noexcept { trace_ = sink; }

  /// Awaitable: `co_await sim.timeout(d)` resumes the process d >= 0 seconds later.
  struct TimeoutAwaiter {
    double delay;
    int priority;
    PromiseBase* promise = nullptr;
    bool await_ready() const noexcept { return false; }
    void await_suspend(ProcessHandle handle) {
      promise = handle.base;
      // Two words, not the whole slot: cancel_wake needs no object.
      promise->wait.cancel = &cancel_wake;
      promise->wait.event = promise->sim->resume_later(handle, delay, priority);
    }
    void await_resume() const { promise->rethrow_interrupt(); }
  };
  /// `co_await sim.timeout(d)`: suspend the calling process for d >= 0 seconds.
  TimeoutAwaiter timeout(double delay, int priority = kNormalPriority) noexcept {
    return TimeoutAwaiter{delay, priority};
  }

  /// Awaitable: `co_await sim.join(id)` resumes when process `id` has finished.
  struct JoinAwaiter {
    Simulation* sim;
    ProcessId id;
    PromiseBase* promise = nullptr;
    bool await_ready() const noexcept { return !sim->is_alive(id); }
    void await_suspend(ProcessHandle handle) {
      promise = handle.base;
      sim->add_joiner(id, handle);
    }
    void await_resume() const {
      if (promise != nullptr) promise->rethrow_interrupt();
    }
  };
  /// `co_await sim.join(id)`: wait until another process finishes.
  JoinAwaiter join(ProcessId id) noexcept { return JoinAwaiter{this, id}; }

  /// Schedules `handle.resume()` after `delay` seconds (used by awaiters).
  EventId resume_later(ProcessHandle handle, double delay, int priority);
  /// The id of a started process, from its handle (used by events).
  ProcessId id_of(ProcessHandle handle) const noexcept {
    return ProcessId{handle.base->index, processes_[handle.base->index].generation};
  }
  /// WaitSlot::cancel of a wait that is a pending wake-up event: cancels it.
  static void cancel_wake(WaitSlot& slot, ProcessHandle handle) noexcept;
  /// True while the destructor runs; RAII guards skip releases then.
  bool tearing_down() const noexcept { return tearing_down_; }

  // Called by the process promise; not for user code.
  /// Ends process `handle`: resumes its joiners, destroys its frame.
  void finish_process(ProcessHandle handle) noexcept;
  /// Stores the exception of a failed process until the event loop rethrows it.
  void fail_process(std::exception_ptr error) noexcept;

 private:
  struct ProcessRecord {
    ProcessHandle handle;
    std::uint32_t generation = 0;
    std::vector<ProcessHandle> joiners;
    Event done;  // the completion event, once asked for
  };
  ProcessId start_handle(ProcessHandle handle, std::string&& name);
  void execute(const PoppedEvent& event);
  void add_joiner(ProcessId id, ProcessHandle handle);
  void deliver_interrupt(ProcessId id, std::any cause);
  static void complete(Event done, PromiseBase& promise);
  static void cancel_join(WaitSlot& slot, ProcessHandle handle) noexcept;

  EventQueue queue_;
  double now_ = 0.0;
  std::uint64_t executed_ = 0;
  TraceSink* trace_ = nullptr;
  std::exception_ptr failure_;
  std::vector<ProcessRecord> processes_;
  std::vector<std::uint32_t> free_processes_;
  std::size_t live_processes_ = 0;
  double limit_ = 0.0;  // of the running run_until(); stop() makes it -inf
  bool tearing_down_ = false;
};

}  // namespace sitesim::engine
