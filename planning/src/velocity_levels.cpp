// Levels (tau = t - s/v) of the region pieces: their tops, the candidate
// waits of the least-exposure fallback, and the paper's greedy Algorithm 2 on
// bounding boxes (paper III.B), kept for reproduction. The exact planner is
// the sweep in velocity_sweep.cpp.
#include "velocity_internal.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace sitesim::planning::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The piece's range of levels tau = t - s/v: [min, max] over its closure
/// (nullopt when empty). An unclipped ellipse (its box strictly inside the clip
/// rectangle) has the closed form tau(z0) +- R |J^-T (-1/v, 1)|, J = [u, -w];
/// otherwise the exact clipped extremes (piece_range).
std::optional<Interval> level_range(const RegionPiece& p, double v) {
  const StBox& b = p.box;
  if (!p.parked() && !p.boxed() && b.s_min > p.s0 && b.s_max < p.s1 && b.t_min > p.t0 &&
      b.t_max < p.t1) {
    const double det = -p.u.x() * p.w.y() + p.w.x() * p.u.y();
    const Vec2 row_s(-p.w.y() / det, p.w.x() / det), row_t(-p.u.y() / det, p.u.x() / det);
    const Vec2 row = row_t - row_s / v;  // tau as a row of J^-1 applied to (n - e)
    const double mid = -row.dot(p.e), half = p.R * row.norm();
    return Interval{mid - half, mid + half};
  }
  return piece_range(p, -1.0 / v, 1.0);
}

/// A level nudged just above c: the MOVE line then clears a region whose top
/// is c by a margin far above rounding, yet far below any physical time.
double nudge(double c) { return c + 1e-7 + 1e-10 * std::abs(c); }

}  // namespace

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

LevelPlan paper_levels(const std::vector<RegionPiece>& pieces, double length, double v,
                       double depart) {
  // The paper's quadrilateral is drawn around a whole forbidden region (its
  // Figure 3 box spans two path segments), so the greedy walk uses the
  // merged components' boxes.
  std::vector<StBox> boxes;
  for (const RegionComponent& c : merge_regions(pieces)) boxes.push_back(c.box);
  // Boxes by start time: the MOVE line from (s, t) reaches the path's end at
  // t + (length - s)/v, so later boxes are not scanned; boxes already passed
  // in s or in t never come back (both only grow) and are dropped.
  std::vector<std::size_t> alive(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) alive[i] = i;
  std::sort(alive.begin(), alive.end(), [&](std::size_t a, std::size_t b) {
    return std::tie(boxes[a].t_min, a) < std::tie(boxes[b].t_min, b);
  });
  LevelPlan plan{{depart}, {}};
  double s = 0.0, t = depart;
  for (;;) {
    std::erase_if(alive, [&](std::size_t i) { return boxes[i].s_max <= s || boxes[i].t_max <= t; });
    const double t_end = t + (length - s) / v;
    std::size_t hit = boxes.size();
    double hit_s = kInf;
    for (std::size_t i : alive) {
      const StBox& b = boxes[i];
      if (b.t_min >= t_end) break;
      const double s_in = std::max({s, b.s_min, s + v * (b.t_min - t)});
      if (s_in < b.s_max && s_in < length && t + (s_in - s) / v < b.t_max &&
          (s_in < hit_s || (s_in == hit_s && i < hit))) {
        hit = i;
        hit_s = s_in;
      }
    }
    if (hit == boxes.size()) return plan;
    // Algorithm 2 lines 7-11: stop at the box's left side, wait until its upper-left corner.
    const double stop = std::max(s, boxes[hit].s_min);
    plan.stops.push_back(stop);
    plan.levels.push_back(boxes[hit].t_max - stop / v);
    s = stop;
    t = boxes[hit].t_max;
  }
}

}  // namespace sitesim::planning::detail
