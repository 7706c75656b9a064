#pragma once
/// STOP/MOVE velocity plans of a worker along a fixed path (paper III.B,
/// Algorithm 2): the worker either walks forward at exactly its speed or
/// stands still. Times in seconds, arc length s in length units.

#include "sitesim/planning/forbidden_region.h"
#include "sitesim/planning/safety.h"

#include <limits>
#include <vector>

namespace sitesim::planning {

/// Outcome of planning one trip.
enum class PlanStatus {
  safe,  ///< the plan never comes closer than the threshold to any body (checked)
  unavoidable,  ///< no collision-free plan (within the horizon, for this mode): least-exposure plan returned
  unreachable,  ///< no path to walk (empty path)
};

/// What the worker does on one plan segment.
enum class PlanAction { move, stop };

/// One plan segment: MOVE has s1 - s0 = speed (t1 - t0) > 0; STOP has s1 = s0, t1 > t0.
struct PlanSegment {
  PlanAction action = PlanAction::move;
  double t0 = 0.0, t1 = 0.0;
  double s0 = 0.0, s1 = 0.0;
};

/// A plan: contiguous segments from (0, depart) to (length, arrive).
struct VelocityPlan {
  PlanStatus status = PlanStatus::unreachable;
  double depart = 0.0;  ///< s
  double arrive = 0.0;  ///< s, = depart + length / speed + wait
  double wait = 0.0;    ///< s, total STOP time
  std::vector<PlanSegment> segments;
};

/// Which planner.
enum class PlanMode {
  exact,  ///< earliest arrival among all STOP/MOVE plans outside the exact regions
  paper,  ///< the paper's greedy Algorithm 2 on bounding boxes (for reproduction)
};

/// Planner options.
struct PlanOptions {
  PlanMode mode = PlanMode::exact;
  double safety_buffer = 0.0;  ///< length units, >= 0, added to the sum of radii
  double horizon = std::numeric_limits<double>::infinity();  ///< s: a safe plan must arrive by then
  /// When no safe plan exists: search the least-exposure plan (true), or just
  /// return the naive walk as `unavoidable` (false: for a caller that will
  /// plan again with a longer horizon and would discard the fallback).
  bool least_exposure = true;
};

/// Plans the worker (disk of radius worker_radius > 0, speed worker_speed > 0)
/// along `path` from `depart` against `bodies`. `exact`: the earliest arrival
/// among all STOP/MOVE plans that never enter an exact region, by a sweep over
/// arc length (docs/spacetime.md, "The sweep"; exact up to a 1e-9 s tolerance
/// for touching chords). When none arrives by the horizon, or the paper
/// procedure's plan fails the final check, the status is `unavoidable` and the
/// plan is the least-exposure candidate (a heuristic, always finite: the naive
/// walk is a candidate; skipped when options.least_exposure is false). Every
/// plan reported `safe` has passed the independent safety evaluator with no
/// conflict.
VelocityPlan plan_velocity(const WorkerPath& path, const std::vector<MovingBody>& bodies,
                           double worker_radius, double worker_speed, double depart,
                           const PlanOptions& options = {});

/// plan_velocity's least-exposure fallback alone (status `unavoidable`), for
/// a caller that already knows that no collision-free plan along `path`
/// arrives by options.horizon (the roadmap search found none on any route of
/// a roadmap that holds this path, in the same window against the same
/// bodies): the same plan as plan_velocity in exact mode, without its sweep.
VelocityPlan least_exposure_plan(const WorkerPath& path, const std::vector<MovingBody>& bodies,
                                 double worker_radius, double worker_speed, double depart,
                                 const PlanOptions& options = {});

/// The plan as a timed trajectory (one knot per segment boundary).
Trajectory plan_trajectory(const WorkerPath& path, const VelocityPlan& plan);

/// The plan that walks without stopping (status left `safe`, not checked).
VelocityPlan naive_plan(const WorkerPath& path, double worker_speed, double depart);

/// Builds a plan from the levels tau_i = t - s / speed of its MOVE lines and the
/// arc lengths where it steps from level i to i+1 (stops.size() == levels.size() - 1,
/// levels increasing, stops non-decreasing). Used by the planners and tests.
VelocityPlan plan_from_levels(const WorkerPath& path, double worker_speed,
                              const std::vector<double>& levels, const std::vector<double>& stops);

}  // namespace sitesim::planning
