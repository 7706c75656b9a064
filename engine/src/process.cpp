#include "sitesim/engine/process.h"

#include <array>
#include <new>

#include "sitesim/engine/simulation.h"

namespace sitesim::engine {

void PromiseBase::FinalAwaiter::await_suspend(ProcessHandle handle) noexcept {
  // Destroying the frame here is allowed: the coroutine is suspended.
  handle.promise().sim->finish_process(handle);
}

void PromiseBase::unhandled_exception() noexcept {
  extras().error = std::current_exception();
  sim->fail_process(extras().error);
}

void PromiseBase::throw_interrupt() {
  interrupted = false;
  wait = {};
  throw Interrupt(std::exchange(extras().cause, {}));
}

namespace {

// Per-thread free lists of coroutine frames in 64-byte size classes up to
// 2 KiB; larger frames use plain operator new. Blocks return to the list of
// the thread that frees them and go back to the system at thread exit.
constexpr std::size_t kClassBytes = 64;
constexpr std::size_t kClasses = 32;

struct FramePool {
  std::array<void*, kClasses> heads{};
  FramePool() = default;
  FramePool(const FramePool&) = delete;
  FramePool& operator=(const FramePool&) = delete;
  ~FramePool() {
    for (void*& head : heads) {
      while (head != nullptr) {
        void* next = *static_cast<void**>(head);
        ::operator delete(head);
        head = next;
      }
    }
  }
};
thread_local FramePool pool;

std::size_t size_class(std::size_t bytes) { return (bytes + kClassBytes - 1) / kClassBytes - 1; }

}  // namespace

void* PromiseBase::operator new(std::size_t bytes) {
  const std::size_t c = size_class(bytes);
  if (c >= kClasses) return ::operator new(bytes);
  void*& head = pool.heads[c];
  if (head == nullptr) return ::operator new((c + 1) * kClassBytes);
  void* block = head;
  head = *static_cast<void**>(block);
  return block;
}

void PromiseBase::operator delete(void* p, std::size_t bytes) noexcept {
  const std::size_t c = size_class(bytes);
  if (c >= kClasses) {
    ::operator delete(p);
    return;
  }
  *static_cast<void**>(p) = pool.heads[c];
  pool.heads[c] = p;
}

}  // namespace sitesim::engine
