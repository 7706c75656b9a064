#pragma once
// The roadmap chains as the roadmap search walks them (thinned like a path,
// PathQuery::simplify), kept with the roadmap and shared by every trip
// searched on it: thinning a chain (Douglas-Peucker against the walls) costs
// more than most arcs' space-time checks, and a run plans thousands of trips
// on one roadmap. Safe to use from several threads (runs with --jobs).

#include "sitesim/planning/trajectory.h"

#include <cstddef>
#include <map>
#include <mutex>
#include <tuple>

namespace sitesim::planning::detail {

/// One arc walked from one of its ends, thinned.
struct ArcWalk {
  WorkerPath path;
  double clearance = 0.0;  ///< smallest roadmap clearance (inf for a connector)
};

class ArcWalkCache {
 public:
  /// (chain, end it is walked from, the query's minimum clearance, simplify).
  using Key = std::tuple<std::size_t, std::size_t, double, bool>;

  /// The walk stored under `key`, or nullptr. The pointer stays valid as
  /// long as the cache (std::map nodes do not move).
  const ArcWalk* find(const Key& key) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = walks_.find(key);
    return it == walks_.end() ? nullptr : &it->second;
  }
  /// Stores `walk` unless another thread stored the same key first (both
  /// computed the same walk); returns the stored one.
  const ArcWalk& insert(const Key& key, ArcWalk walk) {
    std::lock_guard<std::mutex> lock(mutex_);
    return walks_.emplace(key, std::move(walk)).first->second;
  }

 private:
  std::mutex mutex_;
  std::map<Key, ArcWalk> walks_;
};

}  // namespace sitesim::planning::detail
