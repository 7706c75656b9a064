#include "report_st.h"

#include "sitesim/planning/forbidden_region.h"
#include "sitesim/planning/trajectory_window.h"

#include <algorithm>
#include <optional>
#include <tuple>

namespace sitesim::cli::report {
namespace {

using planning::MovingBody;
using planning::RegionPiece;

// The blocked t-interval at s, clamped to the diagram's time range.
std::optional<planning::Interval> blocked(const RegionPiece& p, double s, const StQuery& q) {
  auto in = p.t_interval(s);
  if (!in) return std::nullopt;
  in->lo = std::max(in->lo, q.t_min);
  in->hi = std::min(in->hi, q.t_max);
  if (!(in->lo < in->hi)) return std::nullopt;
  return in;
}

// Lower chain forward, upper chain backward: a simple polygon, since every
// vertical line meets a (clipped) ellipse piece in one interval.
std::optional<RegionOutline> outline(const RegionPiece& p, const StQuery& q) {
  const double lo = std::max(p.s0, p.box.s_min), hi = std::min(p.s1, p.box.s_max);
  const double inset = 1e-9 * std::max(1.0, hi - lo);  // the set is open: its tips have zero width
  std::vector<std::array<double, 2>> bottom, top;
  for (int i = 0; i < q.samples; ++i) {
    const double f = static_cast<double>(i) / static_cast<double>(q.samples - 1);
    const double s = std::clamp(lo + f * (hi - lo), lo + inset, hi - inset);
    if (auto in = blocked(p, s, q)) {
      bottom.push_back({s, in->lo});
      top.push_back({s, in->hi});
    }
  }
  if (bottom.empty()) return std::nullopt;
  RegionOutline r{p.body, bottom};
  r.st.insert(r.st.end(), top.rbegin(), top.rend());
  return r;
}

}  // namespace

std::vector<RegionOutline> trip_region_outlines(const std::vector<planning::Vec2>& path,
                                                const std::vector<MovingBody>& bodies,
                                                const StQuery& query) {
  std::vector<RegionOutline> out;
  const planning::WorkerPath wp(path);
  if (wp.segment_count() == 0 || !(query.t_min < query.t_max)) return out;
  std::vector<MovingBody> window;
  // The one window of body motion (trajectory_window.h).
  for (const MovingBody& b : bodies)
    window.push_back(planning::window(b, query.t_min, query.t_max));
  const planning::RegionQuery rq{.worker_radius = query.worker_radius,
                                 .safety_buffer = query.safety_buffer,
                                 .worker_speed = query.worker_speed,
                                 .depart = query.t_min,
                                 .horizon = query.t_max};
  for (const RegionPiece& p : planning::forbidden_regions(wp, window, rq))
    if (auto o = outline(p, query)) out.push_back(std::move(*o));
  std::sort(out.begin(), out.end(), [](const RegionOutline& a, const RegionOutline& b) {
    return std::tie(a.st.front()[1], a.body, a.st.front()[0]) <
           std::tie(b.st.front()[1], b.body, b.st.front()[0]);
  });
  if (out.size() > query.max_pieces) out.resize(query.max_pieces);
  return out;
}

}  // namespace sitesim::cli::report
