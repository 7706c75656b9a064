#include "equipment_breakdowns.h"

#include "sitesim/activities/bodies.h"
#include "sitesim/activities/distribution_sample.h"
#include "sitesim/planning/moving_body.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sitesim::activities::detail {
namespace {

using planning::Knot;

// `reverse`: the motion leaving the knot is driven backwards (the last word
// for a knot added twice: it is what follows).
void add_knot(std::vector<Knot>& out, double t, const planning::Vec2& p, bool reverse = false) {
  if (!out.empty() && out.back().t == t && out.back().p == p) {
    out.back().reverse = reverse;
    return;
  }
  out.push_back({t, p, reverse});
}

}  // namespace

FailingMotion failing_motion(const Equipment& e, engine::RandomStream& failures, double horizon,
                             const std::vector<planning::SpeedZone>& zones) {
  const Breakdowns& b = *e.breakdowns;
  planning::RouteMotion m = route_motion(e);
  m.zones = zones;
  m.until.reset();  // cut below, on the clock the repairs have shifted
  const std::vector<Knot> scripted = planning::route_trajectory(m, horizon).knots;
  const double end = std::min(e.until.value_or(horizon), horizon);
  // Operating time runs from `start` to the end of the last leg driven.
  double op_end = e.start;
  for (std::size_t i = 1; i < scripted.size(); ++i)
    if (scripted[i].p != scripted[i - 1].p) op_end = scripted[i].t;

  FailingMotion out;
  std::vector<Knot>& knots = out.trajectory.knots;
  double shift = 0.0;  // repairs so far
  // Failure instants on the scripted clock: start + the sum of `every` draws.
  double fail = e.start + sample(failures, b.every);
  for (std::size_t i = 0; i < scripted.size(); ++i) {
    // Failures falling in the piece that ends at knot i (or at it).
    while (i > 0 && fail <= scripted[i].t && fail < op_end && fail + shift < end) {
      const Knot& a = scripted[i - 1];
      const Knot& c = scripted[i];
      const double span = c.t - a.t;
      const planning::Vec2 at =
          span > 0.0 ? planning::Vec2(a.p + (c.p - a.p) * ((fail - a.t) / span)) : c.p;
      const double repair = sample(failures, b.repair);
      add_knot(knots, fail + shift, at);
      ++out.breakdowns;
      out.repair_time += std::min(repair, end - (fail + shift));
      shift += repair;
      add_knot(knots, fail + shift, at, a.reverse);  // then on along the leg, as it was driven
      fail += sample(failures, b.every);
    }
    add_knot(knots, scripted[i].t + (scripted[i].t >= e.start ? shift : 0.0), scripted[i].p,
             scripted[i].reverse);
  }
  // Cut at the end of the motion, with an interpolated knot there.
  auto past = std::find_if(knots.begin(), knots.end(), [&](const Knot& k) { return k.t > end; });
  if (past != knots.end() && past != knots.begin()) {
    const Knot& a = *(past - 1);
    const double span = past->t - a.t;
    const planning::Vec2 at =
        span > 0.0 ? planning::Vec2(a.p + (past->p - a.p) * ((end - a.t) / span)) : a.p;
    knots.erase(past, knots.end());
    add_knot(knots, end, at);
  } else if (past != knots.end()) {
    knots.erase(past + 1, knots.end());
  }
  return out;
}

}  // namespace sitesim::activities::detail
