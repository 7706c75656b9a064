// plan_velocity: runs the chosen planner, checks the result with the safety
// evaluator, and falls back to the least-exposure candidate when needed.
#include "sitesim/planning/velocity_plan.h"

#include "velocity_internal.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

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

struct Scored {
  VelocityPlan plan;
  double exposure;
};

/// A fallback candidate must end: a region that never ends (a body parked on
/// the path for good has top +inf) would give a plan that waits forever, whose
/// trajectory ends at t = inf and so shows no conflict at all (exposure 0) —
/// an infinite wait is never a plan. Candidates must also arrive by the horizon.
bool usable(const VelocityPlan& c, double horizon) {
  return std::isfinite(c.arrive) && (c.wait == 0.0 || c.arrive <= horizon);
}

/// The pieces a plan segment can meet, found without scanning them all: a
/// MOVE line keeps tau = t - s/v fixed, and a piece spans tau in
/// [t_min - s_max/v, t_max - s_min/v] (its box), so pieces sorted by that lower
/// bound are scanned only over [tau - widest span, tau]; spans over an hour
/// (bodies parked for good) are kept aside and always checked. STOP segments
/// at the start (the waits of the least-exposure candidates) use the pieces
/// touching s = 0; other STOP segments scan every piece.
class PieceIndex {
 public:
  PieceIndex(const std::vector<RegionPiece>& pieces, double v) : pieces_(pieces), v_(v) {
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      const StBox& b = pieces[i].box;
      const double lo = b.t_min - b.s_max / v, hi = b.t_max - b.s_min / v;
      if (!(hi - lo <= 3600.0)) {
        wide_.push_back(i);
      } else {
        by_lo_.push_back({lo, i});
        span_ = std::max(span_, hi - lo);
      }
      if (b.s_min <= 1e-9) at_start_.push_back(i);
    }
    std::sort(by_lo_.begin(), by_lo_.end());
  }

  /// Calls fn(piece) for every piece the segment can meet (a superset).
  template <class Fn>
  void for_each(const PlanSegment& seg, Fn&& fn) const {
    if (seg.action == PlanAction::move) {
      const double tau = seg.t0 - seg.s0 / v_;
      auto it = std::lower_bound(by_lo_.begin(), by_lo_.end(), std::make_pair(tau - span_, std::size_t{0}));
      for (; it != by_lo_.end() && it->first <= tau; ++it) fn(pieces_[it->second]);
      for (std::size_t i : wide_) fn(pieces_[i]);
    } else if (seg.s0 <= 1e-9) {
      for (std::size_t i : at_start_) fn(pieces_[i]);
    } else {
      for (const RegionPiece& p : pieces_) fn(p);
    }
  }

 private:
  const std::vector<RegionPiece>& pieces_;
  double v_;
  double span_ = 0.0;
  std::vector<std::pair<double, std::size_t>> by_lo_;
  std::vector<std::size_t> wide_, at_start_;
};

/// Time the plan spends inside the pieces, per body (overlapping pieces of one
/// body counted once), summed: the exposure evaluate_safety reports, computed
/// from the exact regions (closed-form line intervals) instead of the bodies'
/// knots, which is much cheaper for scoring many candidate plans.
double exposure_on_pieces(const PieceIndex& index, const VelocityPlan& plan) {
  struct Hit {
    std::size_t body;
    double t0, t1;
  };
  std::vector<Hit> hits;
  for (const PlanSegment& seg : plan.segments) {
    const double s_lo = std::min(seg.s0, seg.s1), s_hi = std::max(seg.s0, seg.s1);
    index.for_each(seg, [&](const RegionPiece& p) {
      if (p.box.s_max < s_lo || p.box.s_min > s_hi || p.box.t_max < seg.t0 || p.box.t_min > seg.t1) return;
      auto in = p.line_interval(seg.s0, seg.t0, seg.s1 - seg.s0, seg.t1 - seg.t0);
      if (!in) return;
      const double lo = std::max(0.0, in->lo), hi = std::min(1.0, in->hi);
      if (hi > lo) hits.push_back({p.body, seg.t0 + lo * (seg.t1 - seg.t0), seg.t0 + hi * (seg.t1 - seg.t0)});
    });
  }
  std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return std::tie(a.body, a.t0) < std::tie(b.body, b.t0); });
  double total = 0.0;
  for (std::size_t i = 0; i < hits.size();) {
    double lo = hits[i].t0, hi = hits[i].t1;
    std::size_t j = i + 1;
    for (; j < hits.size() && hits[j].body == hits[i].body; ++j) {
      if (hits[j].t0 > hi) {
        total += hi - lo;
        lo = hits[j].t0;
      }
      hi = std::max(hi, hits[j].t1);
    }
    total += hi - lo;
    i = j;
  }
  return total;
}

/// Least-exposure heuristic: the naive walk, "wait at the start until a
/// candidate level, then walk" for every finite candidate level, and the paper
/// plan when it is finite; the one with the least time in conflict (ties:
/// earlier arrival) wins. The naive walk is always a candidate, so the result
/// is finite and its residual conflicts are real (e.g. a body parked on the
/// path for the whole run: the walk through it, exposure = time within R).
Scored least_exposure(const WorkerPath& path, const std::vector<RegionPiece>& pieces, double v,
                      double depart, double horizon) {
  std::vector<VelocityPlan> candidates{naive_plan(path, v, depart)};
  const std::vector<double> levels = detail::candidate_levels(pieces, v, depart);
  const std::size_t step = levels.size() / 200 + 1;  // bound the work: at most ~200 waits
  for (std::size_t i = 0; i < levels.size(); i += step) {
    candidates.push_back(plan_from_levels(path, v, {depart, levels[i]}, {0.0}));
  }
  const detail::LevelPlan paper = detail::paper_levels(pieces, path.length(), v, depart);
  candidates.push_back(plan_from_levels(path, v, paper.levels, paper.stops));
  std::erase_if(candidates, [horizon](const VelocityPlan& c) { return !usable(c, horizon); });
  const PieceIndex index(pieces, v);
  Scored best{candidates.front(), std::numeric_limits<double>::infinity()};
  for (const VelocityPlan& c : candidates) {
    const double exposure = exposure_on_pieces(index, c);
    if (exposure < best.exposure - 1e-12 ||
        (std::abs(exposure - best.exposure) <= 1e-12 && c.arrive < best.plan.arrive)) {
      best = {c, exposure};
    }
  }
  return best;
}

}  // namespace

VelocityPlan plan_from_levels(const WorkerPath& path, double v, const std::vector<double>& levels,
                              const std::vector<double>& stops) {
  VelocityPlan plan;
  plan.status = PlanStatus::safe;
  plan.depart = levels.front();
  double s = 0.0;
  for (std::size_t i = 0; i < stops.size(); ++i) {
    const double at = std::clamp(stops[i], s, path.length());
    push_move(plan, s, at, levels[i] + s / v, v);
    push_stop(plan, at, levels[i] + at / v, levels[i + 1] + at / v);
    s = at;
  }
  push_move(plan, s, path.length(), levels.back() + s / v, v);
  plan.arrive = levels.back() + path.length() / v;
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
        if (s > seg.s0 && s < seg.s1) tr.knots.push_back({seg.t0 + (s - seg.s0) / v, path.points()[i]});
      }
    }
    tr.knots.push_back({seg.t1, path.position(seg.s1)});
  }
  return tr;
}

VelocityPlan plan_velocity(const WorkerPath& path, const std::vector<MovingBody>& bodies,
                           double rw, double v, double depart, const PlanOptions& options) {
  VelocityPlan none;
  none.depart = none.arrive = depart;
  if (path.empty()) return none;
  const RegionQuery query{rw, options.safety_buffer, v, depart, options.horizon};
  const std::vector<RegionPiece> pieces = forbidden_regions(path, bodies, query);
  std::optional<detail::LevelPlan> levels;
  if (options.mode == PlanMode::exact) {
    levels = detail::sweep_levels(pieces, path.length(), v, depart, options.horizon);
  } else {
    levels = detail::paper_levels(pieces, path.length(), v, depart);
  }
  if (levels && std::isfinite(levels->levels.back())) {
    VelocityPlan plan = plan_from_levels(path, v, levels->levels, levels->stops);
    // The final check: a plan that overlaps a body is never reported safe.
    const SafetyReport check = evaluate_conflicts(plan_trajectory(path, plan), rw, bodies, options.safety_buffer);
    if (check.conflicts.empty() && plan.arrive <= options.horizon) return plan;  // inf <= inf: finite above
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
  Scored best = least_exposure(path, pieces, v, depart, options.horizon);
  best.plan.status = PlanStatus::unavoidable;
  return best.plan;
}

}  // namespace sitesim::planning
