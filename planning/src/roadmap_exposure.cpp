// The least-exposure plan over the roadmap (docs/spacetime.md, "Least
// exposure over the roadmap"): when no route has a safe plan, every loopless
// route arriving by the horizon (up to a count) gets the least-exposure plan
// of its own (least_exposure_plan, the single-path fallback), and the route
// whose plan spends the least time in conflict is executed. Exposure is not
// additive in a way a label-setting search could use (one body's regions
// merge across arcs, and the per-path fallback is a heuristic over whole
// paths), so routes are enumerated rather than searched.
#include "sitesim/planning/roadmap_search.h"

#include "sitesim/planning/safety.h"
#include "sitesim/planning/velocity_plan.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <tuple>

namespace sitesim::planning {
namespace {

// A disk body standing still over [t0, t1] (its centre), else nothing.
std::optional<Vec2> standing(const MovingBody& b, double t0, double t1) {
  if (b.box || b.machine) return std::nullopt;
  const Vec2 p = b.trajectory.position(t0);
  if (b.trajectory.position(t1) != p) return std::nullopt;
  for (const Knot& k : b.trajectory.knots)
    if (k.t > t0 && k.t < t1 && k.p != p) return std::nullopt;
  return p;
}

// The length of the end of `pts` (from its last point backwards) inside the
// open disk (c, r): 0 unless the last point is inside.
double end_inside(const std::vector<Vec2>& pts, const Vec2& c, double r) {
  double len = 0.0;
  for (std::size_t i = pts.size(); i-- > 1;) {
    const Vec2 &a = pts[i - 1], &b = pts[i];
    if ((b - c).norm() >= r) break;
    if ((a - c).norm() < r) {
      len += (b - a).norm();
      continue;
    }
    // a outside, b inside: the crossing is the lower root of |a + t d - c| = r.
    const Vec2 d = b - a, e = a - c;
    const double dd = d.squaredNorm(), ed = e.dot(d),
                 disc = ed * ed - dd * (e.squaredNorm() - r * r);
    const double t = (-ed - std::sqrt(std::max(disc, 0.0))) / dd;
    len += (1.0 - std::clamp(t, 0.0, 1.0)) * std::sqrt(dd);
    break;
  }
  return len;
}

// A lower bound of the exposure of every plan along `pts` from `depart` that
// ends by `until`: a body standing still all that time whose disk holds the
// goal (the start) is in conflict at least while the worker walks, at full
// speed, the route's last (first) stretch inside its disk. Shrunk by a
// relative 1e-6 so that rounding never makes it exceed the evaluator's
// exposure (which counts separations below R (1 - 1e-9)).
double exposure_floor(const std::vector<Vec2>& pts, const std::vector<MovingBody>& bodies,
                      const RoadmapTrip& trip, double until) {
  if (pts.size() < 2) return 0.0;
  const std::vector<Vec2> back(pts.rbegin(), pts.rend());
  double total = 0.0;
  for (const MovingBody& b : bodies) {
    const auto c = standing(b, trip.depart, until);
    if (!c) continue;
    const double r = (trip.worker_radius + b.radius + trip.safety_buffer) * (1.0 - 1e-6);
    total += std::max(end_inside(pts, *c, r), end_inside(back, *c, r)) / trip.worker_speed;
  }
  return total * (1.0 - 1e-6);
}

}  // namespace

ExposureRoute least_exposure_route(RoadmapSearch& search, const std::vector<MovingBody>& bodies,
                                   const RoadmapTrip& trip, std::size_t max_routes) {
  ExposureRoute best;
  best.exposure = std::numeric_limits<double>::infinity();
  if (search.status() != PathStatus::found || max_routes == 0) return best;
  std::vector<RoadmapRoute> routes = search.routes(max_routes);
  best.complete = routes.size() < max_routes;  // Yen ran out of routes
  PlanOptions o;
  o.safety_buffer = trip.safety_buffer;
  o.horizon = trip.horizon;
  const double v = trip.worker_speed;
  auto exposure_of = [&](const RoadmapRoute& r) {
    const WorkerPath path(r.points);
    if (path.empty()) return 0.0;
    return evaluate_conflicts(plan_trajectory(path, r.plan), trip.worker_radius, bodies,
                              trip.safety_buffer)
        .exposure;
  };
  // The best route's exposure is measured only once another route is
  // compared with it (a single candidate needs none: the caller evaluates
  // the executed plan anyway).
  bool measured = false;
  auto best_exposure = [&] {
    if (!measured) best.exposure = exposure_of(best.route), measured = true;
    return best.exposure;
  };
  for (std::size_t i = 0; i < routes.size(); ++i) {
    RoadmapRoute& r = routes[i];
    // Every route but the shortest must be walkable by the horizon (Yen gives
    // them by roadmap length, thinning aside: a later one is skipped, not an
    // end of the list).
    if (i > 0 && trip.depart + r.length / v > trip.horizon) continue;
    // A route that cannot do better than the best so far is not planned:
    // its exposure floor is above the best, or it ties at best and cannot
    // arrive earlier (it walks at least its length).
    if (i > 0) {
      const double floor = exposure_floor(r.points, bodies, trip,
                                          std::max(trip.horizon, trip.depart + r.length / v));
      const double tie = 1e-9 * (1.0 + best_exposure());
      if (floor > best.exposure + tie ||
          (floor >= best.exposure - tie && trip.depart + r.length / v >= best.route.plan.arrive)) {
        ++best.pruned;
        continue;
      }
    }
    ++best.routes;
    r.plan =
        least_exposure_plan(WorkerPath(r.points), bodies, trip.worker_radius, v, trip.depart, o);
    r.arrive = r.plan.arrive;
    r.waits = static_cast<int>(
        std::count_if(r.plan.segments.begin(), r.plan.segments.end(),
                      [](const PlanSegment& g) { return g.action == PlanAction::stop; }));
    if (i == 0) {
      best.route = std::move(r);
      continue;
    }
    const double exposure = exposure_of(r);
    // Exposures within 1e-9 s (relative) are ties: the same conflict summed
    // along other segments differs in the last bits.
    const double tie = 1e-9 * (1.0 + std::min(exposure, best.exposure));
    const bool lower = exposure < best.exposure - tie;
    const bool tied = std::abs(exposure - best.exposure) <= tie &&
                      std::tie(r.arrive, r.length) < std::tie(best.route.arrive, best.route.length);
    if (lower || tied) {
      best.route = std::move(r);
      best.exposure = exposure;
    }
  }
  if (!measured) best.exposure = std::numeric_limits<double>::quiet_NaN();
  return best;
}

}  // namespace sitesim::planning
