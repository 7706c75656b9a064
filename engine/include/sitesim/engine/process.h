#pragma once
// Processes: C++20 coroutines written as straight-line code
// (`co_await sim.timeout(5.0); co_await loader.request();`). A Process is
// created suspended and does nothing until Simulation::start() takes it over;
// from then on the Simulation owns the coroutine frame and destroys it when
// the body returns, throws, or the Simulation itself is destroyed.
// `Process` returns nothing; `ValueProcess<T>` returns a T (`co_return x;`)
// that its completion event (Simulation::completion) carries to joiners.

#include <any>
#include <coroutine>
#include <cstdint>
#include <exception>
#include <memory>
#include <string>
#include <utility>

#include "sitesim/engine/event_queue.h"

namespace sitesim::engine {

class Simulation;
class PromiseBase;

/// Type-erased handle of a process coroutine: a pointer to its promise, which
/// knows its frame (one word, as cheap to copy as a std::coroutine_handle).
/// Awaiters receive it in await_suspend (it converts from any process's
/// std::coroutine_handle).
struct ProcessHandle {
  PromiseBase* base = nullptr;

  ProcessHandle() noexcept = default;
  template <class P>
  ProcessHandle(std::coroutine_handle<P> h) noexcept  // NOLINT(google-explicit-constructor)
      : base(&h.promise()) {}
  PromiseBase& promise() const noexcept { return *base; }
  inline void resume() const;
  inline void destroy() const noexcept;
  explicit operator bool() const noexcept { return base != nullptr; }
  friend bool operator==(const ProcessHandle& a, const ProcessHandle& b) noexcept {
    return a.base == b.base;
  }
};

/// Names a started process. Stays valid after the process ends (then joining
/// it completes immediately); default-constructed names nothing.
struct ProcessId {
  std::uint32_t index = UINT32_MAX;  ///< slot in the simulation's table
  std::uint32_t generation = 0;      ///< slot reuse counter
  /// True when returned by Simulation::start().
  bool valid() const noexcept { return index != UINT32_MAX; }
  friend bool operator==(const ProcessId& a, const ProcessId& b) noexcept {
    return a.index == b.index && a.generation == b.generation;
  }
};

/// Thrown into a process at its current wait by Simulation::interrupt()
/// (SimPy's simpy.Interrupt). `cause` is what the interrupter passed.
class Interrupt : public std::exception {
 public:
  explicit Interrupt(std::any cause) : cause_(std::move(cause)) {}
  const char* what() const noexcept override { return "process interrupted"; }
  /// The interrupter's cause (empty when none was given).
  const std::any& cause() const noexcept { return cause_; }

 private:
  std::any cause_;
};

/// What a suspended process waits on, so an interrupt can withdraw the wait:
/// `cancel(slot, handle)` removes the process from the queue, callback list or
/// timer it sits in. Set by every awaiter's await_suspend.
struct WaitSlot {
  void (*cancel)(WaitSlot& slot, ProcessHandle handle) = nullptr;
  void* object = nullptr;  ///< the awaited object (Resource, Event, ...)
  EventId event;           ///< a pending wake-up event, when there is one
};

/// The promise state every process has, whatever it returns: the owning
/// simulation (set by start()), the name (trace label), its table slot, its
/// current wait, a pending interrupt and the returned value.
class PromiseBase {
 public:
  /// Frames come from a per-size free list: processes are started per
  /// customer or per trip, and a malloc per start showed in the M/M/1 bench.
  static void* operator new(std::size_t bytes);
  static void operator delete(void* p, std::size_t bytes) noexcept;

  /// Completion hook: hands the finished frame back to the simulation, which
  /// resumes joiners and destroys the frame.
  struct FinalAwaiter {
    bool await_ready() const noexcept { return false; }
    void await_suspend(ProcessHandle handle) noexcept;
    void await_resume() const noexcept {}
  };
  /// Suspends at creation. (No interrupt can reach a process before its
  /// first step: the start event precedes any interrupt issued after it.)
  std::suspend_always initial_suspend() const noexcept { return {}; }
  FinalAwaiter final_suspend() const noexcept { return {}; }
  /// Records the exception in the simulation, which rethrows it from run().
  void unhandled_exception() noexcept;

  /// Throws the pending Interrupt, if any (awaiters call it on resumption).
  void rethrow_interrupt() {
    if (interrupted) [[unlikely]]
      throw_interrupt();
  }
  /// The rarely used state, allocated on first use (keeps frames small: the
  /// M/M/1 bench starts one process per customer).
  struct Extras {
    std::string name;          ///< trace label; may be empty
    std::any cause;            ///< of the pending interrupt
    std::any result;           ///< the value of `co_return x;` (ValueProcess)
    std::exception_ptr error;  ///< what the body threw, if it did
  };
  Extras& extras() {
    if (!extras_) extras_ = std::make_unique<Extras>();
    return *extras_;
  }
  bool has_extras() const noexcept { return static_cast<bool>(extras_); }

  std::coroutine_handle<> frame;  ///< this promise's coroutine
  Simulation* sim = nullptr;      ///< set by Simulation::start()
  std::uint32_t index = 0;        ///< slot in the simulation's process table
  bool interrupted = false;       ///< an Interrupt is due at the next resumption
  WaitSlot wait;                  ///< what the process is suspended on

  /// The label used for this process's events in a trace.
  const char* label() const noexcept {
    return extras_ && !extras_->name.empty() ? extras_->name.c_str() : "process";
  }

 private:
  [[noreturn]] void throw_interrupt();
  std::unique_ptr<Extras> extras_;
};

template <class T>
class BasicProcess;

/// Promise of a process coroutine returning T (void: nothing).
template <class T>
class BasicPromise : public PromiseBase {
 public:
  BasicProcess<T> get_return_object() noexcept;
  void return_value(T value) { extras().result = std::move(value); }
};
template <>
class BasicPromise<void> : public PromiseBase {
 public:
  BasicProcess<void> get_return_object() noexcept;
  void return_void() const noexcept {}
};

/// The return type of a process coroutine: `Process truck(Simulation& sim) { ... }`,
/// or `ValueProcess<int> count(...)` for one that does `co_return n;`.
/// Move-only; owns the (suspended) frame until passed to Simulation::start().
template <class T>
class [[nodiscard]] BasicProcess {
 public:
  using promise_type = BasicPromise<T>;

  /// Takes ownership of a freshly created coroutine frame.
  explicit BasicProcess(ProcessHandle handle) noexcept : handle_(handle) {}
  BasicProcess(BasicProcess&& other) noexcept : handle_(std::exchange(other.handle_, {})) {}
  BasicProcess& operator=(BasicProcess&& other) noexcept {
    if (this != &other) {
      destroy();
      handle_ = std::exchange(other.handle_, {});
    }
    return *this;
  }
  BasicProcess(const BasicProcess&) = delete;
  BasicProcess& operator=(const BasicProcess&) = delete;
  /// Destroys a never-started frame.
  ~BasicProcess() { destroy(); }

  /// Gives up ownership (used by Simulation::start()).
  ProcessHandle release() noexcept { return std::exchange(handle_, {}); }

 private:
  void destroy() noexcept {
    if (handle_) handle_.destroy();
    handle_ = {};
  }
  ProcessHandle handle_;
};

/// A process that returns nothing.
using Process = BasicProcess<void>;
/// A process that returns a T to whoever awaits its completion event.
template <class T>
using ValueProcess = BasicProcess<T>;

template <class T>
BasicProcess<T> BasicPromise<T>::get_return_object() noexcept {
  const auto h = std::coroutine_handle<BasicPromise<T>>::from_promise(*this);
  frame = h;
  return BasicProcess<T>{h};
}
inline BasicProcess<void> BasicPromise<void>::get_return_object() noexcept {
  const auto h = std::coroutine_handle<BasicPromise<void>>::from_promise(*this);
  frame = h;
  return BasicProcess<void>{h};
}

inline void ProcessHandle::resume() const { base->frame.resume(); }
inline void ProcessHandle::destroy() const noexcept { base->frame.destroy(); }

}  // namespace sitesim::engine
