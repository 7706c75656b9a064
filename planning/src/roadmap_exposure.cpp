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
#include <tuple>

namespace sitesim::planning {

ExposureRoute least_exposure_route(RoadmapSearch& search, const std::vector<MovingBody>& bodies,
                                   const RoadmapTrip& trip, std::size_t max_routes) {
  ExposureRoute best;
  best.exposure = std::numeric_limits<double>::infinity();
  if (search.status() != PathStatus::found || max_routes == 0) return best;
  // One more than asked for: whether a route beyond the count arrives by the
  // horizon tells `complete`.
  std::vector<RoadmapRoute> routes = search.routes(max_routes + 1);
  PlanOptions o;
  o.safety_buffer = trip.safety_buffer;
  o.horizon = trip.horizon;
  const double v = trip.worker_speed;
  best.complete = true;
  for (std::size_t i = 0; i < routes.size(); ++i) {
    RoadmapRoute& r = routes[i];
    // Every route but the shortest must be walkable by the horizon (Yen gives
    // them by roadmap length, thinning aside: a later one is skipped, not an
    // end of the list).
    if (i > 0 && trip.depart + r.length / v > trip.horizon) continue;
    if (best.routes == max_routes) {
      best.complete = false;
      break;
    }
    ++best.routes;
    const WorkerPath path(r.points);
    VelocityPlan plan = least_exposure_plan(path, bodies, trip.worker_radius, v, trip.depart, o);
    const double exposure = path.empty() ? 0.0
                                         : evaluate_conflicts(plan_trajectory(path, plan), trip.worker_radius, bodies,
                                                              trip.safety_buffer)
                                               .exposure;
    // Exposures within 1e-9 s (relative) are ties: the same conflict summed
    // along other segments differs in the last bits.
    const double tie = 1e-9 * (1.0 + std::min(exposure, best.exposure));
    const bool lower = exposure < best.exposure - tie;
    const bool tied = std::abs(exposure - best.exposure) <= tie &&
                      std::tie(plan.arrive, r.length) < std::tie(best.route.plan.arrive, best.route.length);
    if (best.routes == 1 || lower || tied) {
      r.arrive = plan.arrive;
      r.waits = static_cast<int>(std::count_if(plan.segments.begin(), plan.segments.end(),
                                               [](const PlanSegment& g) { return g.action == PlanAction::stop; }));
      r.plan = std::move(plan);
      best.route = std::move(r);
      best.exposure = exposure;
    }
  }
  return best;
}

}  // namespace sitesim::planning
