#pragma once
// The simulation clock and executor: schedules callbacks and resumes
// processes in (time, priority, insertion sequence) order.

#include <cstdint>
#include <exception>
#include <limits>
#include <string>
#include <vector>

#include "sitesim/engine/callback.h"
#include "sitesim/engine/event_queue.h"
#include "sitesim/engine/process.h"
#include "sitesim/engine/trace.h"

namespace sitesim::engine {

/// Default priority of scheduled callbacks and timeouts.
inline constexpr int kNormalPriority = 0;
/// Priority of internal wake-ups (resource grants, signals, joins, process
/// starts): at one instant they run before timeouts, as SimPy's URGENT events
/// do, so a process woken "now" acts before the next timer of that instant.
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

  /// Number of pending (live) events.
  std::size_t pending() const noexcept { return queue_.size(); }
  /// Number of events executed so far.
  std::uint64_t executed() const noexcept { return executed_; }

  /// Takes ownership of `process` and schedules its first step at now().
  ProcessId start(Process process, std::string name = {});
  /// True while the process has not finished (false for an invalid id).
  bool is_alive(ProcessId id) const noexcept;
  /// Number of started processes that have not finished.
  std::size_t live_processes() const noexcept { return live_processes_; }

  /// Attaches a trace sink (null detaches); it sees every executed event.
  void set_trace(TraceSink* sink) noexcept { trace_ = sink; }

  /// Awaitable: `co_await sim.timeout(d)` resumes the process d >= 0 seconds later.
  struct TimeoutAwaiter {
    Simulation* sim;
    double delay;
    int priority;
    bool await_ready() const noexcept { return false; }
    void await_suspend(ProcessHandle handle) const { sim->resume_later(handle, delay, priority); }
    void await_resume() const noexcept {}
  };
  /// `co_await sim.timeout(d)`: suspend the calling process for d >= 0 seconds.
  TimeoutAwaiter timeout(double delay, int priority = kNormalPriority) noexcept {
    return TimeoutAwaiter{this, delay, priority};
  }

  /// Awaitable: `co_await sim.join(id)` resumes when process `id` has finished.
  struct JoinAwaiter {
    Simulation* sim;
    ProcessId id;
    bool await_ready() const noexcept { return !sim->is_alive(id); }
    void await_suspend(ProcessHandle handle) const { sim->add_joiner(id, handle); }
    void await_resume() const noexcept {}
  };
  /// `co_await sim.join(id)`: wait until another process finishes.
  JoinAwaiter join(ProcessId id) noexcept { return JoinAwaiter{this, id}; }

  /// Schedules `handle.resume()` after `delay` seconds (used by awaiters).
  EventId resume_later(ProcessHandle handle, double delay, int priority);
  /// True while the destructor runs; RAII guards skip releases then.
  bool tearing_down() const noexcept { return tearing_down_; }

  // Called by ProcessPromise; not for user code.
  /// Ends process `handle`: resumes its joiners, destroys its frame.
  void finish_process(ProcessHandle handle) noexcept;
  /// Stores the exception of a failed process until the event loop rethrows it.
  void fail_process(std::exception_ptr error) noexcept;

 private:
  struct ProcessRecord {
    ProcessHandle handle;
    std::uint32_t generation = 0;
    std::vector<ProcessHandle> joiners;
  };
  void execute(const PoppedEvent& event);
  void add_joiner(ProcessId id, ProcessHandle handle);

  EventQueue queue_;
  double now_ = 0.0;
  std::uint64_t executed_ = 0;
  TraceSink* trace_ = nullptr;
  std::exception_ptr failure_;
  std::vector<ProcessRecord> processes_;
  std::vector<std::uint32_t> free_processes_;
  std::size_t live_processes_ = 0;
  bool tearing_down_ = false;
};

}  // namespace sitesim::engine
