// Exact earliest-arrival STOP/MOVE planning: reachable arc-length sets per
// candidate level (docs/spacetime.md, "Exact plans", has the proof that the
// levels of some optimal plan are the departure level and region tops).
#include "velocity_internal.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace sitesim::planning::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMerge = 1e-9;  // gaps narrower than this (length units) are closed

/// Sorts and merges open blocked intervals; touching ones (a shared clip
/// boundary between two pieces of one region) merge. A piece clipped at the
/// path's ends s = 0 or s = length covers that end itself (the clip is closed
/// there and no neighbour piece closes the gap), so such intervals are pushed
/// past the end.
std::vector<Interval> merged(std::vector<Interval> v, double length) {
  for (Interval& i : v) {
    if (i.lo <= kMerge) i.lo = -1.0;
    if (i.hi >= length - kMerge) i.hi = length + 1.0;
  }
  std::sort(v.begin(), v.end(), [](const Interval& a, const Interval& b) { return a.lo < b.lo; });
  std::vector<Interval> out;
  for (const Interval& i : v) {
    if (!out.empty() && i.lo <= out.back().hi + kMerge) {
      out.back().hi = std::max(out.back().hi, i.hi);
    } else {
      out.push_back(i);
    }
  }
  return out;
}

/// A piece with its tau = t - s/v range, and the coefficients of its chord
/// along a MOVE line t = c + s/v: d(s) = (e - w c) + g s with g = u - w/v, so
/// |d| < R is the quadratic a s^2 + 2 b s + (|e - w c|^2 - R^2) < 0, a = |g|^2.
struct Ranged {
  const RegionPiece* piece;
  double bot, top;
  Vec2 g;
  double a;

  Ranged(const RegionPiece* p, double lo, double hi, double v)
      : piece(p), bot(lo), top(hi), g(p->u - p->w / v), a(g.squaredNorm()) {}

  /// The open s-interval of the MOVE line at level c inside the piece (the
  /// same as piece->line_interval(0, c, 1, 1/v), in fewer operations).
  std::optional<Interval> on_line(double c, double v) const {
    const RegionPiece& p = *piece;
    if (a <= 1e-12) return p.line_interval(0.0, c, 1.0, 1.0 / v);  // moves with the worker
    const Vec2 d0 = p.e - p.w * c;
    const double b = d0.dot(g), c0 = d0.squaredNorm() - p.R * p.R;
    const double disc = b * b - a * c0;
    if (disc <= 0.0) return std::nullopt;
    const double root = std::sqrt(disc);
    // Clip to s in [s0, s1] and t = c + s/v in [t0, t1].
    const double lo = std::max({(-b - root) / a, p.s0, v * (p.t0 - c)});
    const double hi = std::min({(-b + root) / a, p.s1, v * (p.t1 - c)});
    if (!(lo < hi)) return std::nullopt;
    return Interval{lo, hi};
  }
};

/// One level's reachable arc lengths: closed components, each reached first
/// (leftmost) at `lo`, which is where the worker stepped up onto this level.
using Reach = std::vector<Interval>;

/// Blocked s-intervals of the MOVE line t = c + s / v right of `from` (the
/// extension only walks right from the seeds, so pieces left of them cannot block it).
std::vector<Interval> line_blocks(const std::vector<const Ranged*>& active, double v, double c,
                                  double from, double length) {
  std::vector<Interval> out;
  for (const Ranged* r : active) {
    if (r->top <= c || r->bot >= c || r->piece->box.s_max < from) continue;
    if (auto i = r->on_line(c, v)) out.push_back(*i);
  }
  return merged(std::move(out), length);
}

/// True when [lo, hi] meets a component of `reach` (sorted, disjoint).
bool meets(const std::vector<Interval>& reach, double lo, double hi) {
  auto it = std::lower_bound(reach.begin(), reach.end(), lo,
                             [](const Interval& c, double x) { return c.hi < x; });
  return it != reach.end() && it->lo <= hi;
}

/// Blocked s-intervals of the band between levels a < b (the stops a -> b),
/// for the pieces over the reachable places only: a stop elsewhere is not tried.
std::vector<Interval> band_blocks(const std::vector<const Ranged*>& active, double v, double a,
                                  double b, const std::vector<Interval>& reach, double length) {
  std::vector<Interval> out;
  for (const Ranged* r : active) {
    if (r->top <= a || r->bot >= b) continue;
    if (!meets(reach, r->piece->box.s_min - kMerge, r->piece->box.s_max + kMerge)) continue;
    if (auto i = band_projection(*r->piece, v, a, b)) out.push_back(*i);
  }
  return merged(std::move(out), length);
}

/// Seeds (closed intervals) extended right along the line until its first block.
Reach extend(const std::vector<Interval>& seeds, const std::vector<Interval>& blocks,
             double length) {
  Reach out;
  std::size_t k = 0;
  for (const Interval& seed : seeds) {
    double x = seed.lo;
    if (!out.empty() && x <= out.back().hi) x = out.back().hi;  // already covered
    while (k < blocks.size() && blocks[k].hi <= x + kMerge) ++k;
    if (k < blocks.size() && blocks[k].lo <= x) x = blocks[k].hi;  // rounding: seed on a block
    if (x > seed.hi) continue;
    while (k < blocks.size() && blocks[k].hi <= x + kMerge) ++k;
    const double end = k < blocks.size() ? std::min(blocks[k].lo, length) : length;
    if (!out.empty() && x <= out.back().hi + kMerge) {
      out.back().hi = std::max(out.back().hi, end);
    } else {
      out.push_back({x, end});
    }
  }
  return out;
}

/// reach minus the open blocked intervals: the places where the stop is free.
std::vector<Interval> subtract(const Reach& reach, const std::vector<Interval>& blocks) {
  std::vector<Interval> out;
  std::size_t k = 0;
  for (const Interval& r : reach) {
    double x = r.lo;
    while (k < blocks.size() && blocks[k].hi < x) ++k;
    for (std::size_t i = k; i < blocks.size() && blocks[i].lo < r.hi; ++i) {
      if (blocks[i].lo >= x) out.push_back({x, blocks[i].lo});
      x = std::max(x, blocks[i].hi);
    }
    if (x <= r.hi) out.push_back({x, r.hi});
  }
  return out;
}

/// Walks back through the levels: each component's `lo` is the stop place.
LevelPlan backtrack(const std::vector<Reach>& reach, const std::vector<double>& levels,
                    double length) {
  LevelPlan plan;
  double target = length;
  std::vector<double> stops;
  for (std::size_t j = reach.size(); j-- > 1;) {
    for (const Interval& c : reach[j]) {
      if (target >= c.lo - kMerge && target <= c.hi + kMerge) {
        target = c.lo;
        break;
      }
    }
    stops.push_back(target);
  }
  std::reverse(stops.begin(), stops.end());
  plan.levels.assign(levels.begin(), levels.begin() + static_cast<std::ptrdiff_t>(reach.size()));
  plan.stops = stops;
  return plan;
}

/// The piece's range of levels tau = t - s/v: [min, max] over its closure
/// (nullopt when empty). An unclipped ellipse (its box strictly inside the clip
/// rectangle) has the closed form tau(z0) +- R |J^-T (-1/v, 1)|, J = [u, -w];
/// otherwise the exact clipped maximum (piece_max).
std::optional<Interval> level_range(const RegionPiece& p, double v) {
  const StBox& b = p.box;
  if (!p.parked() && b.s_min > p.s0 && b.s_max < p.s1 && b.t_min > p.t0 && b.t_max < p.t1) {
    const double det = -p.u.x() * p.w.y() + p.w.x() * p.u.y();
    const Vec2 row_s(-p.w.y() / det, p.w.x() / det), row_t(-p.u.y() / det, p.u.x() / det);
    const Vec2 row = row_t - row_s / v;  // tau as a row of J^-1 applied to (n - e)
    const double mid = -row.dot(p.e), half = p.R * row.norm();
    return Interval{mid - half, mid + half};
  }
  return piece_range(p, -1.0 / v, 1.0);
}

}  // namespace

double nudge(double c) { return c + 1e-7 + 1e-10 * std::abs(c); }

std::vector<double> candidate_levels(const std::vector<RegionPiece>& pieces, double v,
                                     double depart) {
  std::vector<double> out;
  for (const RegionPiece& p : pieces) {
    auto range = level_range(p, v);
    if (range && std::isfinite(range->hi) && range->hi > depart) out.push_back(nudge(range->hi));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

/// Derived levels of level c: at each place x where the MOVE line of c leaves
/// a piece, the highest upper boundary hi_P(x) - x/v below c (and above
/// `floor`) of the pieces there. A horizontal that passes over P's rising
/// boundary up to x and then steps up to c cannot be lower than that
/// (docs/spacetime.md, "Derived levels"). `near` holds the pieces with bot < c.
std::vector<double> derived_levels(const std::vector<const Ranged*>& near, double v, double c,
                                   double floor, double length) {
  std::vector<double> out;
  for (const Ranged* q : near) {
    if (q->top <= c) continue;
    auto exit = q->on_line(c, v);
    if (!exit || exit->hi <= 0.0 || exit->hi >= length) continue;
    const double x = exit->hi;
    // Every chord top below c at x (the highest is not always the one that
    // matters: it can belong to the piece glued below q along a clip line).
    for (const Ranged* p : near) {
      if (p->top <= floor || x < p->piece->box.s_min || x > p->piece->box.s_max) continue;
      auto chord = p->piece->t_interval(x);
      if (!chord) continue;
      const double hi = chord->hi - x / v;
      if (hi > floor && hi < c && std::isfinite(hi)) out.push_back(nudge(hi));
    }
  }
  return out;
}

std::optional<LevelPlan> exact_levels(const std::vector<RegionPiece>& pieces, double length,
                                      double v, double depart, double horizon) {
  std::vector<Ranged> ranged;
  for (const RegionPiece& p : pieces) {
    auto range = level_range(p, v);
    if (range && range->hi > depart) ranged.emplace_back(&p, range->lo, range->hi, v);
    if (p.contains(0.0, depart)) return std::nullopt;  // the worker starts inside a region
  }
  std::sort(ranged.begin(), ranged.end(), [](const Ranged& a, const Ranged& b) { return a.bot < b.bot; });
  // Pending levels, smallest first; a top is expanded into its derived levels
  // (which lie below it) the first time it comes up, then comes up again.
  using Pending = std::pair<double, bool>;  // (level, still to expand)
  std::priority_queue<Pending, std::vector<Pending>, std::greater<>> pending;
  for (double c : candidate_levels(pieces, v, depart)) pending.push({c, true});
  std::vector<double> levels{depart};
  std::vector<const Ranged*> active;
  std::size_t next = 0;
  std::vector<Reach> reach;
  for (;;) {
    const double c = levels.back();
    if (c + length / v > horizon) return std::nullopt;
    const double below = levels.size() == 1 ? c : levels[levels.size() - 2];
    std::erase_if(active, [below](const Ranged* r) { return r->top <= below; });
    for (; next < ranged.size() && ranged[next].bot < c; ++next) {
      if (ranged[next].top > below) active.push_back(&ranged[next]);
    }
    const std::vector<Interval> seeds = levels.size() == 1
        ? std::vector<Interval>{{0.0, 0.0}}
        : subtract(reach.back(), band_blocks(active, v, below, c, reach.back(), length));
    const double from = seeds.empty() ? length : seeds.front().lo;
    reach.push_back(extend(seeds, line_blocks(active, v, c, from - kMerge, length), length));
    if (reach.back().empty()) return std::nullopt;  // trapped: every reachable place is swept
    if (reach.back().back().hi >= length - kMerge) return backtrack(reach, levels, length);
    // The next level above c.
    for (;;) {
      if (pending.empty()) return std::nullopt;  // blocked for good (a body parks on the path)
      const auto [level, expand] = pending.top();
      pending.pop();
      if (level <= c) continue;
      if (!expand) {
        levels.push_back(level);
        break;
      }
      std::vector<const Ranged*> near = active;
      for (std::size_t k = next; k < ranged.size() && ranged[k].bot < level; ++k) near.push_back(&ranged[k]);
      for (double d : derived_levels(near, v, level, c, length)) pending.push({d, false});
      pending.push({level, false});
    }
  }
}

LevelPlan paper_levels(const std::vector<RegionPiece>& pieces, double length, double v,
                       double depart) {
  // The paper's quadrilateral is drawn around a whole forbidden region (its
  // Figure 3 box spans two path segments), so the greedy walk uses the
  // merged components' boxes.
  std::vector<StBox> boxes;
  for (const RegionComponent& c : merge_regions(pieces)) boxes.push_back(c.box);
  LevelPlan plan{{depart}, {}};
  double s = 0.0, t = depart;
  for (;;) {
    const StBox* hit = nullptr;
    double hit_s = kInf;
    for (const StBox& b : boxes) {
      if (b.s_max <= s || b.t_max <= t) continue;
      const double s_in = std::max({s, b.s_min, s + v * (b.t_min - t)});
      if (s_in < b.s_max && s_in < length && t + (s_in - s) / v < b.t_max && s_in < hit_s) {
        hit = &b;
        hit_s = s_in;
      }
    }
    if (!hit) return plan;
    // Algorithm 2 lines 7-11: stop at the box's left side, wait until its upper-left corner.
    const double stop = std::max(s, hit->s_min);
    plan.stops.push_back(stop);
    plan.levels.push_back(hit->t_max - stop / v);
    s = stop;
    t = hit->t_max;
  }
}

}  // namespace sitesim::planning::detail
