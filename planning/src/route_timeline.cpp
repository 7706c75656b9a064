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

}  // namespace

RouteTimeline::RouteTimeline(const RouteMotion& m, double horizon) {
  if (m.route.empty()) return;
  const double t0 = std::min(0.0, m.start);
  end_ = std::max(t0, m.until ? std::min(*m.until, horizon) : horizon);
  start_ = m.start;
  lead_.push_back({t0, m.route.front()});
  if (m.start > t0) lead_.push_back({std::min(m.start, end_), m.route.front()});
  if (m.start >= end_ || m.speed <= 0.0) return;
  // One cycle from route[0] at offset 0, zero-length legs skipped (no dwell).
  Vec2 at = m.route.front();
  double t = 0.0;
  const std::vector<Vec2> waypoints = detail::cycle_waypoints(m);
  const std::vector<bool> reverse = detail::cycle_reverse(m);
  std::optional<bool> first_reverse;  // the cycle's first leg: it leaves the lead's last knot
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const Vec2& target = waypoints[i];
    const double len = (target - at).norm();
    if (len <= 1e-12) continue;
    if (!first_reverse) first_reverse = reverse[i];
    else cycle_.back().reverse = reverse[i];
    t += len / m.speed;
    cycle_.push_back({t, target, false});
    if (m.dwell > 0.0) {
      t += m.dwell;
      cycle_.push_back({t, target, true});
    }
    at = target;
  }
  period_ = cycle_.empty() ? 0.0 : t;
  repeats_ = m.pattern != MotionPattern::once;
  if (first_reverse) {
    lead_.back().reverse = *first_reverse && m.start < end_;
    if (repeats_) cycle_.back().reverse = *first_reverse;  // its end starts the next cycle
  }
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
  Knot prev = c == 0 ? lead_.back()
                     : Knot{start_ + static_cast<double>(c) * period_, cycle_.back().p, cycle_.back().reverse};
  for (;; ++c) {
    const double base = start_ + static_cast<double>(c) * period_;
    for (const CycleKnot& k : cycle_) {
      const double at = base + k.offset;
      Knot next{std::min(at, end_), k.p, k.reverse && at < end_};
      if (!k.dwell_end && at >= end_)  // cut while driving: where it is at the end
        next.p = prev.p + (k.p - prev.p) * ((end_ - prev.t) / (at - prev.t));
      if (!f.take(next) || at >= end_) return f.result();
      prev = next;
    }
    if (!repeats_) return f.result();
  }
}

}  // namespace sitesim::planning
