#include "sitesim/planning/route_timeline.h"

#include "route_cycle.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

namespace sitesim::planning {
namespace {

/// Collects the knots of a stream that slicing [t0, t1] keeps (see window()).
class WindowFilter {
 public:
  WindowFilter(double t0, double t1) : t0_(t0), t1_(t1) {}
  /// Takes the next knot; false once the first knot after t1 is taken.
  bool take(const Knot& k) {
    if (k.t < t0_) {
      before_ = k;
      return true;
    }
    inside_.push_back(k);
    return k.t <= t1_;
  }
  Trajectory result() {
    Trajectory out;
    if (before_) out.knots.push_back(*before_);
    out.knots.insert(out.knots.end(), inside_.begin(), inside_.end());
    return out;
  }

 private:
  double t0_, t1_;
  std::optional<Knot> before_;
  std::vector<Knot> inside_;
};

/// The direction of the first leg of positive length from `at` through
/// `wps[from..]`, if any.
std::optional<Vec2> next_heading(Vec2 at, const std::vector<Vec2>& wps, std::size_t from) {
  for (std::size_t i = from; i < wps.size(); ++i) {
    const Vec2 d = wps[i] - at;
    if (d.norm() > 1e-12) return Vec2(d.normalized());
    at = wps[i];
  }
  return std::nullopt;
}

}  // namespace

RouteTimeline::RouteTimeline(const RouteMotion& m, double horizon) {
  if (m.route.empty()) return;
  const double t0 = std::min(0.0, m.start);
  end_ = std::max(t0, m.until ? std::min(*m.until, horizon) : horizon);
  start_ = m.start;
  lead_.push_back({t0, m.route.front()});
  if (m.start > t0) lead_.push_back({std::min(m.start, end_), m.route.front()});
  if (m.start >= end_ || m.speed <= 0.0) return;
  repeats_ = m.pattern != MotionPattern::once;
  if (m.driven()) {
    driven_cycle(m);
    return;
  }
  // One cycle from route[0] at offset 0, zero-length legs skipped (no dwell).
  Vec2 at = m.route.front();
  double t = 0.0;
  for (const Vec2& target : detail::cycle_waypoints(m)) {
    const double len = (target - at).norm();
    if (len <= 1e-12) continue;
    t += len / m.speed;
    cycle_.push_back({t, target, false});
    if (m.dwell > 0.0) {
      t += m.dwell;
      cycle_.push_back({t, target, true});
    }
    at = target;
  }
  period_ = cycle_.empty() ? 0.0 : t;
}

void RouteTimeline::driven_cycle(const RouteMotion& m) {
  // Runs from rest to rest between stops (moving_body.h, route_trajectory):
  // each run by drive_run, then the dwell, then the turn to the next leg.
  const std::vector<Vec2> wps = detail::cycle_waypoints(m);
  const std::optional<Vec2> first = next_heading(m.route.front(), wps, 0);
  const std::size_t turn_around = m.pattern == MotionPattern::back_and_forth ? m.route.size() - 2 : wps.size();
  std::vector<Vec2> run{m.route.front()};
  double t = 0.0;
  for (std::size_t i = 0; i < wps.size(); ++i) {
    if ((wps[i] - run.back()).norm() <= 1e-12) continue;  // zero-length leg: no motion, no dwell
    const Vec2 in = (wps[i] - run.back()).normalized();
    run.push_back(wps[i]);
    const bool last = i + 1 == wps.size();
    std::optional<Vec2> out = next_heading(wps[i], wps, i + 1);
    if (last && repeats_) out = first;
    const double turn = out ? turn_seconds(in, *out, m.dynamics.turn_rate) : 0.0;
    if (!(last || i == turn_around || m.dwell > 0.0 || turn > 0.0)) continue;  // keeps its speed through
    for (const Knot& k : drive_run(speed_spans(run, m.speed, m.zones), m.dynamics, t))
      cycle_.push_back({k.t, k.p, false});
    t = cycle_.back().offset;
    for (const double stand : {m.dwell, turn}) {
      if (stand <= 0.0) continue;
      t += stand;
      cycle_.push_back({t, wps[i], true});
    }
    run.assign(1, wps[i]);
  }
  period_ = cycle_.empty() ? 0.0 : t;
}

Trajectory RouteTimeline::window(double t0, double t1) const {
  WindowFilter f(t0, t1);
  for (const Knot& k : lead_)
    if (!f.take(k)) return f.result();
  if (cycle_.empty()) return f.result();
  // Cycles that end two periods before t0 cannot hold the knot before it.
  // (Never past the cycle that holds the end, so the count stays an integer.)
  std::int64_t c = 0;
  if (repeats_ && t0 > start_ && std::isfinite(t0)) {
    const double last = std::floor((end_ - start_) / period_);
    c = static_cast<std::int64_t>(std::max(0.0, std::min(std::floor((t0 - start_) / period_), last) - 2.0));
  }
  Knot prev = c == 0 ? lead_.back() : Knot{start_ + static_cast<double>(c) * period_, cycle_.back().p};
  for (;; ++c) {
    const double base = start_ + static_cast<double>(c) * period_;
    for (const CycleKnot& k : cycle_) {
      const double at = base + k.offset;
      Knot next{std::min(at, end_), k.p};
      if (!k.dwell_end && at >= end_)  // cut while driving: where it is at the end
        next.p = prev.p + (k.p - prev.p) * ((end_ - prev.t) / (at - prev.t));
      if (!f.take(next) || at >= end_) return f.result();
      prev = next;
    }
    if (!repeats_) return f.result();
  }
}

}  // namespace sitesim::planning
