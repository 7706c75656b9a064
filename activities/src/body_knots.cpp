#include "body_knots.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace sitesim::activities::detail {
namespace {

using planning::Knot;

std::vector<BodyKnot> with_headings(const std::vector<Knot>& knots) {
  const std::vector<double> h = knot_headings(knots);
  std::vector<BodyKnot> out;
  out.reserve(knots.size());
  for (std::size_t i = 0; i < knots.size(); ++i)
    out.push_back({knots[i].t, knots[i].p, h[i], true});
  return out;
}

// A fleet unit's knots: those at the off-site point are listed off the site,
// at the gate it left from (and comes back to), so that neither the position
// nor the heading shows the jumps the planner sees.
std::vector<BodyKnot> unit_knots(std::vector<Knot> knots,
                                 const std::optional<planning::Vec2>& away) {
  if (!away) return with_headings(knots);
  std::vector<bool> off(knots.size(), false);
  for (std::size_t i = 0; i < knots.size(); ++i) {
    if (knots[i].p != *away) continue;
    off[i] = true;
    if (i > 0) knots[i].p = knots[i - 1].p;  // a unit starts on the site: knot 0 is never away
  }
  std::vector<BodyKnot> out = with_headings(knots);
  for (std::size_t i = 0; i < out.size(); ++i) out[i].on_site = !off[i];
  return out;
}

// A window's knots with the headings of the true motion around them: the
// window is generated again with a period (+1 s) either side, so the travel
// before its first knot and after its last is known.
std::vector<BodyKnot> window_knots(const planning::RouteTimeline& route, double t0, double t1) {
  const std::vector<Knot> listed = route.window(t0, t1).knots;
  if (listed.empty()) return {};
  const double pad = route.period() + 1.0;
  const std::vector<Knot> wide = route.window(t0 - pad, t1 + pad).knots;
  const std::vector<BodyKnot> all = with_headings(wide);
  auto first = std::find_if(all.begin(), all.end(), [&](const BodyKnot& k) {
    return k.t == listed.front().t && k.p == listed.front().p;
  });
  if (first == all.end() || static_cast<std::size_t>(all.end() - first) < listed.size())
    return with_headings(listed);  // cannot happen: the wider window holds this one
  return std::vector<BodyKnot>(first, first + static_cast<std::ptrdiff_t>(listed.size()));
}

}  // namespace

std::vector<double> knot_headings(const std::vector<Knot>& knots) {
  std::vector<std::optional<double>> leaving(knots.size());
  for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
    planning::Vec2 d = knots[i + 1].p - knots[i].p;
    // Driven backwards it faces away from its motion (0 - d: no -0 to print as a heading of -0).
    if (knots[i].reverse) d = planning::Vec2(planning::Vec2::Zero() - d);
    if (d.x() != 0.0 || d.y() != 0.0)
      leaving[i] = std::atan2(d.y(), d.x()) * 180.0 / std::numbers::pi;
  }
  double kept = 0.0;  // before any travel: the first travel's heading
  for (const auto& l : leaving)
    if (l) {
      kept = *l;
      break;
    }
  std::vector<double> out(knots.size());
  for (std::size_t i = 0; i < knots.size(); ++i) {
    if (leaving[i]) kept = *leaving[i];
    out[i] = kept == -180.0 ? 180.0 : kept;  // one value for due -x
  }
  return out;
}

std::vector<BodyKnots> body_knots(const BodyTimeline& bodies,
                                  const std::vector<std::pair<double, double>>& windows) {
  std::vector<BodyKnots> out;
  for (std::size_t i = 0; i < bodies.entries().size(); ++i) {
    const auto& e = bodies.entries()[i];
    if (e.body.machine) continue;  // machines are not listed (docs/scenario-format.md, section 5.2)
    if (!bodies.owner(i).empty())
      continue;  // standing workers are not equipment: stations.csv lists them
    BodyKnots b{e.body.id, {}};
    if (!e.route) {
      b.knots = unit_knots(e.body.trajectory.knots, bodies.offsite_point());
    } else {
      for (const auto& [t0, t1] : windows) {
        for (const BodyKnot& k : window_knots(*e.route, t0, t1)) {
          if (!b.knots.empty() &&
              (k.t < b.knots.back().t || (k.t == b.knots.back().t && k.p == b.knots.back().p)))
            continue;  // the same knot of the one motion, already listed
          b.knots.push_back(k);
        }
      }
    }
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace sitesim::activities::detail
