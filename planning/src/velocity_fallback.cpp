// The least-exposure fallback of an unavoidable trip (docs/spacetime.md,
// "Paper mode and unavoidable trips"): candidate plans scored by the time they
// spend inside the exact regions.
#include "velocity_internal.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>
#include <vector>

namespace sitesim::planning::detail {
namespace {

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
/// segment spans levels tau = t - s/v in [t0 - s1/v, t1 - s0/v] (a single
/// level for a MOVE line), and a piece spans [t_min - s_max/v, t_max - s_min/v]
/// (its box), so pieces sorted by that lower bound are scanned only from the
/// segment's lowest level minus the widest piece span; spans over an hour
/// (bodies parked for good) are kept aside and always checked.
class PieceIndex {
 public:
  PieceIndex(const std::vector<RegionPiece>& pieces, double v,
             const std::vector<std::size_t>& groups)
      : pieces_(pieces), v_(v), groups_(groups) {
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      const StBox& b = pieces[i].box;
      const double lo = b.t_min - b.s_max / v, hi = b.t_max - b.s_min / v;
      if (!(hi - lo <= 3600.0)) {
        wide_.push_back(i);
      } else {
        by_lo_.push_back({lo, i});
        span_ = std::max(span_, hi - lo);
      }
    }
    std::sort(by_lo_.begin(), by_lo_.end());
  }

  /// Calls fn(piece) for every piece the segment can meet (a superset).
  template <class Fn>
  void for_each(const PlanSegment& seg, Fn&& fn) const {
    const double lo = seg.t0 - std::max(seg.s0, seg.s1) / v_,
                 hi = seg.t1 - std::min(seg.s0, seg.s1) / v_;
    auto it =
        std::lower_bound(by_lo_.begin(), by_lo_.end(), std::make_pair(lo - span_, std::size_t{0}));
    for (; it != by_lo_.end() && it->first <= hi; ++it) fn(pieces_[it->second]);
    for (std::size_t i : wide_) fn(pieces_[i]);
  }

  /// The body whose exposure a piece of body `b` counts to (body_groups: one
  /// machine's parts are one body).
  std::size_t group(std::size_t b) const { return b < groups_.size() ? groups_[b] : b; }

 private:
  const std::vector<RegionPiece>& pieces_;
  double v_;
  double span_ = 0.0;
  std::vector<std::pair<double, std::size_t>> by_lo_;
  std::vector<std::size_t> wide_;
  const std::vector<std::size_t>& groups_;
};

/// Time inside one body's region along a plan segment (`body`: its group).
struct Hit {
  std::size_t body;
  double t0, t1;
};

/// The hits of a plan segment against the pieces it can meet.
void segment_hits(const PieceIndex& index, const PlanSegment& seg, std::vector<Hit>& hits) {
  const double s_lo = std::min(seg.s0, seg.s1), s_hi = std::max(seg.s0, seg.s1);
  index.for_each(seg, [&](const RegionPiece& p) {
    if (p.box.s_max < s_lo || p.box.s_min > s_hi || p.box.t_max < seg.t0 || p.box.t_min > seg.t1)
      return;
    auto in = p.line_interval(seg.s0, seg.t0, seg.s1 - seg.s0, seg.t1 - seg.t0);
    if (!in) return;
    const double lo = std::max(0.0, in->lo), hi = std::min(1.0, in->hi);
    if (hi > lo)
      hits.push_back(
          {index.group(p.body), seg.t0 + lo * (seg.t1 - seg.t0), seg.t0 + hi * (seg.t1 - seg.t0)});
  });
}

/// Hits sorted by (body, t0) and merged per body (overlapping pieces of one
/// body count once).
std::vector<Hit> merged_hits(std::vector<Hit> hits) {
  std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) {
    return std::tie(a.body, a.t0) < std::tie(b.body, b.t0);
  });
  std::vector<Hit> out;
  for (const Hit& h : hits) {
    if (!out.empty() && out.back().body == h.body && h.t0 <= out.back().t1) {
      out.back().t1 = std::max(out.back().t1, h.t1);
    } else {
      out.push_back(h);
    }
  }
  return out;
}

/// Time the plan spends inside the pieces, per body (the union over its
/// parts), summed: the exposure evaluate_safety reports (conflict_time), computed from the exact regions (closed-form line
/// intervals) instead of the bodies' knots, which is much cheaper for scoring
/// many candidate plans.
double exposure_on_pieces(const PieceIndex& index, const VelocityPlan& plan) {
  std::vector<Hit> hits;
  for (const PlanSegment& seg : plan.segments) segment_hits(index, seg, hits);
  double total = 0.0;
  for (const Hit& h : merged_hits(std::move(hits))) total += h.t1 - h.t0;
  return total;
}

/// Exposure of waiting at the start from `depart` until any c <= until: the
/// merged hits of the whole wait, per body, with running sums, so that each
/// "wait until c, then walk" candidate costs a binary search per body
/// instead of re-scanning thousands of pieces a long wait passes.
class StartWait {
 public:
  StartWait(const PieceIndex& index, double depart, double until) {
    std::vector<Hit> hits;
    if (until > depart) segment_hits(index, {PlanAction::stop, depart, until, 0.0, 0.0}, hits);
    const std::vector<Hit> merged = merged_hits(std::move(hits));
    for (std::size_t i = 0; i < merged.size();) {
      Body b;
      for (; i < merged.size() && (b.hits.empty() || merged[i].body == b.hits.front().body); ++i) {
        b.cum.push_back(b.cum.empty() ? 0.0 : b.cum.back() + (b.hits.back().t1 - b.hits.back().t0));
        b.hits.push_back(merged[i]);
      }
      bodies_.push_back(std::move(b));
    }
  }

  /// Time in conflict while waiting from depart to c.
  double until(double c) const {
    double total = 0.0;
    for (const Body& b : bodies_) {
      auto it = std::lower_bound(b.hits.begin(), b.hits.end(), c,
                                 [](const Hit& h, double x) { return h.t0 < x; });
      if (it == b.hits.begin()) continue;
      const std::size_t k =
          static_cast<std::size_t>(it - b.hits.begin()) - 1;  // last hit starting before c
      total += b.cum[k] + std::min(b.hits[k].t1, c) - b.hits[k].t0;
    }
    return total;
  }

 private:
  struct Body {
    std::vector<Hit> hits;    // disjoint, sorted
    std::vector<double> cum;  // time in the hits before each
  };
  std::vector<Body> bodies_;
};

/// True when the paper plan is known to wait for ever (so `usable` drops it)
/// without building it: a piece reaching the goal (s_max = length) that is
/// there from `depart` on and never ends (a body parked on the goal for
/// good). Its merged component's box holds that piece's box, so from any
/// (s < length, t >= depart) the MOVE line enters that box, and the greedy
/// walk stops before it and waits until its top, +inf (paper_levels' rule).
/// Merging a long window's pieces is the dearest part of the paper plan.
bool paper_never_ends(const std::vector<RegionPiece>& pieces, double length, double depart) {
  return std::any_of(pieces.begin(), pieces.end(), [&](const RegionPiece& p) {
    return p.box.t_max == std::numeric_limits<double>::infinity() && p.box.t_min <= depart &&
           p.box.s_max >= length && p.box.s_min < length;
  });
}

}  // namespace

// The naive walk is always a candidate, so the result is finite and its
// residual conflicts are real (e.g. a body parked on the path for the whole
// run: the walk through it, exposure = time within R).
VelocityPlan least_exposure(const WorkerPath& path, const std::vector<RegionPiece>& pieces,
                            const std::vector<std::size_t>& groups, double v, double depart,
                            double horizon) {
  const PieceIndex index(pieces, v, groups);
  Scored best{naive_plan(path, v, depart), std::numeric_limits<double>::infinity()};
  // Exposures within 1e-9 s (relative) are ties, which the earlier arrival
  // wins: the same conflict time summed over different segments differs in
  // the last bits, and that must not buy a much longer wait.
  auto consider = [&](const VelocityPlan& c, double exposure) {
    if (!usable(c, horizon)) return;
    const double tie = 1e-9 * (1.0 + std::min(exposure, best.exposure));
    if (exposure < best.exposure - tie ||
        (std::abs(exposure - best.exposure) <= tie && c.arrive < best.plan.arrive)) {
      best = {c, exposure};
    }
  };
  const VelocityPlan naive = naive_plan(path, v, depart);
  consider(naive, exposure_on_pieces(index, naive));
  // "Wait at the start until c, then walk": the wait's exposure from the
  // running sums, the walk's from its MOVE line (they meet only at t = c).
  const std::vector<double> levels = candidate_levels(pieces, v, depart);
  const std::size_t step = levels.size() / 200 + 1;  // bound the work: at most ~200 waits
  const StartWait wait(index, depart, levels.empty() ? depart : levels.back());
  for (std::size_t i = 0; i < levels.size(); i += step) {
    const VelocityPlan c = plan_from_levels(path, v, {depart, levels[i]}, {0.0});
    if (!usable(c, horizon)) continue;
    VelocityPlan walk;  // the MOVE after the stop (none on a path of length 0)
    if (c.segments.back().action == PlanAction::move) walk.segments.push_back(c.segments.back());
    consider(c, wait.until(levels[i]) + exposure_on_pieces(index, walk));
  }
  // One body at a time allowed: the earliest plan that avoids every other
  // body exactly (the sweep without that body). When a single body makes the
  // trip unavoidable (parked on the path past the horizon, or the worker
  // starts in its way) this keeps every other conflict out, stopping mid-path
  // where needed, which no start wait can do. Every body is tried when at
  // most 8 have regions on the path; otherwise only such blockers (at most 8):
  // relaxing each truck of a busy road would rarely pay off.
  std::vector<std::size_t> bodies, blockers;
  for (const RegionPiece& p : pieces) {
    if (std::find(bodies.begin(), bodies.end(), p.body) == bodies.end()) bodies.push_back(p.body);
    const bool blocks = (p.parked() && p.box.t_max >= horizon) || p.contains(0.0, depart);
    if (blocks && std::find(blockers.begin(), blockers.end(), p.body) == blockers.end())
      blockers.push_back(p.body);
  }
  if (bodies.size() <= 8) blockers = bodies;
  std::sort(blockers.begin(), blockers.end());
  if (blockers.size() > 8) blockers.resize(8);
  auto relaxed = [&](const std::vector<std::size_t>& ignore) {
    if (auto lv = sweep_levels(pieces, path.length(), v, depart, horizon, ignore)) {
      const VelocityPlan c = plan_from_levels(path, v, lv->levels, lv->stops);
      consider(c, exposure_on_pieces(index, c));
    }
  };
  for (std::size_t body : blockers) relaxed({body});
  if (!paper_never_ends(pieces, path.length(), depart)) {
    const LevelPlan paper = paper_levels(pieces, path.length(), v, depart);
    const VelocityPlan paper_plan = plan_from_levels(path, v, paper.levels, paper.stops);
    if (usable(paper_plan, horizon)) consider(paper_plan, exposure_on_pieces(index, paper_plan));
  }
  return best.plan;
}

}  // namespace sitesim::planning::detail
