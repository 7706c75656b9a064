#include "sitesim/planning/roadmap_cache.h"

#include "sitesim/planning/roadmap_chain.h"

#include <algorithm>
#include <chrono>
#include <iterator>
#include <stdexcept>
#include <string>

namespace sitesim::planning {

RoadmapCache::RoadmapCache(Polygon boundary, std::vector<Polygon> obstacles)
    : boundary_(std::move(boundary)), obstacles_(std::move(obstacles)) {}

std::shared_ptr<const Roadmap> RoadmapCache::get(std::vector<int> present,
                                                 const RoadmapOptions& options) {
  return get(std::move(present), {}, options);
}

std::shared_ptr<const Roadmap> RoadmapCache::get(std::vector<int> present,
                                                 const std::vector<Polygon>& extra,
                                                 const RoadmapOptions& options) {
  std::sort(present.begin(), present.end());
  present.erase(std::unique(present.begin(), present.end()), present.end());
  for (int i : present) {
    if (i < 0 || static_cast<std::size_t>(i) >= obstacles_.size()) {
      throw std::out_of_range("RoadmapCache::get: obstacle index " + std::to_string(i) +
                              " out of range");
    }
  }
  std::vector<double> coords;
  for (const Polygon& p : extra) {
    for (const Vec2& q : p) coords.insert(coords.end(), {q.x(), q.y()});
    coords.push_back(-1e300);  // polygon separator (no vertex has it: coordinates are at most 1e12)
  }
  Key key{present, std::move(coords), options.sample_spacing, options.convexify};
  std::promise<std::shared_ptr<const Roadmap>> promise;
  std::shared_future<std::shared_ptr<const Roadmap>> future;
  bool builder = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const bool standing = !std::get<1>(key).empty();
    if (standing && standing_sets_ >= kMaxStandingSets && built_.find(key) == built_.end())
      evict_standing_set();
    auto [it, inserted] = built_.try_emplace(key);
    if (inserted) {
      it->second.roadmap = promise.get_future().share();
      builder = true;
      if (standing) ++standing_sets_;
    }
    it->second.last_use = ++uses_;
    future = it->second.roadmap;
  }
  // Waiting happens outside the lock: another thread may still be building it.
  if (!builder) return future.get();
  // Built outside the lock so that different layouts build in parallel.
  try {
    std::vector<Polygon> layout;
    for (int i : present) layout.push_back(obstacles_[static_cast<std::size_t>(i)]);
    layout.insert(layout.end(), extra.begin(), extra.end());
    auto roadmap = std::make_shared<const Roadmap>(build_roadmap(boundary_, layout, options));
    promise.set_value(roadmap);
    return roadmap;
  } catch (...) {
    promise.set_exception(std::current_exception());
    throw;
  }
}

void RoadmapCache::evict_standing_set() {
  auto victim = built_.end();
  for (auto it = built_.begin(); it != built_.end(); ++it) {
    if (std::get<1>(it->first).empty()) continue;  // layout roadmaps stay
    // One still being built is in use: its builder and waiters hold the future.
    if (it->second.roadmap.wait_for(std::chrono::seconds(0)) != std::future_status::ready) continue;
    if (victim == built_.end() || it->second.last_use < victim->second.last_use) victim = it;
  }
  if (victim == built_.end()) return;  // all in construction: allow a few more for now
  built_.erase(victim);                // callers keep their shared_ptr; a later request rebuilds it
  --standing_sets_;
}

std::size_t RoadmapCache::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return built_.size() + chained_.size();
}

std::shared_ptr<const Roadmap> RoadmapCache::get_chained(std::vector<std::vector<int>> layouts,
                                                         const RoadmapOptions& options) {
  for (auto& l : layouts) {
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
  }
  std::sort(layouts.begin(), layouts.end());
  layouts.erase(std::unique(layouts.begin(), layouts.end()), layouts.end());
  if (layouts.empty()) layouts.emplace_back();
  if (layouts.size() == 1) return get(layouts.front(), options);
  if (layouts.size() > kMaxChainedLayouts)
    throw std::invalid_argument("RoadmapCache::get_chained: more than kMaxChainedLayouts layouts");
  ChainKey key{layouts, options.sample_spacing, options.convexify};
  std::promise<std::shared_ptr<const Roadmap>> promise;
  std::shared_future<std::shared_ptr<const Roadmap>> future;
  bool builder = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto [it, inserted] = chained_.try_emplace(key);
    if (inserted) {
      it->second = promise.get_future().share();
      builder = true;
    }
    future = it->second;
  }
  if (!builder) return future.get();
  try {
    // The parts (cached layout roadmaps, each built once), the obstacles
    // common to every layout and those of any.
    std::vector<std::shared_ptr<const Roadmap>> held;
    std::vector<const Roadmap*> parts;
    std::vector<int> common = layouts.front(), any;
    for (const auto& l : layouts) {
      held.push_back(get(l, options));
      parts.push_back(held.back().get());
      std::vector<int> both, either;
      std::set_intersection(common.begin(), common.end(), l.begin(), l.end(),
                            std::back_inserter(both));
      std::set_union(any.begin(), any.end(), l.begin(), l.end(), std::back_inserter(either));
      common = std::move(both), any = std::move(either);
    }
    std::vector<Polygon> common_polys, every_polys;
    for (int i : common) common_polys.push_back(obstacles_[static_cast<std::size_t>(i)]);
    for (int i : any) every_polys.push_back(obstacles_[static_cast<std::size_t>(i)]);
    auto roadmap = std::make_shared<const Roadmap>(
        chain_roadmaps(boundary_, common_polys, every_polys, parts, options));
    promise.set_value(roadmap);
    return roadmap;
  } catch (...) {
    promise.set_exception(std::current_exception());
    throw;
  }
}

}  // namespace sitesim::planning
