#include "sitesim/planning/trajectory_window.h"

#include <algorithm>

namespace sitesim::planning {

Trajectory window(const Trajectory& tr, double t0, double t1) {
  const auto& k = tr.knots;
  auto lo =
      std::lower_bound(k.begin(), k.end(), t0, [](const Knot& x, double t) { return x.t < t; });
  auto hi =
      std::upper_bound(k.begin(), k.end(), t1, [](double t, const Knot& x) { return t < x.t; });
  if (lo != k.begin()) --lo;
  if (hi != k.end()) ++hi;
  Trajectory out;
  if (lo < hi) out.knots.assign(lo, hi);
  return out;
}

MovingBody window(const MovingBody& body, double t0, double t1) {
  MovingBody out{body.id, body.radius, window(body.trajectory, t0, t1), body.box};
  out.slack = body.slack;
  out.turns_in_place = body.turns_in_place;
  out.reversing_zone = body.reversing_zone;
  out.machine = body.machine;  // a part stays its machine's (its slices come from it)
  out.part = body.part;
  if (body.box) out.initial_heading = body_heading(body, t0);
  return out;
}

}  // namespace sitesim::planning
