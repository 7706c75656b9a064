#pragma once
/// Ranking of alternative worker paths (paper IV.A: "sort all the
/// trajectories primarily based on the number of collisions they have and
/// secondly on their lengths").

#include "sitesim/planning/velocity_plan.h"

#include <cstddef>
#include <vector>

namespace sitesim::planning {

/// A ranking key; every key sorts ascending (fewer, shorter, earlier is better).
enum class RankKey {
  conflicts,  ///< conflicts of the naive walk (the paper's "collisions" of a path)
  length,     ///< path length
  arrival,    ///< arrival time of the STOP/MOVE plan
  wait,       ///< total waiting of the plan
  exposure,   ///< time in conflict of the plan (0 for a safe plan)
};

/// One evaluated alternative.
struct RankedPath {
  std::size_t index = 0;  ///< position in the input list
  std::size_t rank = 0;   ///< 1 = best
  double length = 0.0;    ///< length units
  std::size_t naive_conflicts = 0;
  double naive_exposure = 0.0;  ///< s
  VelocityPlan plan;            ///< the planned STOP/MOVE plan
  std::size_t plan_conflicts = 0;
  double plan_exposure = 0.0;  ///< s
};

/// Plans every path with `options` and sorts by `keys` lexicographically
/// (ties: input order). An empty key list means {conflicts, length}.
std::vector<RankedPath> rank_paths(const std::vector<WorkerPath>& paths,
                                   const std::vector<MovingBody>& bodies, double worker_radius,
                                   double worker_speed, double depart, const PlanOptions& options,
                                   std::vector<RankKey> keys = {});

}  // namespace sitesim::planning
