// The roadmap search of a from/to trip (planning.search: roadmap): the
// earliest safe arrival over every route of the epoch's roadmap, in the short
// window and then the long one; the route found is planned once more by the
// exact planner along it (same arrival, and its independent final check);
// without a safe plan the least-exposure plan of the shortest route is
// executed.
#include "trip_candidate.h"

#include "sitesim/planning/roadmap_search.h"

namespace sitesim::activities::detail {
namespace {

planning::PlanOptions exact_options(const Scenario& sc, double horizon, bool least_exposure) {
  planning::PlanOptions o{planning::PlanMode::exact, sc.planning.safety_buffer, horizon};
  o.least_exposure = least_exposure;
  return o;
}

// The earliest safe arrival on the shortest route in the window of `bodies`.
std::optional<double> shortest_arrival(const Candidate& chosen, const planning::RoadmapRoute& shortest,
                                       const Scenario& sc, const Worker& worker, double depart, double horizon,
                                       const std::vector<planning::MovingBody>& bodies) {
  const bool safe = chosen.plan.status == planning::PlanStatus::safe;
  if (chosen.path.points() == shortest.points) return safe ? std::optional(chosen.plan.arrive) : std::nullopt;
  const auto plan = planning::plan_velocity(planning::WorkerPath(shortest.points), bodies, worker.radius, worker.speed,
                                            depart, exact_options(sc, horizon, false));
  if (plan.status != planning::PlanStatus::safe) return std::nullopt;
  return plan.arrive;
}

}  // namespace

void plan_roadmap_trip(PlannedTrip& out, const Scenario& sc, const TripRequest& req, const planning::Roadmap& roadmap,
                       const BodyTimeline& timeline) {
  const Worker& worker = sc.workers[req.worker];
  TripRecord& r = out.record;
  planning::RoadmapSearch search(roadmap, {*req.trip->from, *req.trip->to, worker.radius + sc.planning.margin});
  if (search.status() != planning::PathStatus::found) {
    r.status = TripStatus::unreachable;
    r.reason = planning::to_string(search.status());
    return;
  }
  const planning::RoadmapRoute& shortest = search.shortest();
  const double naive_duration = shortest.length / worker.speed;
  const double windows[] = {short_window(naive_duration), long_window(naive_duration)};
  Candidate c;
  std::vector<planning::MovingBody> bodies;
  double t1 = req.depart;
  for (double window : windows) {
    t1 = req.depart + window;
    bodies = timeline.window(req.depart, t1);
    const auto route = search.earliest(bodies, {worker.radius, worker.speed, sc.planning.safety_buffer, req.depart, t1});
    if (!route) continue;
    c.path = planning::WorkerPath(route->points);
    c.min_clearance = route->min_clearance;
    c.plan = planning::plan_velocity(c.path, bodies, worker.radius, worker.speed, req.depart,
                                     exact_options(sc, t1, false));
    if (c.plan.status == planning::PlanStatus::safe) break;
  }
  if (c.plan.status != planning::PlanStatus::safe) {
    c.path = planning::WorkerPath(shortest.points);
    c.min_clearance = shortest.min_clearance;
    c.plan = planning::plan_velocity(c.path, bodies, worker.radius, worker.speed, req.depart,
                                     exact_options(sc, t1, true));
  }
  evaluate_candidate(c, worker, req.depart, sc.planning.safety_buffer, bodies);
  r.shortest_length = shortest.length;
  r.shortest_arrive = shortest_arrival(c, shortest, sc, worker, req.depart, t1, bodies);
  r.alternatives = 1;
  record_candidate(out, c, sc, worker, bodies);
}

}  // namespace sitesim::activities::detail
