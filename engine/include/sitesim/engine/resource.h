#pragma once
// A resource with `capacity` identical units (loaders, a crane, a gate) and a
// queue of waiting processes, FIFO or by priority, with the queueing
// statistics the validation checks use (docs/engine.md).

#include <cstdint>
#include <vector>

#include "sitesim/engine/process.h"
#include "sitesim/engine/simulation.h"
#include "sitesim/engine/statistics.h"

namespace sitesim::engine {

/// Service order of a Resource's queue.
enum class QueueDiscipline {
  fifo,      ///< first come, first served; request priorities are ignored
  priority,  ///< lowest priority value first, FIFO among equal priorities
};

class Resource;

/// RAII hold of one unit of a Resource: releases it when destroyed, unless
/// released earlier or the Simulation is being torn down.
class [[nodiscard]] Holding {
 public:
  Holding() noexcept = default;
  /// Owns one unit of `resource` that has already been granted.
  explicit Holding(Resource& resource) noexcept;
  Holding(Holding&& other) noexcept
      : resource_(std::exchange(other.resource_, nullptr)), sim_(other.sim_) {}
  Holding& operator=(Holding&& other) noexcept;
  Holding(const Holding&) = delete;
  Holding& operator=(const Holding&) = delete;
  ~Holding() { release(); }
  /// Releases the unit now (idempotent).
  void release() noexcept;

 private:
  Resource* resource_ = nullptr;
  // Kept separately: at teardown the Resource may be destroyed already, so
  // the guard must learn "tearing down" without touching it.
  Simulation* sim_ = nullptr;
};

/// `capacity` >= 1 units; a process does `co_await r.request()` ... `r.release()`,
/// or `auto hold = co_await r.acquire();`. A grant to a queued process happens
/// at the release instant (the unit is never idle in between) and the
/// process resumes at the same time with kUrgentPriority.
class Resource {
 public:
  /// A resource of `capacity` >= 1 units, idle from now().
  Resource(Simulation& sim, int capacity, QueueDiscipline discipline = QueueDiscipline::fifo);
  Resource(const Resource&) = delete;
  Resource& operator=(const Resource&) = delete;

  /// Awaitable of request(): completes when a unit is granted to the caller.
  struct RequestAwaiter {
    Resource* resource;
    int priority;
    PromiseBase* promise = nullptr;
    bool await_ready() const noexcept { return resource->try_grant(); }
    void await_suspend(ProcessHandle handle) {
      promise = handle.base;
      resource->enqueue(handle, priority);
    }
    void await_resume() const {
      if (promise != nullptr) promise->rethrow_interrupt();
    }
  };
  /// Awaitable of acquire(): like request(), yields a Holding.
  struct AcquireAwaiter : RequestAwaiter {
    Holding await_resume() const {
      RequestAwaiter::await_resume();
      return Holding{*resource};
    }
  };

  /// `co_await r.request(p)`: wait for one unit; lower p is served first under
  /// QueueDiscipline::priority. Pair with release().
  RequestAwaiter request(int priority = 0) noexcept { return RequestAwaiter{this, priority}; }
  /// `auto hold = co_await r.acquire(p)`: request() with an RAII release.
  AcquireAwaiter acquire(int priority = 0) noexcept { return AcquireAwaiter{{this, priority}}; }
  /// Returns one unit; precondition: in_use() > 0. Grants it to the head of
  /// the queue, if any.
  void release();

  /// Number of units.
  int capacity() const noexcept { return capacity_; }
  /// Units currently granted.
  int in_use() const noexcept { return in_use_; }
  /// Processes waiting.
  std::size_t queue_length() const noexcept { return waiting_.size(); }
  /// Time-average of in_use() / capacity() since construction or reset.
  double utilisation() const noexcept;
  /// Time-average number of waiting processes (Lq).
  double mean_queue_length() const noexcept;
  /// Waiting times of granted requests (0 for immediate grants), seconds.
  const Tally& waits() const noexcept { return waits_; }
  /// Mean waiting time of granted requests, seconds.
  double mean_wait() const noexcept { return waits_.mean(); }
  /// Number of grants since construction or reset.
  std::uint64_t grants() const noexcept { return waits_.count(); }
  /// Restarts all statistics at now() (ends a warm-up period).
  void reset_statistics() noexcept;
  /// The owning simulation.
  Simulation& simulation() const noexcept { return *sim_; }

  /// Grants a unit if one is free and nobody waits (used by awaiters).
  bool try_grant() noexcept;
  /// Queues a suspended requester (used by awaiters).
  void enqueue(ProcessHandle handle, int priority);
  /// Withdraws an interrupted requester: it leaves the queue, or gives back
  /// the unit granted to it but not yet taken (WaitSlot::cancel).
  static void withdraw(WaitSlot& slot, ProcessHandle handle);

 private:
  struct Waiter {
    int priority;
    std::uint64_t seq;
    double since;
    ProcessHandle handle;
  };
  struct Later {
    bool operator()(const Waiter& a, const Waiter& b) const noexcept {
      return a.priority != b.priority ? a.priority > b.priority : a.seq > b.seq;
    }
  };

  Simulation* sim_;
  int capacity_;
  QueueDiscipline discipline_;
  int in_use_ = 0;
  std::uint64_t next_seq_ = 0;
  std::vector<Waiter> waiting_;  // a binary heap under Later
  TimeWeighted busy_;
  TimeWeighted queue_;
  Tally waits_;
};

}  // namespace sitesim::engine
