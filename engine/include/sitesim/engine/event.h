#pragma once
// Events with values and callbacks, in SimPy 4's manner: an Event is pending,
// then triggered (succeed/fail: its processing is scheduled at now() with
// kNormalPriority), then processed (its callbacks run in the order they were
// added; a process awaiting it resumes from its callback). Timeout events,
// process completions (Simulation::completion), resource requests and store
// operations (queued_resource.h) are events, and any_of / all_of (| and &)
// combine them into condition events whose value lists the members processed
// by then. Event is a cheap shared handle; the state lives while referenced.

#include <any>
#include <cstdint>
#include <exception>
#include <functional>
#include <vector>

#include "sitesim/engine/process.h"

namespace sitesim::engine {

class Simulation;
class Event;
struct EventState;

/// A callback run when an event is processed (SimPy's `event.callbacks`).
using EventCallback = std::function<void(const Event&)>;

/// Shared handle of one event.
class Event {
 public:
  /// Names no event.
  Event() noexcept = default;
  /// A new pending (untriggered) event of `sim` (SimPy's `env.event()`).
  explicit Event(Simulation& sim);
  /// Adopts `state` (used by the event kinds built on EventState).
  explicit Event(EventState* state) noexcept;
  Event(const Event& other) noexcept;
  Event(Event&& other) noexcept : s_(other.s_) { other.s_ = nullptr; }
  Event& operator=(Event other) noexcept {
    std::swap(s_, other.s_);
    return *this;
  }
  ~Event();

  explicit operator bool() const noexcept { return s_ != nullptr; }
  /// The owning simulation.
  Simulation& simulation() const noexcept;
  /// True once succeed()/fail() was called (a timeout is triggered at once).
  bool triggered() const noexcept;
  /// True once its callbacks have run.
  bool processed() const noexcept;
  /// False when it failed.
  bool ok() const noexcept;
  /// The value given to succeed() (a ConditionValue for conditions).
  const std::any& value() const noexcept;
  /// value() as a T (std::bad_any_cast when it holds something else).
  template <class T>
  T value_as() const {
    return std::any_cast<T>(value());
  }

  /// Triggers with `value`; processed at now() with `priority`. Precondition:
  /// not triggered yet.
  void succeed(std::any value = {}, int priority = 0);
  /// Triggers as failed: awaiting processes get `error` thrown; if nobody
  /// handles (awaits) it, run() rethrows it when it is processed.
  void fail(std::exception_ptr error, int priority = 0);
  /// Marks a failure as handled, so run() does not rethrow it.
  void defuse() noexcept;
  /// Appends a callback, run when the event is processed. Precondition: not
  /// processed yet.
  void on_processed(EventCallback callback);

  struct Awaiter;
  /// `std::any v = co_await event;`
  Awaiter operator co_await() const;

  /// Identity comparison.
  friend bool operator==(const Event& a, const Event& b) noexcept { return a.s_ == b.s_; }
  /// The shared state (for the event kinds built on it).
  EventState* state() const noexcept { return s_; }

 private:
  EventState* s_ = nullptr;
};

/// Awaitable: resumes when the event is processed (at once if it already
/// was), yielding its value or throwing its error.
struct Event::Awaiter {
  Event event;
  PromiseBase* promise = nullptr;
  // Always reaches await_suspend, so a request learns who awaits it.
  bool await_ready() const noexcept { return false; }
  bool await_suspend(ProcessHandle handle);
  std::any await_resume();
};
inline Event::Awaiter Event::operator co_await() const { return Awaiter{*this}; }

/// The state behind an Event. Kinds of event (conditions, resource requests)
/// derive from it.
struct EventState {
  /// One callback: a function, or a process to resume; `tag` identifies
  /// callbacks that their owner may remove again (condition checks).
  struct Entry {
    EventCallback function;
    ProcessHandle waiter;
    const void* tag = nullptr;
  };
  enum class Phase : std::uint8_t { pending, triggered, processed };

  explicit EventState(Simulation& s) noexcept : sim(&s) {}
  virtual ~EventState() = default;
  EventState(const EventState&) = delete;
  EventState& operator=(const EventState&) = delete;

  /// Runs the callbacks (called by the scheduled processing event).
  void process(const Event& self);
  /// Schedules processing after `delay` with `priority`.
  void schedule(double delay, int priority);

  Simulation* sim;
  std::uint32_t refs = 0;
  Phase phase = Phase::pending;
  bool ok = true;
  bool defused = false;
  bool is_condition = false;
  std::any value;
  std::exception_ptr error;
  std::vector<Entry> callbacks;
  /// Told which process awaits the event (a resource request records its
  /// holder, whom a preemption interrupts); null for most events.
  void (*awaited_by)(EventState& self, ProcessHandle handle) = nullptr;
};

/// `co_await timeout_event(sim, d, v)` or a member of a condition: an event
/// processed d >= 0 seconds from now with value v (SimPy's `env.timeout(d, v)`).
Event timeout_event(Simulation& sim, double delay, std::any value = {});

/// The value of a condition event: the member events processed by the time
/// the condition was processed, in the order they were given to it (nested
/// conditions flattened), as SimPy's ConditionValue.
class ConditionValue {
 public:
  /// The processed members, in condition order.
  const std::vector<Event>& events() const noexcept { return events_; }
  /// Their values, in the same order.
  std::vector<std::any> values() const;
  /// True when `event` is among them (SimPy's `event in value`).
  bool contains(const Event& event) const noexcept;
  /// The value of `event`; precondition: contains(event).
  const std::any& operator[](const Event& event) const;
  std::vector<Event> events_;  ///< filled when the condition is processed
};

/// Triggered as soon as one member is processed (at once for no members).
Event any_of(Simulation& sim, std::vector<Event> events);
/// Triggered when every member is processed (at once for no members).
Event all_of(Simulation& sim, std::vector<Event> events);
/// any_of of two events (SimPy's `a | b`).
Event operator|(const Event& a, const Event& b);
/// all_of of two events (SimPy's `a & b`).
Event operator&(const Event& a, const Event& b);

}  // namespace sitesim::engine
