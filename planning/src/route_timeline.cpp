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

/// The first leg of positive length from `at` through `wps[from..]`, if any:
/// the index of the waypoint it arrives at and the point it leaves.
struct Leg {
  std::size_t to;
  Vec2 from;
};
std::optional<Leg> next_leg(Vec2 at, const std::vector<Vec2>& wps, std::size_t from) {
  for (std::size_t i = from; i < wps.size(); ++i) {
    if ((wps[i] - at).norm() > 1e-12) return Leg{i, at};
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
  const std::optional<bool> first_reverse = m.driven() ? driven_cycle(m) : constant_cycle(m);
  if (first_reverse) {
    lead_.back().reverse = *first_reverse;
    if (repeats_) cycle_.back().reverse = *first_reverse;  // its end starts the next cycle
  }
}

std::optional<bool> RouteTimeline::constant_cycle(const RouteMotion& m) {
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
    if (!first_reverse)
      first_reverse = reverse[i];
    else
      cycle_.back().reverse = reverse[i];
    t += len / m.speed;
    cycle_.push_back({t, target, false});
    if (m.dwell > 0.0) {
      t += m.dwell;
      cycle_.push_back({t, target, true});
    }
    at = target;
  }
  period_ = cycle_.empty() ? 0.0 : t;
  return first_reverse;
}

std::optional<bool> RouteTimeline::driven_cycle(const RouteMotion& m) {
  // Runs from rest to rest between stops (moving_body.h, route_trajectory):
  // each run by drive_run, then the dwell, then the turn to the next leg.
  // Headings are where the body faces (opposite to the motion on a reversed
  // leg), and it stops where it changes between forwards and backwards.
  const std::vector<Vec2> wps = detail::cycle_waypoints(m);
  const std::vector<bool> rev = detail::cycle_reverse(m);
  auto facing = [&](const Vec2& from, std::size_t i) {
    const Vec2 d = (wps[i] - from).normalized();
    return rev[i] ? Vec2(-d) : d;
  };
  const std::optional<Leg> first = next_leg(m.route.front(), wps, 0);
  const std::size_t turn_around =
      m.pattern == MotionPattern::back_and_forth ? m.route.size() - 2 : wps.size();
  std::vector<Vec2> run{m.route.front()};
  std::optional<bool> first_reverse;  // the cycle's first leg: it leaves the lead's last knot
  double t = 0.0;
  for (std::size_t i = 0; i < wps.size(); ++i) {
    if ((wps[i] - run.back()).norm() <= 1e-12) continue;  // zero-length leg: no motion, no dwell
    const Vec2 in = facing(run.back(), i);
    const bool back = rev[i];  // every leg of a run has the leg's flag (a change stops below)
    run.push_back(wps[i]);
    const bool last = i + 1 == wps.size();
    std::optional<Leg> next = next_leg(wps[i], wps, i + 1);
    if (last && repeats_) next = first;
    const double turn =
        next ? turn_seconds(in, facing(next->from, next->to), m.dynamics.turn_rate) : 0.0;
    const bool gear = next && rev[next->to] != back;
    if (!(last || i == turn_around || m.dwell > 0.0 || turn > 0.0 || gear))
      continue;  // keeps its speed through
    if (!first_reverse)
      first_reverse = back;
    else
      cycle_.back().reverse = back;
    const std::vector<Knot> knots = drive_run(speed_spans(run, m.speed, m.zones), m.dynamics, t);
    for (std::size_t k = 0; k < knots.size(); ++k)
      cycle_.push_back({knots[k].t, knots[k].p, false, back && k + 1 < knots.size()});
    t = cycle_.back().offset;
    for (const double stand : {m.dwell, turn}) {
      if (stand <= 0.0) continue;
      t += stand;
      cycle_.push_back({t, wps[i], true});
    }
    run.assign(1, wps[i]);
  }
  period_ = cycle_.empty() ? 0.0 : t;
  return first_reverse;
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
    c = static_cast<std::int64_t>(
        std::max(0.0, std::min(std::floor((t0 - start_) / period_), last) - 2.0));
  }
  Knot prev = c == 0 ? lead_.back()
                     : Knot{start_ + static_cast<double>(c) * period_, cycle_.back().p,
                            cycle_.back().reverse};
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
