// Articulated machines: closed-form poses of their parts over the work cycle
// and the certified time slices the space-time code stands in for them
// (docs/spacetime.md, "Articulated machines").
#include "sitesim/planning/machine.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sitesim::planning {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec2 unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

/// Linear from x0 to x1 over [0, arrive], then x1 (x0 throughout when arrive is 0).
double ramp(double x0, double x1, double arrive, double tau) {
  if (!(arrive > 0.0)) return tau > 0.0 ? x1 : x0;
  return x0 + (x1 - x0) * std::clamp(tau / arrive, 0.0, 1.0);
}

}  // namespace

Machine::Machine(const ExcavatorSpec& spec, CycleSchedule schedule, double slice_bound)
    : ex_(spec), schedule_(std::move(schedule)), slice_bound_(slice_bound), pivot_(spec.base) {
  // Swing to dump, dwell, swing back, dwell; at rest at dig.
  const double swing = std::abs(spec.dump - spec.dig) / spec.swing_rate;
  phases_ = {{0.0, swing, spec.dig, spec.dump, swing, 0.0, 0.0, 0.0, true},
             {swing, spec.dwell_dump, spec.dump, spec.dump, 0.0, 0.0, 0.0, 0.0, true},
             {swing + spec.dwell_dump, swing, spec.dump, spec.dig, swing, 0.0, 0.0, 0.0, true},
             {2.0 * swing + spec.dwell_dump, spec.dwell_dig, spec.dig, spec.dig, 0.0, 0.0, 0.0, 0.0,
              true}};
  rest_angle_ = spec.dig;
  for (const Phase& p : phases_) period_ += p.duration;
  build_cycle_slices();
}

Machine::Machine(const CraneSpec& spec, CycleSchedule schedule, double slice_bound)
    : crane_(true),
      cr_(spec),
      schedule_(std::move(schedule)),
      slice_bound_(slice_bound),
      pivot_(spec.mast) {
  // Hook on at pick, the lifted travel (slewing the smaller way and
  // trolleying at once, each stopping on arrival), unhook at place, the
  // empty hook back; at rest at pick, empty.
  const Vec2 p = spec.pick - spec.mast, q = spec.place - spec.mast;
  const double ap = std::atan2(p.y(), p.x());
  double turn = std::remainder(std::atan2(q.y(), q.x()) - ap, 2.0 * kPi);
  if (std::abs(std::abs(turn) - kPi) < 1e-12) turn = kPi;  // a tie turns counter-clockwise
  const double rp = p.norm(), rq = q.norm();
  const double ta = std::abs(turn) / spec.slew_rate, tr = std::abs(rq - rp) / spec.trolley_speed;
  const double travel = std::max(ta, tr);
  const double lift = spec.dwell_pick, back = lift + travel + spec.dwell_place;
  phases_ = {{0.0, spec.dwell_pick, ap, ap, 0.0, rp, rp, 0.0, false},
             {lift, travel, ap, ap + turn, ta, rp, rq, tr, true},
             {lift + travel, spec.dwell_place, ap + turn, ap + turn, 0.0, rq, rq, 0.0, false},
             {back, travel, ap + turn, ap, ta, rq, rp, tr, false}};
  rest_angle_ = ap;
  rest_radius_ = rp;
  for (const Phase& ph : phases_) period_ += ph.duration;
  build_cycle_slices();
}

std::vector<MachinePart> Machine::parts() const {
  if (crane_) return {MachinePart::load, MachinePart::drop_zone};
  return {MachinePart::tail, MachinePart::boom};
}

double Machine::extent(MachinePart part) const {
  switch (part) {
    case MachinePart::tail:
      return std::hypot(ex_.tail_radius, 0.5 * ex_.house_width);
    case MachinePart::boom:
      return std::hypot(ex_.reach, 0.5 * ex_.boom_width);
    case MachinePart::load:
      return cr_.jib + (cr_.load_length > 0.0
                            ? std::hypot(0.5 * cr_.load_length, 0.5 * cr_.load_width)
                            : cr_.load_radius);
    case MachinePart::drop_zone:
      return cr_.jib + cr_.drop_radius;
    case MachinePart::body:
    case MachinePart::reversing_zone:
      break;  // not parts of a machine
  }
  return 0.0;
}

MachinePartShape Machine::part_shape(MachinePart part) const {
  switch (part) {
    case MachinePart::tail:  // from the base back to tail_radius
      return {-0.5 * ex_.tail_radius, 0.5 * ex_.tail_radius, 0.5 * ex_.house_width, 0.0, false};
    case MachinePart::boom:  // from the base out to reach
      return {0.5 * ex_.reach, 0.5 * ex_.reach, 0.5 * ex_.boom_width, 0.0, false};
    case MachinePart::load:
      if (cr_.load_length > 0.0)
        return {0.0, 0.5 * cr_.load_length, 0.5 * cr_.load_width, 0.0,
                true};                                // a box along the jib
      return {0.0, 0.0, 0.0, cr_.load_radius, true};  // a disk
    case MachinePart::drop_zone:
      return {0.0, 0.0, 0.0, cr_.drop_radius, true};
    case MachinePart::body:
    case MachinePart::reversing_zone:
      break;  // not parts of a machine
  }
  return {};
}

std::optional<PartPose> Machine::part_at(MachinePart part, double angle, double radius) const {
  if (part == MachinePart::body || part == MachinePart::reversing_zone)
    return std::nullopt;  // not parts of a machine
  const MachinePartShape s = part_shape(part);
  const Vec2 h = unit(angle);
  PartPose out;
  out.heading = h;
  out.centre = pivot_ + h * (s.offset + (s.on_hook ? radius : 0.0));
  out.ha = s.ha;
  out.hb = s.hb;
  out.radius = s.radius;
  return out;
}

std::optional<Machine::Where> Machine::where(double t) const {
  double start = 0.0;
  if (!schedule_.starts.empty()) {
    auto it = std::upper_bound(schedule_.starts.begin(), schedule_.starts.end(), t);
    if (it == schedule_.starts.begin()) return std::nullopt;
    start = *(it - 1);
  } else {
    if (t < schedule_.start || !(period_ > 0.0)) return std::nullopt;
    const double k = std::floor((t - schedule_.start) / period_);
    start = schedule_.start + k * period_;
    if (start > t) start -= period_;  // rounding
    if (schedule_.until && start + period_ > *schedule_.until) return std::nullopt;
  }
  double into = t - start;
  for (std::size_t i = 0; i < phases_.size(); ++i) {
    if (into < phases_[i].duration) return Where{start, i, into};
    into -= phases_[i].duration;
  }
  // Past the cycle's end (by rounding, for back-to-back cycles: the next one
  // has begun).
  if (!schedule_.starts.empty()) return std::nullopt;
  start += period_;
  if (schedule_.until && start + period_ > *schedule_.until) return std::nullopt;
  for (std::size_t i = 0; i < phases_.size(); ++i)
    if (phases_[i].duration > 0.0) return Where{start, i, std::max(0.0, t - start)};
  return std::nullopt;
}

std::optional<PartPose> Machine::pose(MachinePart part, double t) const {
  const auto w = where(t);
  if (!w) {
    if (crane_) return std::nullopt;  // the hook is empty between cycles
    return part_at(part, rest_angle_, rest_radius_);
  }
  const Phase& p = phases_[w->phase];
  if (!p.present) return std::nullopt;
  return part_at(part, ramp(p.a0, p.a1, p.ta, w->into), ramp(p.r0, p.r1, p.tr, w->into));
}

std::vector<double> Machine::cycle_starts(double t0, double t1) const {
  std::vector<double> out;
  if (!schedule_.starts.empty()) {
    for (double s : schedule_.starts)
      if (s >= t0 && s <= t1) out.push_back(s);
    return out;
  }
  if (!(period_ > 0.0)) return out;
  double k = std::max(0.0, std::ceil((t0 - schedule_.start) / period_));
  for (;; k += 1.0) {
    const double s = schedule_.start + k * period_;
    if (s > t1 || (schedule_.until && s + period_ > *schedule_.until)) break;
    out.push_back(s);
  }
  return out;
}

void Machine::rest_slice(MachinePart part, double a, double b, std::vector<PartSlice>& out) const {
  if (crane_ || !(a < b)) return;
  const auto pose = part_at(part, rest_angle_, rest_radius_);
  if (!out.empty() && out.back().grow == 0.0 && out.back().velocity.isZero() &&
      out.back().t1 == a && out.back().pose.centre == pose->centre &&
      out.back().pose.heading == pose->heading) {
    out.back().t1 = b;  // standing on: one slice
    return;
  }
  out.push_back({a, b, *pose, Vec2::Zero(), 0.0});
}

double Machine::part_offset(MachinePart part, double radius) const {
  const MachinePartShape s = part_shape(part);
  return std::abs(s.offset) + (s.on_hook ? radius : 0.0);
}

double Machine::part_half_diagonal(MachinePart part) const {
  const MachinePartShape s = part_shape(part);
  return std::hypot(s.ha, s.hb);
}

std::vector<Machine::Stretch> Machine::stretches(MachinePart part, const Phase& p) const {
  // The angle and the radius each move linearly until they arrive: a stretch
  // ends where either arrives, so that on each the part's centre is a smooth
  // curve c(t) = pivot + r(t) (cos a(t), sin a(t)) with r and a linear.
  const double lo = std::min(p.ta, p.tr), hi = std::max(p.ta, p.tr);
  const double cuts[4] = {0.0, std::clamp(lo, 0.0, p.duration), std::clamp(hi, 0.0, p.duration),
                          p.duration};
  std::vector<Stretch> out;
  for (int i = 0; i < 3; ++i) {
    const double u0 = cuts[i], u1 = cuts[i + 1];
    if (!(u1 > u0)) continue;
    const double um = 0.5 * (u0 + u1);
    const double omega = p.ta > 0.0 && um < p.ta ? std::abs(p.a1 - p.a0) / p.ta : 0.0;
    const double v = p.tr > 0.0 && um < p.tr ? std::abs(p.r1 - p.r0) / p.tr : 0.0;
    const double rmax = std::max(part_offset(part, ramp(p.r0, p.r1, p.tr, u0)),
                                 part_offset(part, ramp(p.r0, p.r1, p.tr, u1)));
    // |c''| = omega sqrt(4 v^2 + r^2 omega^2) (r'' = a'' = 0): the chord's
    // interpolation error is at most dt^2 / 8 of it. The part turns about its
    // centre by at most omega dt / 2 from the middle heading: a point at its
    // half-diagonal moves by at most that times omega dt / 2.
    const double accel = omega * std::sqrt(4.0 * v * v + rmax * rmax * omega * omega);
    const double turn = omega * part_half_diagonal(part);
    out.push_back({u0, u1, accel, turn, omega > 0.0 || v > 0.0});
  }
  return out;
}

void Machine::build_cycle_slices() {
  // The slices of one cycle, per part and phase, in times into the phase:
  // every cycle repeats them, so a trip's window only shifts and clips them.
  auto centre = [&](MachinePart part, const Phase& p, double u) {
    return part_at(part, ramp(p.a0, p.a1, p.ta, u), ramp(p.r0, p.r1, p.tr, u))->centre;
  };
  cycle_.assign(phases_.size() * kParts, {});
  for (MachinePart part : parts()) {
    for (std::size_t i = 0; i < phases_.size(); ++i) {
      const Phase& p = phases_[i];
      std::vector<CycleSlice>& out = cycle_[i * kParts + static_cast<std::size_t>(part)];
      if (!p.present) continue;
      for (const Stretch& st : stretches(part, p)) {
        if (!st.moving) {
          const auto pose =
              part_at(part, ramp(p.a0, p.a1, p.ta, st.u0), ramp(p.r0, p.r1, p.tr, st.u0));
          out.push_back({st.u0, st.u1, *pose, Vec2::Zero(), 0.0});
          continue;
        }
        const auto [n, grow] = slice_count(st);
        const double dt = (st.u1 - st.u0) / n;
        for (double k = 0.0; k < n; k += 1.0) {
          // Slices aligned on the stretch (the same whatever the window).
          const double ua = st.u0 + k * dt, ub = k + 1.0 >= n ? st.u1 : st.u0 + (k + 1.0) * dt;
          // The stand-in: the part at its middle heading, its centre on the
          // chord between the true centres at the slice's ends.
          const double um = 0.5 * (ua + ub);
          auto pose = *part_at(part, ramp(p.a0, p.a1, p.ta, um), ramp(p.r0, p.r1, p.tr, um));
          const Vec2 ca = centre(part, p, ua), cb = centre(part, p, ub);
          pose.centre = ca;
          out.push_back({ua, ub, pose, (cb - ca) / (ub - ua), grow});
        }
      }
    }
  }
}

std::vector<PartSlice> Machine::slices(MachinePart part, double t0, double t1) const {
  std::vector<PartSlice> out;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double t = t0;
  while (t < t1) {
    const auto w = where(t);
    if (!w) {
      // At rest until the next cycle starts.
      double next = kInf;
      if (!schedule_.starts.empty()) {
        auto it = std::upper_bound(schedule_.starts.begin(), schedule_.starts.end(), t);
        if (it != schedule_.starts.end()) next = *it;
      } else if (t < schedule_.start) {
        next = schedule_.start;
      }
      const double b = std::min(next, t1);
      rest_slice(part, t, b, out);
      if (!(b > t)) break;
      t = b;
      continue;
    }
    const Phase& p = phases_[w->phase];
    const double ps = t - w->into, pe = ps + p.duration;
    double b = std::min(pe, t1);
    if (!(b > t)) b = std::nextafter(t, kInf);
    const std::vector<CycleSlice>& cs = cycle_[w->phase * kParts + static_cast<std::size_t>(part)];
    // The first slice that can end after t (one before, for rounding).
    std::size_t i = static_cast<std::size_t>(
        std::partition_point(cs.begin(), cs.end(),
                             [&](const CycleSlice& c) { return ps + c.ub <= t; }) -
        cs.begin());
    for (i = i > 0 ? i - 1 : 0; i < cs.size(); ++i) {
      const CycleSlice& c = cs[i];
      const double sa = ps + c.ua, sb = c.ub >= p.duration ? pe : ps + c.ub;
      if (sb <= t) continue;
      if (sa >= b) break;
      const double from = std::max(sa, t);
      PartPose pose = c.pose;
      if (!c.velocity.isZero()) pose.centre += c.velocity * (from - sa);
      out.push_back({from, std::min(sb, b), pose, c.velocity, c.grow});
    }
    t = b;
  }
  return out;
}

std::pair<double, double> Machine::slice_count(const Stretch& st) const {
  // grow(dt) = accel dt^2 / 8 + turn dt / 2 <= slice_bound: the largest dt
  // solves the quadratic; n equal slices of the stretch.
  const double d = st.u1 - st.u0;
  auto grow = [&](double dt) { return st.accel * dt * dt / 8.0 + st.turn * dt / 2.0; };
  if (!(grow(d) > slice_bound_)) return {1.0, grow(d)};
  const double dt_max =
      st.accel > 0.0
          ? (-st.turn / 2.0 + std::sqrt(st.turn * st.turn / 4.0 + st.accel * slice_bound_ / 2.0)) /
                (st.accel / 4.0)
          : 2.0 * slice_bound_ / st.turn;
  double n = std::max(1.0, std::ceil(d / dt_max));
  while (grow(d / n) > slice_bound_) n += 1.0;  // rounding
  return {n, grow(d / n)};
}

std::vector<MachineMotionKnot> Machine::cycle_knots() const {
  // Each phase's start at its exact end values, an arrival of the angle or
  // the radius inside a phase where the motion bends; the cycle ends at rest.
  std::vector<MachineMotionKnot> out;
  for (const Phase& p : phases_) {
    out.push_back({p.start, p.a0, p.r0, p.present});
    const double first = std::min(p.ta, p.tr);
    if (first > 0.0 && first < p.duration)
      out.push_back({p.start + first, ramp(p.a0, p.a1, p.ta, first), ramp(p.r0, p.r1, p.tr, first),
                     p.present});
  }
  const Phase& last = phases_.back();
  out.push_back({last.start + last.duration, last.a1, last.r1, !crane_});
  return out;
}

std::vector<MachineMotionKnot> Machine::motion_knots(double t0, double t1) const {
  using Knots = std::vector<MachineMotionKnot>;
  const MachineMotionKnot rest{0.0, rest_angle_, rest_radius_, !crane_};
  Knots seq;  // the cycles' knots near the window, in time order (equal times allowed)
  const Knots cycle = cycle_knots();
  for (double s : cycle_starts(t0 - period_, t1))
    for (const MachineMotionKnot& k : cycle) seq.push_back({s + k.t, k.angle, k.radius, k.loaded});
  // The state at t: interpolated between knots, the rest state outside.
  const auto state_at = [&](double t) -> MachineMotionKnot {
    if (seq.empty() || t < seq.front().t || t >= seq.back().t)
      return {t, rest.angle, rest.radius, rest.loaded};
    const auto it = std::upper_bound(seq.begin(), seq.end(), t,
                                     [](double v, const MachineMotionKnot& k) { return v < k.t; });
    const MachineMotionKnot& a = *(it - 1);
    const MachineMotionKnot& b = *it;
    const double f = b.t > a.t ? (t - a.t) / (b.t - a.t) : 1.0;
    return {t, a.angle + f * (b.angle - a.angle), a.radius + f * (b.radius - a.radius), a.loaded};
  };
  Knots out;
  // Knots a rounding error apart are one (keep the first time, the later state).
  const auto push = [&](const MachineMotionKnot& k) {
    if (!out.empty() && k.t <= out.back().t + 1e-9 * std::max(1.0, std::abs(k.t))) {
      out.back() = {out.back().t, k.angle, k.radius, k.loaded};
      return;
    }
    out.push_back(k);
  };
  out.push_back(state_at(t0));
  for (const MachineMotionKnot& k : seq)
    if (k.t > t0 && k.t < t1) push(state_at(k.t));
  if (out.size() > 1 && t1 <= out.back().t + 1e-9 * std::max(1.0, std::abs(t1))) out.pop_back();
  out.push_back(state_at(t1));
  return out;
}

std::vector<MovingBody> machine_bodies(const std::string& id,
                                       const std::shared_ptr<const Machine>& machine, double t0,
                                       double t1) {
  std::vector<MovingBody> out;
  for (MachinePart part : machine->parts()) {
    MovingBody b;
    b.id = id;
    b.trajectory.knots = {{t0, machine->pivot()}, {t1, machine->pivot()}};
    b.machine = machine;
    b.part = part;
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace sitesim::planning
