#pragma once
/// Runs independent work items on a few threads with results stored by
/// index, so that output never depends on the thread count (runs of a
/// scenario, runs of a sweep, scenarios of a check).

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace sitesim::activities {

/// Calls fn(i) for every i in [0, n) on min(n, jobs) threads (the calling
/// thread is one of them; fewer when the OS refuses to start more). `progress(done, n)`, when set, is called after
/// each item, one call at a time. The first exception thrown by fn stops the
/// remaining items and is rethrown here after every thread has joined.
template <class Fn>
void parallel_for(std::size_t n, int jobs, Fn&& fn,
                  const std::function<void(std::size_t, std::size_t)>& progress = {}) {
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex mutex;
  std::exception_ptr failure;
  auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < n;) {
      try {
        fn(i);
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        next = n;
      }
      std::lock_guard lock(mutex);
      ++done;
      if (progress) progress(done, n);
    }
  };
  std::vector<std::thread> threads;
  const std::size_t wanted = std::min<std::size_t>(n, static_cast<std::size_t>(std::max(1, jobs)));
  for (std::size_t t = 1; t < wanted; ++t) {
    // The OS may refuse a thread (memory, a process limit): run on those that
    // started. Results are stored by index, so the output is the same.
    try {
      threads.emplace_back(work);
    } catch (const std::system_error&) {
      break;
    }
  }
  work();
  for (auto& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace sitesim::activities
