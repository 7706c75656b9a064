// Machines as pictures draw them (machine_motion.h): shapes and motion
// knots by the kinematics of docs/spacetime.md, "Articulated machines".
#include "sitesim/planning/machine_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sitesim::planning {
namespace {

constexpr double kPi = 3.14159265358979323846;

using Knots = std::vector<MachineMotionKnot>;

/// The state at t on `seq` (one or more cycles' knots, in time order; equal
/// times allowed): interpolated between knots, the rest state outside.
MachineMotionKnot state_at(const Knots& seq, const MachineMotionKnot& rest, double t) {
  if (seq.empty() || t < seq.front().t || t >= seq.back().t)
    return {t, rest.angle, rest.radius, rest.loaded};
  const auto it = std::upper_bound(seq.begin(), seq.end(), t,
                                   [](double v, const MachineMotionKnot& k) { return v < k.t; });
  const MachineMotionKnot& a = *(it - 1);
  const MachineMotionKnot& b = *it;
  const double f = b.t > a.t ? (t - a.t) / (b.t - a.t) : 1.0;
  return {t, a.angle + f * (b.angle - a.angle), a.radius + f * (b.radius - a.radius), a.loaded};
}

/// The knots over [t0, t1] of cycles of `cycle` (offsets from a cycle's
/// start) started at machine.cycle_starts, at `rest` between them.
Knots windowed(const Machine& machine, const Knots& cycle, const MachineMotionKnot& rest, double t0,
               double t1) {
  Knots seq;
  for (double s : machine.cycle_starts(t0 - machine.period(), t1))
    for (const MachineMotionKnot& k : cycle) seq.push_back({s + k.t, k.angle, k.radius, k.loaded});
  Knots out;
  // Knots a rounding error apart are one (keep the first time, the later state).
  const auto push = [&](const MachineMotionKnot& k) {
    if (!out.empty() && k.t <= out.back().t + 1e-9 * std::max(1.0, std::abs(k.t))) {
      out.back() = {out.back().t, k.angle, k.radius, k.loaded};
      return;
    }
    out.push_back(k);
  };
  out.push_back(state_at(seq, rest, t0));
  for (const MachineMotionKnot& k : seq)
    if (k.t > t0 && k.t < t1) push(state_at(seq, rest, k.t));
  if (out.size() > 1 && t1 <= out.back().t + 1e-9 * std::max(1.0, std::abs(t1))) out.pop_back();
  out.push_back(state_at(seq, rest, t1));
  return out;
}

}  // namespace

MachinePartShape part_shape(const ExcavatorSpec& e, MachinePart part) {
  if (part == MachinePart::boom)
    return {0.5 * e.reach, 0.5 * e.reach, 0.5 * e.boom_width, 0.0, false};
  return {-0.5 * e.tail_radius, 0.5 * e.tail_radius, 0.5 * e.house_width, 0.0, false};  // the tail
}

MachinePartShape part_shape(const CraneSpec& c, MachinePart part) {
  if (part == MachinePart::drop_zone) return {0.0, 0.0, 0.0, c.drop_radius, true};
  if (c.load_length > 0.0) return {0.0, 0.5 * c.load_length, 0.5 * c.load_width, 0.0, true};
  return {0.0, 0.0, 0.0, c.load_radius, true};  // a disk load
}

// Swing to dump, dwell, swing back, dwell; at rest at dig.
std::vector<MachineMotionKnot> motion_knots(const Machine& machine, const ExcavatorSpec& e,
                                            double t0, double t1) {
  const double swing = std::abs(e.dump - e.dig) / e.swing_rate;
  const Knots cycle{{0.0, e.dig, 0.0, true},
                    {swing, e.dump, 0.0, true},
                    {swing + e.dwell_dump, e.dump, 0.0, true},
                    {2.0 * swing + e.dwell_dump, e.dig, 0.0, true},
                    {2.0 * swing + e.dwell_dump + e.dwell_dig, e.dig, 0.0, true}};
  return windowed(machine, cycle, {0.0, e.dig, 0.0, true}, t0, t1);
}

// Hook on at pick, the lifted travel (slewing the smaller way, counter-
// clockwise on a tie, and trolleying at once, each stopping on arrival),
// unhook at place, the empty hook back; at rest at pick, empty.
std::vector<MachineMotionKnot> motion_knots(const Machine& machine, const CraneSpec& c, double t0,
                                            double t1) {
  const Vec2 p = c.pick - c.mast, q = c.place - c.mast;
  const double ap = std::atan2(p.y(), p.x());
  double turn = std::remainder(std::atan2(q.y(), q.x()) - ap, 2.0 * kPi);
  if (std::abs(std::abs(turn) - kPi) < 1e-12) turn = kPi;
  const double rp = p.norm(), rq = q.norm();
  const double ta = std::abs(turn) / c.slew_rate, tr = std::abs(rq - rp) / c.trolley_speed;
  const double travel = std::max(ta, tr), first = std::min(ta, tr);
  // At `first` into a travel one of the two has arrived, the other not yet.
  const auto mid = [&](double a0, double a1, double r0, double r1) {
    return std::pair(a0 + (a1 - a0) * (ta > 0.0 ? std::min(1.0, first / ta) : 1.0),
                     r0 + (r1 - r0) * (tr > 0.0 ? std::min(1.0, first / tr) : 1.0));
  };
  const auto [ga, gr] = mid(ap, ap + turn, rp, rq);
  const auto [ba, br] = mid(ap + turn, ap, rq, rp);
  const double lift = c.dwell_pick, back = lift + travel + c.dwell_place;
  const Knots cycle{{0.0, ap, rp, false},          {lift, ap, rp, true},
                    {lift + first, ga, gr, true},  {lift + travel, ap + turn, rq, false},
                    {back, ap + turn, rq, false},  {back + first, ba, br, false},
                    {back + travel, ap, rp, false}};
  return windowed(machine, cycle, {0.0, ap, rp, false}, t0, t1);
}

}  // namespace sitesim::planning
