#pragma once
/// One roadmap per layout: a layout is the set of obstacles present at a time
/// (docs/runner.md: built once per distinct layout).

#include "sitesim/planning/roadmap.h"

#include <cstddef>
#include <cstdint>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>
#include <vector>

namespace sitesim::planning {

/// Thread-safe cache of roadmaps of one site. Concurrent requests for the same
/// layout build it once; the others wait for that build. Layout roadmaps are
/// never evicted (a run has few layouts); roadmaps with standing-body
/// footprints are kept for the kMaxStandingSets most recently used sets, since
/// bodies can stand at ever new places (an evicted one is rebuilt, identically).
class RoadmapCache {
 public:
  /// `obstacles`: every obstacle the site can ever hold; layouts name them by index.
  RoadmapCache(Polygon boundary, std::vector<Polygon> obstacles);

  /// The roadmap of the layout made of obstacles[i] for i in `present` (any
  /// order, duplicates ignored; every index < obstacle count) and `options`.
  std::shared_ptr<const Roadmap> get(std::vector<int> present, const RoadmapOptions& options = {});

  /// The same layout with `extra` obstacles added (the footprints of standing
  /// bodies), cached by the layout and the extra polygons' vertices (in order).
  std::shared_ptr<const Roadmap> get(std::vector<int> present, const std::vector<Polygon>& extra,
                                     const RoadmapOptions& options);

  /// The roadmaps of `layouts` (each as in get()) chained into one
  /// (roadmap_chain.h), cached by the set of layouts (order and duplicates
  /// ignored) and, like layout roadmaps, never evicted; the parts are the
  /// cache's own layout roadmaps. One layout: that layout's roadmap.
  std::shared_ptr<const Roadmap> get_chained(std::vector<std::vector<int>> layouts,
                                             const RoadmapOptions& options);

  /// Number of roadmaps held (built or being built), chained ones included.
  std::size_t size() const;

  /// How many roadmaps with standing footprints stay cached (docs/runner.md).
  static constexpr std::size_t kMaxStandingSets = 32;

 private:
  /// Layout identity: sorted unique obstacle indices, extra vertices, spacing, convexify.
  using Key = std::tuple<std::vector<int>, std::vector<double>, double, bool>;
  struct Entry {
    std::shared_future<std::shared_ptr<const Roadmap>> roadmap;
    std::uint64_t last_use = 0;
  };
  /// Drops the least recently used finished standing-set roadmap once there are
  /// kMaxStandingSets of them (caller holds the lock).
  void evict_standing_set();
  Polygon boundary_;
  std::vector<Polygon> obstacles_;
  mutable std::mutex mutex_;
  std::map<Key, Entry> built_;
  /// Chained roadmaps: sorted unique layouts, spacing, convexify.
  using ChainKey = std::tuple<std::vector<std::vector<int>>, double, bool>;
  std::map<ChainKey, std::shared_future<std::shared_ptr<const Roadmap>>> chained_;
  std::uint64_t uses_ = 0;
  std::size_t standing_sets_ = 0;
};

}  // namespace sitesim::planning
