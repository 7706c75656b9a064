#pragma once
// Private to the velocity planners: a plan as its MOVE levels and stop places.

#include "sitesim/planning/forbidden_region.h"
#include "sitesim/planning/velocity_plan.h"

#include <optional>
#include <vector>

namespace sitesim::planning::detail {

/// MOVE lines t = level_i + s / v; the worker steps from level i to i+1 at stops[i].
struct LevelPlan {
  std::vector<double> levels;
  std::vector<double> stops;
};

/// The earliest-arrival STOP/MOVE plan outside every piece (open sets) by an
/// exact sweep over arc length (docs/spacetime.md, "Exact plans"): optimal by
/// construction up to a 1e-9 s tolerance for touching chords; nullopt when
/// none arrives by `horizon` (or the worker starts inside a region). Pieces
/// of the bodies in `ignore` are left out (the fallback's relaxed plans).
/// The level's iterative deepening starts at depart + first_span (a caller
/// that knows no plan waits less skips the passes below).
std::optional<LevelPlan> sweep_levels(const std::vector<RegionPiece>& pieces, double length,
                                      double v, double depart, double horizon,
                                      const std::vector<std::size_t>& ignore = {},
                                      double first_span = 30.0);

/// Every earliest arrival the sweep reaches at s = length, one per gap of the
/// vertical there: lo = the gap's lowest reachable level tau (arrival =
/// tau + length / v), hi = the lowest chord bottom above it (the gap's end,
/// +inf when nothing blocks the end point later within the pieces given).
/// Same rules as sweep_levels but without the iterative deepening (a cutoff
/// would hide the ceilings of the gaps it keeps), except that a depart within
/// 1e-6 s below the top of a chord at s = 0 waits until that top (a depart
/// that is another arc's arrival: the same chord computed along another
/// segment differs by rounding). Empty when the worker starts inside a region,
/// nothing arrives by `horizon`, or length <= 0.
std::vector<Interval> sweep_arrivals(const std::vector<RegionPiece>& pieces, double length,
                                     double v, double depart, double horizon);

/// The end (tau) of the gap of the vertical s = length that holds `floor`,
/// as sweep_arrivals(pieces, length, v, floor, horizon) computes it for that
/// gap: the lowest closure chord bottom above floor + 1e-9 of the pieces
/// present at s = length (+inf when none). For the roadmap search's no-wait
/// traversals, which skip the sweep but must name the far end's interval as
/// the sweep does.
double gap_ceiling(const std::vector<RegionPiece>& pieces, double length, double v, double floor,
                   double horizon);

/// plan_velocity on the regions of `path` already computed: the planner, the
/// independent final safety check against `bodies`, and the fallback. The
/// pieces are forbidden_regions' with the plan's depart and horizon; in exact
/// mode without the least-exposure fallback they may leave out pieces no plan
/// arriving by the horizon meets (a region entirely before the worker can
/// reach its segment, or entirely after the horizon): the sweep ignores them.
VelocityPlan plan_on_regions(const WorkerPath& path, const std::vector<RegionPiece>& pieces,
                             const std::vector<MovingBody>& bodies, double worker_radius,
                             double worker_speed, double depart, const PlanOptions& options);

/// The paper's Algorithm 2 on the bounding boxes of the connected regions:
/// walk until the MOVE line would enter a box, wait at the box's left edge
/// until its top (the upper-left corner), go on.
LevelPlan paper_levels(const std::vector<RegionPiece>& pieces, double length, double v,
                       double depart);

/// The least-exposure plan of an unavoidable trip: among the naive walk,
/// "wait at the start until a candidate level, then walk" (at most ~200),
/// the earliest plan avoiding every body but one (a body that blocks past the
/// horizon or at the start; any body when at most 8 have pieces; at most 8),
/// and the paper plan, the one with the least
/// time inside the pieces (ties: the earlier arrival); waiting candidates must
/// arrive by `horizon`. A heuristic, not the global minimum. Always finite
/// (the naive walk is a candidate). Status left as plan_from_levels sets it.
/// `groups`: body_groups of the bodies the pieces index (the exposure of one
/// body counts its parts' overlapping times once, as conflict_time does).
VelocityPlan least_exposure(const WorkerPath& path, const std::vector<RegionPiece>& pieces,
                            const std::vector<std::size_t>& groups, double v, double depart,
                            double horizon);

/// Candidate levels: tops (max of t - s/v) of the pieces above `depart`,
/// nudged up by a rounding margin, sorted and unique.
std::vector<double> candidate_levels(const std::vector<RegionPiece>& pieces, double v,
                                     double depart);

}  // namespace sitesim::planning::detail
