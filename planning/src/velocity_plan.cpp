// plan_velocity: runs the chosen planner, checks the result with the safety
// evaluator, and falls back to the least-exposure candidate when needed.
#include "sitesim/planning/velocity_plan.h"
#include "sitesim/planning/assert.h"
#include "sitesim/planning/conflict_time.h"

#include "velocity_internal.h"

#include <algorithm>
#include <cmath>

namespace sitesim::planning {
namespace {

void push_move(VelocityPlan& plan, double s0, double s1, double t0, double v) {
  if (s1 <= s0) return;
  plan.segments.push_back({PlanAction::move, t0, t0 + (s1 - s0) / v, s0, s1});
}

void push_stop(VelocityPlan& plan, double s, double t0, double t1) {
  if (t1 <= t0) return;
  if (!plan.segments.empty() && plan.segments.back().action == PlanAction::stop) {
    plan.segments.back().t1 = t1;
  } else {
    plan.segments.push_back({PlanAction::stop, t0, t1, s, s});
  }
  plan.wait += t1 - t0;
}

// True when walking from s0 to s1 on level tau takes no representable time
// (computed as push_move and push_stop do): late in a trip, a sliver of 1e-14
// between two stops rounds to t0 + 0.
bool no_time(double tau, double s0, double s1, double v) {
  const double t0 = tau + s0 / v;
  return t0 + (s1 - s0) / v <= t0 || tau + s1 / v <= t0;
}

}  // namespace

VelocityPlan plan_from_levels(const WorkerPath& path, double v, const std::vector<double>& levels,
                              const std::vector<double>& stops) {
  VelocityPlan plan;
  plan.status = PlanStatus::safe;
  plan.depart = levels.front();
  const double length = path.length();
  double s = 0.0;
  for (std::size_t i = 0; i < stops.size(); ++i) {
    double at = std::clamp(stops[i], s, length);
    // A MOVE without duration is no segment: a sliver before the goal is
    // walked before this stop, one before this stop is not walked at all.
    if (i + 1 == stops.size() && no_time(levels.back(), at, length, v)) at = length;
    if (no_time(levels[i], s, at, v)) at = s;
    push_move(plan, s, at, levels[i] + s / v, v);
    push_stop(plan, at, levels[i] + at / v, levels[i + 1] + at / v);
    s = at;
  }
  if (!no_time(levels.back(), s, length, v)) push_move(plan, s, length, levels.back() + s / v, v);
  plan.arrive = levels.back() + length / v;
  return plan;
}

VelocityPlan naive_plan(const WorkerPath& path, double v, double depart) {
  return plan_from_levels(path, v, {depart}, {});
}

Trajectory plan_trajectory(const WorkerPath& path, const VelocityPlan& plan) {
  Trajectory tr;
  tr.knots.push_back({plan.depart, path.position(0.0)});
  for (const PlanSegment& seg : plan.segments) {
    if (seg.action == PlanAction::move) {
      // A knot at every path vertex passed, so that the motion stays on the path.
      const double v = (seg.s1 - seg.s0) / (seg.t1 - seg.t0);
      for (std::size_t i = 0; i < path.cum().size(); ++i) {
        const double s = path.cum()[i];
        if (s > seg.s0 && s < seg.s1)
          tr.knots.push_back({seg.t0 + (s - seg.s0) / v, path.points()[i]});
      }
    }
    tr.knots.push_back({seg.t1, path.position(seg.s1)});
  }
  return tr;
}

VelocityPlan plan_velocity(const WorkerPath& path, const std::vector<MovingBody>& bodies, double rw,
                           double v, double depart, const PlanOptions& options) {
  SITESIM_PLANNING_EXPECTS(rw >= 0.0, "plan_velocity: worker radius must be >= 0");
  SITESIM_PLANNING_EXPECTS(v > 0.0 && std::isfinite(v),
                           "plan_velocity: worker speed must be finite and > 0");
  SITESIM_PLANNING_EXPECTS(std::isfinite(depart), "plan_velocity: departure must be finite");
  SITESIM_PLANNING_EXPECTS(options.safety_buffer >= 0.0,
                           "plan_velocity: safety buffer must be >= 0");
  SITESIM_PLANNING_EXPECTS(!std::isnan(options.horizon), "plan_velocity: horizon must be a number");
  VelocityPlan none;
  none.depart = none.arrive = depart;
  if (path.empty()) return none;
  const RegionQuery query{rw, options.safety_buffer, v, depart, options.horizon};
  if (options.mode == PlanMode::exact) {
    // Deepening on the horizon, as the sweep deepens on the level: the regions
    // of a long window cost what the window holds (a machine's slices over
    // all of it), while most plans arrive soon. A plan arriving by `until`
    // meets only pieces that start by then, and those are the same whatever
    // the horizon (a machine's part is covered past `until` by its envelope,
    // which no such plan reaches), so it is the plan of the whole window.
    // Without one by `until`, the window doubles, at most to a 480 s wait;
    // the last pass is the whole window with its fallback (an infinite
    // horizon, or a trip with no plan at all, ends there).
    for (double span = 30.0; span <= 480.0; span *= 2.0) {
      const double until = depart + path.length() / v + span;
      if (!(until < options.horizon)) break;
      RegionQuery q = query;
      q.horizon = until;
      const std::vector<RegionPiece> pieces = forbidden_regions(path, bodies, q);
      // (The passes below span found no plan on the same pieces: skipped.)
      const auto levels = detail::sweep_levels(pieces, path.length(), v, depart, until, {}, span);
      if (!levels) continue;
      if (!std::isfinite(levels->levels.back())) break;
      VelocityPlan plan = plan_from_levels(path, v, levels->levels, levels->stops);
      const SafetyReport check =
          evaluate_conflicts(plan_trajectory(path, plan), rw, bodies, options.safety_buffer);
      if (check.conflicts.empty() && plan.arrive <= until) return plan;
      break;  // (not expected) the whole window decides, with its fallback
    }
  }
  return detail::plan_on_regions(path, forbidden_regions(path, bodies, query), bodies, rw, v,
                                 depart, options);
}

VelocityPlan least_exposure_plan(const WorkerPath& path, const std::vector<MovingBody>& bodies,
                                 double rw, double v, double depart, const PlanOptions& options) {
  if (path.empty()) return plan_velocity(path, bodies, rw, v, depart, options);
  const RegionQuery query{rw, options.safety_buffer, v, depart, options.horizon};
  VelocityPlan best = detail::least_exposure(path, forbidden_regions(path, bodies, query),
                                             body_groups(bodies), v, depart, options.horizon);
  best.status = PlanStatus::unavoidable;
  return best;
}

VelocityPlan detail::plan_on_regions(const WorkerPath& path, const std::vector<RegionPiece>& pieces,
                                     const std::vector<MovingBody>& bodies, double rw, double v,
                                     double depart, const PlanOptions& options) {
  std::optional<detail::LevelPlan> levels;
  if (options.mode == PlanMode::exact) {
    levels = detail::sweep_levels(pieces, path.length(), v, depart, options.horizon);
  } else {
    levels = detail::paper_levels(pieces, path.length(), v, depart);
  }
  if (levels && std::isfinite(levels->levels.back())) {
    VelocityPlan plan = plan_from_levels(path, v, levels->levels, levels->stops);
    // The final check: a plan that overlaps a body is never reported safe.
    const SafetyReport check =
        evaluate_conflicts(plan_trajectory(path, plan), rw, bodies, options.safety_buffer);
    if (check.conflicts.empty() && plan.arrive <= options.horizon)
      return plan;                          // inf <= inf: finite above
    if (options.mode == PlanMode::paper) {  // reproduction: keep the paper's own plan
      plan.status = PlanStatus::unavoidable;
      return plan;
    }
  }
  if (!options.least_exposure) {
    VelocityPlan walk = naive_plan(path, v, depart);
    walk.status = PlanStatus::unavoidable;
    return walk;
  }
  VelocityPlan best =
      detail::least_exposure(path, pieces, body_groups(bodies), v, depart, options.horizon);
  best.status = PlanStatus::unavoidable;
  return best;
}

}  // namespace sitesim::planning
