#include "calendar_motion.h"

#include "sitesim/activities/bodies.h"
#include "sitesim/planning/moving_body.h"

#include <algorithm>

namespace sitesim::activities::detail {
namespace {

// `reverse`: the motion leaving the knot is driven backwards (the last word
// for a knot added twice: it is what follows).
void add_knot(std::vector<planning::Knot>& out, double t, const planning::Vec2& p,
              bool reverse = false) {
  if (!out.empty() && out.back().t == t && out.back().p == p) {
    out.back().reverse = reverse;
    return;
  }
  out.push_back({t, p, reverse});
}

}  // namespace

double working_leg(const WorkingCalendar& cal, double t0, const planning::Vec2& from,
                   const planning::Vec2& to, double work, std::vector<planning::Knot>& knots,
                   bool reverse) {
  double now = t0, done = 0.0;
  planning::Vec2 at = from;
  add_knot(knots, now, at, reverse);
  while (done < work) {
    const double open = cal.next_working(now);
    if (open > now) {
      add_knot(knots, open, at, reverse);  // stands through the gap
      now = open;
    }
    const double piece = std::min(work - done, cal.span_end(now) - now);
    now += piece;
    done += piece;
    at = done >= work ? to : planning::Vec2(from + (to - from) * (done / work));
    add_knot(knots, now, at, reverse && done < work);
  }
  add_knot(knots, now, to);
  return now;
}

planning::Trajectory on_working_clock(const WorkingCalendar& cal, double start,
                                      const planning::Trajectory& scripted) {
  planning::Trajectory out;
  const auto& k = scripted.knots;
  double clock = start;  // the elapsed instant of the working-clock time `start`
  for (std::size_t i = 0; i < k.size(); ++i) {
    if (k[i].t <= start || i == 0) {
      add_knot(out.knots, k[i].t, k[i].p, k[i].reverse);
      continue;
    }
    const double from_t = std::max(k[i - 1].t, start);
    const planning::Vec2 from_p =
        k[i - 1].t >= start || k[i].t == k[i - 1].t
            ? k[i - 1].p
            : planning::Vec2(k[i - 1].p + (k[i].p - k[i - 1].p) *
                                              ((start - k[i - 1].t) / (k[i].t - k[i - 1].t)));
    if (out.knots.empty() || out.knots.back().t < clock) add_knot(out.knots, clock, from_p);
    clock = working_leg(cal, clock, from_p, k[i].p, k[i].t - from_t, out.knots, k[i - 1].reverse);
  }
  return out;
}

double working_clock(const WorkingCalendar& cal, double start, double t) {
  return t <= start ? t : start + cal.working_between(start, t);
}

void cut_after(planning::Trajectory& tr, double end) {
  auto& knots = tr.knots;
  auto past =
      std::find_if(knots.begin(), knots.end(), [&](const planning::Knot& k) { return k.t > end; });
  if (past == knots.end()) return;
  if (past == knots.begin()) {
    knots.erase(past + 1, knots.end());
    return;
  }
  const planning::Knot& a = *(past - 1);
  const double span = past->t - a.t;
  const planning::Vec2 at =
      span > 0.0 ? planning::Vec2(a.p + (past->p - a.p) * ((end - a.t) / span)) : a.p;
  knots.erase(past, knots.end());
  add_knot(knots, end, at);
}

FailingMotion calendar_equipment(const WorkingCalendar& cal, const Equipment& e, double horizon,
                                 engine::RandomStream* failures) {
  const double end = std::min(e.until.value_or(horizon), horizon);
  Equipment on_clock = e;  // the same body with its end on the working clock
  if (e.until) on_clock.until = working_clock(cal, e.start, *e.until);
  const double horizon_w = working_clock(cal, e.start, horizon);
  FailingMotion out;
  if (failures) {
    out = failing_motion(on_clock, *failures, horizon_w);
  } else {
    out.trajectory = planning::route_trajectory(route_motion(on_clock), horizon_w);
  }
  out.trajectory = on_working_clock(cal, e.start, out.trajectory);
  cut_after(out.trajectory, end);
  return out;
}

}  // namespace sitesim::activities::detail
