#include "sitesim/planning/ranking.h"

#include <algorithm>

namespace sitesim::planning {
namespace {

double key_value(const RankedPath& r, RankKey k) {
  switch (k) {
    case RankKey::conflicts:
      return static_cast<double>(r.naive_conflicts);
    case RankKey::length:
      return r.length;
    case RankKey::arrival:
      return r.plan.arrive;
    case RankKey::wait:
      return r.plan.wait;
    case RankKey::exposure:
      return r.plan_exposure;
  }
  return 0.0;
}

}  // namespace

std::vector<RankedPath> rank_paths(const std::vector<WorkerPath>& paths,
                                   const std::vector<MovingBody>& bodies, double rw, double v,
                                   double depart, const PlanOptions& options,
                                   std::vector<RankKey> keys) {
  if (keys.empty()) keys = {RankKey::conflicts, RankKey::length};
  std::vector<RankedPath> out;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    RankedPath r;
    r.index = i;
    r.length = paths[i].length();
    const SafetyReport naive =
        evaluate_safety(naive_trajectory(paths[i], v, depart), rw, bodies, options.safety_buffer);
    r.naive_conflicts = naive.conflicts.size();
    r.naive_exposure = naive.exposure;
    r.plan = plan_velocity(paths[i], bodies, rw, v, depart, options);
    const SafetyReport planned =
        evaluate_safety(plan_trajectory(paths[i], r.plan), rw, bodies, options.safety_buffer);
    r.plan_conflicts = planned.conflicts.size();
    r.plan_exposure = planned.exposure;
    out.push_back(r);
  }
  std::stable_sort(out.begin(), out.end(), [&keys](const RankedPath& a, const RankedPath& b) {
    for (RankKey k : keys) {
      const double x = key_value(a, k), y = key_value(b, k);
      if (x != y) return x < y;
    }
    return false;
  });
  for (std::size_t i = 0; i < out.size(); ++i) out[i].rank = i + 1;
  return out;
}

}  // namespace sitesim::planning
