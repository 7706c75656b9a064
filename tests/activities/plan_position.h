#pragma once
// The worker's position at time t of an executed plan, recomputed from the
// trip record's STOP/MOVE pieces and path (independent of the planner's code).

#include "sitesim/activities/results.h"

#include <algorithm>
#include <cstddef>

namespace sitesim::activities::test {

inline Vec2 worker_at(const TripRecord& trip, double t) {
  double s = 0.0;
  for (const auto& p : trip.plan) {
    if (t < p.t0) break;
    s = p.action == planning::PlanAction::stop || p.t1 <= p.t0
            ? p.s1
            : p.s0 + (p.s1 - p.s0) * std::min(1.0, (t - p.t0) / (p.t1 - p.t0));
  }
  for (std::size_t i = 0; i + 1 < trip.path.size(); ++i) {
    const double len = (trip.path[i + 1] - trip.path[i]).norm();
    if (s <= len || i + 2 == trip.path.size())
      return trip.path[i] + (trip.path[i + 1] - trip.path[i]) * std::min(1.0, s / len);
    s -= len;
  }
  return trip.path.front();
}

}  // namespace sitesim::activities::test
