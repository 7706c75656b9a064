#pragma once
/// One roadmap per layout: a layout is the set of obstacles present at a time
/// (docs/runner.md: built once per distinct layout).

#include "sitesim/planning/roadmap.h"

#include <cstddef>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>
#include <vector>

namespace sitesim::planning {

/// Thread-safe cache of roadmaps of one site. Concurrent requests for the same
/// layout build it once; the others wait for that build. Roadmaps are never evicted.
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

  /// Number of distinct layouts built (or being built) so far.
  std::size_t size() const;

 private:
  /// Layout identity: sorted unique obstacle indices, extra vertices, spacing, convexify.
  using Key = std::tuple<std::vector<int>, std::vector<double>, double, bool>;
  Polygon boundary_;
  std::vector<Polygon> obstacles_;
  mutable std::mutex mutex_;
  std::map<Key, std::shared_future<std::shared_ptr<const Roadmap>>> built_;
};

}  // namespace sitesim::planning
