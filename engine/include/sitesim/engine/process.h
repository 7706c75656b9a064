#pragma once
// Processes: C++20 coroutines written as straight-line code
// (`co_await sim.timeout(5.0); co_await loader.request();`). A Process is
// created suspended and does nothing until Simulation::start() takes it over;
// from then on the Simulation owns the coroutine frame and destroys it when
// the body returns, throws, or the Simulation itself is destroyed.

#include <coroutine>
#include <cstdint>
#include <string>
#include <utility>

namespace sitesim::engine {

class Simulation;
class ProcessPromise;
/// Handle of a process coroutine; awaiters receive it in await_suspend.
using ProcessHandle = std::coroutine_handle<ProcessPromise>;

/// Names a started process. Stays valid after the process ends (then joining
/// it completes immediately); default-constructed names nothing.
struct ProcessId {
  std::uint32_t index = UINT32_MAX;  ///< slot in the simulation's table
  std::uint32_t generation = 0;      ///< slot reuse counter
  /// True when returned by Simulation::start().
  bool valid() const noexcept { return index != UINT32_MAX; }
};

/// The return type of a process coroutine: `Process truck(Simulation& sim) { ... }`.
/// Move-only; owns the (suspended) frame until passed to Simulation::start().
class [[nodiscard]] Process {
 public:
  using promise_type = ProcessPromise;

  /// Takes ownership of a freshly created coroutine frame.
  explicit Process(ProcessHandle handle) noexcept : handle_(handle) {}
  Process(Process&& other) noexcept : handle_(std::exchange(other.handle_, {})) {}
  Process& operator=(Process&& other) noexcept {
    if (this != &other) {
      destroy();
      handle_ = std::exchange(other.handle_, {});
    }
    return *this;
  }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;
  /// Destroys a never-started frame.
  ~Process() { destroy(); }

  /// Gives up ownership (used by Simulation::start()).
  ProcessHandle release() noexcept { return std::exchange(handle_, {}); }

 private:
  void destroy() noexcept {
    if (handle_) handle_.destroy();
    handle_ = {};
  }
  ProcessHandle handle_;
};

/// Promise of a Process coroutine. Holds the owning simulation (set by
/// start()), the process name (trace label) and its table slot.
class ProcessPromise {
 public:
  /// Completion hook: hands the finished frame back to the simulation, which
  /// resumes joiners and destroys the frame.
  struct FinalAwaiter {
    bool await_ready() const noexcept { return false; }
    void await_suspend(ProcessHandle handle) noexcept;
    void await_resume() const noexcept {}
  };

  Process get_return_object() noexcept { return Process{ProcessHandle::from_promise(*this)}; }
  std::suspend_always initial_suspend() const noexcept { return {}; }
  FinalAwaiter final_suspend() const noexcept { return {}; }
  void return_void() const noexcept {}
  /// Records the exception in the simulation, which rethrows it from run().
  void unhandled_exception() noexcept;

  /// Frames come from a per-size free list: processes are started per
  /// customer or per trip, and a malloc per start showed in the M/M/1 bench.
  static void* operator new(std::size_t bytes);
  static void operator delete(void* p, std::size_t bytes) noexcept;

  Simulation* sim = nullptr;  ///< set by Simulation::start()
  std::string name;           ///< trace label; may be empty
  std::uint32_t index = 0;    ///< slot in the simulation's process table

  /// The label used for this process's events in a trace.
  const char* label() const noexcept { return name.empty() ? "process" : name.c_str(); }
};

}  // namespace sitesim::engine
