// The roadmap search of a from/to trip (planning.search: roadmap): the
// earliest safe arrival over every route of the epoch's roadmap (with the
// bodies that stand still for the whole window as obstacles; a window with a
// layout change: the chained roadmaps of its layouts), in the short
// window and then the long one; the search plans the route found by the
// exact planner along it on its own body index (same arrival, and the
// independent final check);
// without a safe plan the least-exposure plan over the roadmap's routes is
// executed.
#include "trip_candidate.h"
#include "trip_layout.h"

#include "sitesim/planning/roadmap_search.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <memory>
#include <optional>
#include <tuple>

namespace sitesim::activities::detail {
namespace {

// The loopless routes of the roadmap (by length) an unavoidable trip's
// least-exposure plan is chosen among: each costs a least-exposure plan over
// the long window (docs/performance.md, "Least exposure over the roadmap").
constexpr std::size_t kExposureRoutes = 4;

planning::PlanOptions exact_options(const Scenario& sc, double horizon, bool least_exposure) {
  return {.mode = planning::PlanMode::exact,
          .safety_buffer = sc.planning.safety_buffer,
          .horizon = horizon,
          .least_exposure = least_exposure};
}

// The earliest safe arrival on the shortest route in the window of `bodies`.
std::optional<double> shortest_arrival(const Candidate& chosen,
                                       const planning::RoadmapRoute& shortest, const Scenario& sc,
                                       const Worker& worker, double depart, double horizon,
                                       const std::vector<planning::MovingBody>& bodies) {
  const bool safe = chosen.plan.status == planning::PlanStatus::safe;
  if (chosen.path.points() == shortest.points)
    return safe ? std::optional(chosen.plan.arrive) : std::nullopt;
  const auto plan =
      planning::plan_velocity(planning::WorkerPath(shortest.points), bodies, worker.radius,
                              worker.speed, depart, exact_options(sc, horizon, false));
  if (plan.status != planning::PlanStatus::safe) return std::nullopt;
  return plan.arrive;
}

// Bodies that stand still over the whole window [t0, t1] are obstacles of the
// trip's roadmap: a regular 16-gon around the disk of radius r_body + buffer
// (the roadmap keeps the worker's radius + margin from it), deduplicated. A
// body whose disk of radius R holds the start or goal stays a space-time
// obstacle only (the trip waits until it leaves, or is unavoidable).
//
// A standing box is its rectangle grown by the buffer: the 16-gon turned by
// half a step (no vertex on the box's axes) with each vertex carried out to the
// box's corner of its quadrant, which circumscribes the rounded rectangle.
planning::Polygon standing_box(const planning::MovingBody& body, double t0, double buffer) {
  constexpr int kSides = 16;
  const double pi = std::acos(-1.0), outer = buffer / std::cos(pi / kSides);
  const planning::Vec2 p = body.trajectory.position(t0), h = planning::body_heading(body, t0),
                       n(-h.y(), h.x());
  const double a = 0.5 * body.box->length, b = 0.5 * body.box->width;
  planning::Polygon poly;
  if (!(outer > 0.0)) {  // no buffer: the rectangle itself
    for (const auto& [x, y] :
         {std::pair(a, b), std::pair(-a, b), std::pair(-a, -b), std::pair(a, -b)})
      poly.push_back(p + h * x + n * y);
    return poly;
  }
  for (int i = 0; i < kSides; ++i) {
    const double ang = 2.0 * pi * (i + 0.5) / kSides, c = std::cos(ang), s = std::sin(ang);
    poly.push_back(p + h * ((c > 0.0 ? a : -a) + outer * c) + n * ((s > 0.0 ? b : -b) + outer * s));
  }
  return poly;
}

// The distance from q to a standing box body's rectangle at t0.
double box_distance(const planning::MovingBody& body, double t0, const planning::Vec2& q) {
  const planning::Vec2 h = planning::body_heading(body, t0), d = q - body.trajectory.position(t0);
  const double x = std::max(std::abs(d.dot(h)) - 0.5 * body.box->length, 0.0);
  const double y = std::max(std::abs(h.x() * d.y() - h.y() * d.x()) - 0.5 * body.box->width, 0.0);
  return std::hypot(x, y);
}

std::vector<planning::Polygon> standing_footprints(const std::vector<planning::MovingBody>& bodies,
                                                   double t0, double t1, double buffer, double rw,
                                                   const planning::Vec2& from,
                                                   const planning::Vec2& to) {
  std::vector<std::array<double, 3>> disks;
  std::vector<planning::Polygon> boxes;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (bodies[b].machine) continue;  // a machine's part swings: a space-time obstacle only
    const planning::Trajectory& tr = bodies[b].trajectory;
    const planning::Vec2 p = tr.position(t0);
    bool still = tr.position(t1) == p;
    for (const planning::Knot& k : tr.knots)
      if (k.t > t0 && k.t < t1 && k.p != p) still = false;
    if (bodies[b].box) {
      if (!still || box_distance(bodies[b], t0, from) < buffer + rw ||
          box_distance(bodies[b], t0, to) < buffer + rw)
        continue;
      boxes.push_back(standing_box(bodies[b], t0, buffer));
      continue;
    }
    const double rho = bodies[b].radius + buffer, R = rho + rw;
    if (!still || (from - p).norm() < R || (to - p).norm() < R) continue;
    disks.push_back({p.x(), p.y(), rho});
  }
  std::sort(disks.begin(), disks.end());
  disks.erase(std::unique(disks.begin(), disks.end()), disks.end());
  std::vector<planning::Polygon> out;
  constexpr int kSides = 16;
  const double pi = std::acos(-1.0), outer = 1.0 / std::cos(pi / kSides);
  for (const auto& d : disks) {
    planning::Polygon poly;
    for (int i = 0; i < kSides; ++i) {
      const double a = 2.0 * pi * i / kSides;
      poly.emplace_back(d[0] + d[2] * outer * std::cos(a), d[1] + d[2] * outer * std::sin(a));
    }
    out.push_back(std::move(poly));
  }
  for (auto& poly : boxes) out.push_back(std::move(poly));
  return out;
}

// A safe route that no route of `other` can beat: none arrives before its
// shortest walk without waiting nor is shorter than it (up to thinning), so
// its search is skipped. With a walkway preference a later route may cost
// less, so nothing is skipped then.
bool beats_any(const std::optional<planning::RoadmapRoute>& best,
               const planning::RoadmapSearch& other, const planning::RoadmapTrip& trip) {
  if (!best || best->plan.status != planning::PlanStatus::safe) return false;
  if (trip.walkways != nullptr && trip.off_walkway_factor > 1.0) return false;
  const double length = other.shortest().length;
  return best->arrive <= trip.depart + length / trip.worker_speed + 1e-9 &&
         best->length <= length + 1e-9;
}

// The earliest route on the roadmap of every obstacle present at some time
// of the window, against the moving bodies only (every obstacle of the
// window is static there, so its stand-ins are not needed). The chained
// roadmap holds its ways too, but searched against the stand-ins, which keep
// a worker radius + buffer (+ the ring's 0.15) off a changing obstacle where
// a static one keeps radius + margin: this search keeps that way when it is
// the earlier.
std::optional<planning::RoadmapRoute> round_every(
    const TripLayout& changes, planning::RoadmapCache& roadmaps,
    const planning::RoadmapOptions& options, const planning::PathQuery& query,
    const std::vector<planning::MovingBody>& moving, const planning::RoadmapTrip& trip,
    const std::optional<planning::RoadmapRoute>& best) {
  if (changes.every.size() == changes.present.size()) return std::nullopt;  // removals only
  const auto roadmap = roadmaps.get(changes.every, options);
  planning::RoadmapSearch search(*roadmap, query);
  if (search.status() != planning::PathStatus::found || beats_any(best, search, trip))
    return std::nullopt;
  return search.earliest(moving, trip);
}

// Waiting for a removal: when start and goal are not joined on the layout at
// departure, the first later layout change that removes one of its obstacles
// and joins them on the roadmap of the obstacles kept until then, within the
// trip's long window on that roadmap's shortest route (a later removal only
// shortens the route, hence the window, and comes later). The roadmap's
// search, or none. The trip then searches each window on the chained
// roadmaps of its layouts, the removed obstacle a space-time obstacle until
// it goes (docs/runner.md, "Layout changes during a trip").
std::shared_ptr<const planning::Roadmap> opened_by_removal(
    const std::vector<LayoutEpoch>& epochs, const std::vector<int>& present, double depart,
    double speed, planning::RoadmapCache& roadmaps, const planning::RoadmapOptions& options,
    const planning::PathQuery& query, std::optional<planning::RoadmapSearch>& out) {
  std::vector<int> kept = present;
  std::sort(kept.begin(), kept.end());
  auto e = std::upper_bound(epochs.begin(), epochs.end(), depart,
                            [](double t, const LayoutEpoch& x) { return t < x.start; });
  for (; e != epochs.end(); ++e) {
    std::vector<int> now = e->present, both;
    std::sort(now.begin(), now.end());
    std::set_intersection(kept.begin(), kept.end(), now.begin(), now.end(),
                          std::back_inserter(both));
    if (both.size() == kept.size()) continue;  // nothing of the departure layout removed
    kept = std::move(both);
    auto roadmap = roadmaps.get(kept, options);
    planning::RoadmapSearch search(*roadmap, query);
    if (search.status() != planning::PathStatus::found) continue;
    if (e->start > depart + long_window(search.shortest().length / speed)) return nullptr;
    out.emplace(std::move(search));
    return roadmap;
  }
  return nullptr;
}

}  // namespace

void plan_roadmap_trip(PlannedTrip& out, const Scenario& sc, const TripRequest& req,
                       planning::RoadmapCache& roadmaps, const std::vector<LayoutEpoch>& epochs,
                       const std::vector<int>& present, const BodyTimeline& timeline) {
  const Worker& worker = sc.workers[req.worker];
  TripRecord& r = out.record;
  const planning::RoadmapOptions options{.sample_spacing = sc.planning.sample_spacing,
                                         .convexify = sc.planning.convexify};
  const planning::PathQuery query{*req.trip->from, *req.trip->to,
                                  worker.radius + sc.planning.margin};
  const auto layout = roadmaps.get(present, options);
  std::optional<planning::RoadmapSearch> plain_search(std::in_place, *layout, query);
  // Unreachable at departure: a removal inside the window may open the way
  // (then every window without a layout change has no route).
  std::shared_ptr<const planning::Roadmap> opened;
  if (plain_search->status() != planning::PathStatus::found) {
    std::optional<planning::RoadmapSearch> later;
    opened = opened_by_removal(epochs, present, req.depart, worker.speed, roadmaps, options, query,
                               later);
    if (!opened) {
      r.status = planning::PlanStatus::unreachable;
      r.reason = planning::to_string(plain_search->status());
      return;
    }
    plain_search = std::move(later);
  }
  planning::RoadmapSearch& plain = *plain_search;
  const planning::RoadmapRoute& shortest = plain.shortest();
  const double naive_duration = shortest.length / worker.speed;
  const double windows[] = {short_window(naive_duration), long_window(naive_duration)};
  // Walkway preference (planning.off_walkway_factor): the search's cost is
  // arrival + (factor - 1) * length off the walkways / speed, and two routes
  // compare by it (then by length); without it, by arrival.
  const bool prefer = sc.planning.off_walkway_factor > 1.0 && !sc.site.walkways.empty();
  planning::Walkways walkways;
  if (prefer) {
    std::vector<planning::Polygon> areas;
    for (const Walkway& w : sc.site.walkways)
      areas.insert(areas.end(), w.area.begin(), w.area.end());
    walkways = planning::Walkways(areas);
  }
  auto cost = [&](const planning::RoadmapRoute& x) {
    return prefer ? x.arrive + (sc.planning.off_walkway_factor - 1.0) *
                                   walkways.off_length(x.points) / worker.speed
                  : x.arrive;
  };
  auto before = [&](const planning::RoadmapRoute& a, const planning::RoadmapRoute& b) {
    const double ca = cost(a), cb = cost(b);
    return std::tie(ca, a.length) < std::tie(cb, b.length);
  };
  Candidate c;
  std::vector<planning::MovingBody> bodies, moving;
  const std::vector<planning::MovingBody>* planned =
      &bodies;  // what the chosen route was planned against
  double t1 = req.depart;
  bool shortest_unsafe =
      false;  // the last window's search found no plan on the shortest route's roadmap
  for (double window : windows) {
    t1 = req.depart + window;
    shortest_unsafe = false;
    // A layout change inside the window: the roadmaps of the layouts in
    // force in it chained at shared places (the ways a removal opens and the
    // ways round an obstacle put up are both there), on the walls of the
    // obstacles present all along; the others are space-time stand-ins while
    // present, so an edge is walked only while the layout in force leaves it
    // free (docs/runner.md, "Layout changes during a trip").
    TripLayout changes = trip_layout(sc.site, epochs, req.depart, t1);
    bodies = window_bodies(timeline, changes.changing, req.depart, t1, worker.id);
    std::shared_ptr<const planning::Roadmap> window_roadmap;
    std::optional<planning::RoadmapSearch> window_search;
    if (!changes.changing.empty()) {
      window_roadmap = roadmaps.get_chained(changes.layouts, options);
      window_search.emplace(*window_roadmap, query);
    }
    if (opened && !window_search) continue;  // the departure layout: no way yet
    planning::RoadmapSearch& searched = window_search ? *window_search : plain;
    const std::vector<int>& layout_present = window_search ? changes.present : present;
    const planning::RoadmapTrip trip{worker.radius,
                                     worker.speed,
                                     sc.planning.safety_buffer,
                                     req.depart,
                                     t1,
                                     prefer ? &walkways : nullptr,
                                     sc.planning.off_walkway_factor};
    // The layout's roadmap first (standing bodies in space-time only); when
    // its best plan waits or there is none, the roadmap with the standing
    // bodies' footprints too (cached per set): they add ways round standing
    // bodies but also bend the medial axis where they are not in the way, so
    // the earlier arrival wins, then the shorter route. The shortest route
    // walked without waiting is kept as it is.
    std::optional<planning::RoadmapRoute> route;
    if (window_search) {
      // Start and goal join the chained graph at one foot each, the nearest
      // edge of any of its layouts, which need not be on the best route: the
      // roadmap of the obstacles present all along the window (one of the
      // chained layouts) is searched on its own too, its feet its own, and
      // first: when its route is safe and no route of the chained graph can
      // beat it (it walks that graph's shortest length without waiting), the
      // chained graph is not searched.
      const auto common = roadmaps.get(changes.present, options);
      planning::RoadmapSearch own(*common, query);
      if (own.status() == planning::PathStatus::found) route = own.earliest(bodies, trip);
      if (searched.status() == planning::PathStatus::found && !beats_any(route, searched, trip)) {
        auto chained = searched.earliest(bodies, trip);
        if (chained && (!route || before(*chained, *route))) route = std::move(chained);
      }
    } else if (searched.status() == planning::PathStatus::found) {
      route = searched.earliest(bodies, trip);
    }
    // No plan on any route of the layout's roadmap, the shortest one included.
    shortest_unsafe = !window_search && !route;
    const bool walks = route && route->arrive <= req.depart + route->length / worker.speed + 1e-9 &&
                       (prefer || route->length <= shortest.length + 1e-9);
    const auto feet = walks ? std::vector<planning::Polygon>{}
                            : standing_footprints(bodies, req.depart, t1, sc.planning.safety_buffer,
                                                  worker.radius, query.start, query.goal);
    if (!feet.empty()) {
      const auto with_feet = roadmaps.get(layout_present, feet, options);
      planning::RoadmapSearch standing(*with_feet, query);
      auto round = standing.status() == planning::PathStatus::found
                       ? standing.earliest(bodies, trip)
                       : std::nullopt;
      if (round && (!route || before(*round, *route))) route = std::move(round);
    }
    moving.assign(bodies.begin(),
                  bodies.begin() + static_cast<std::ptrdiff_t>(timeline.entries().size()));
    planned = &bodies;
    if (!changes.changing.empty()) {
      auto round = round_every(changes, roadmaps, options, query, moving, trip, route);
      if (round && (!route || before(*round, *route))) {
        route = std::move(round);
        planned = &moving;
      }
    }
    if (!route) continue;
    c.path = planning::WorkerPath(route->points);
    c.min_clearance = route->min_clearance;
    c.plan = route->plan;  // planned by the search against *planned, independently checked
    if (c.plan.status == planning::PlanStatus::safe) break;
    planned = &bodies;
  }
  if (c.plan.status != planning::PlanStatus::safe && shortest_unsafe) {
    // No plan on any route of the layout's roadmap in the long window: the
    // least-exposure plan over its first kExposureRoutes loopless routes
    // (docs/spacetime.md, "Least exposure over the roadmap"), the shortest
    // one's included.
    const planning::RoadmapTrip trip{worker.radius, worker.speed, sc.planning.safety_buffer,
                                     req.depart, t1};
    auto least = planning::least_exposure_route(plain, bodies, trip, kExposureRoutes);
    c.path = planning::WorkerPath(least.route.points);
    c.min_clearance = least.route.min_clearance;
    c.plan = std::move(least.route.plan);
  } else if (c.plan.status != planning::PlanStatus::safe) {
    // A layout change in the window: the shortest route, planned again (its
    // exact sweep may find a plan the window's own roadmaps did not hold).
    c.path = planning::WorkerPath(shortest.points);
    c.min_clearance = shortest.min_clearance;
    c.plan = planning::plan_velocity(c.path, bodies, worker.radius, worker.speed, req.depart,
                                     exact_options(sc, t1, true));
  }
  evaluate_candidate(c, worker, req.depart, sc.planning.safety_buffer, *planned,
                     timeline.entries().size());
  r.shortest_length = shortest.length;
  // No plan on any route of the layout's roadmap: none on the shortest either.
  if (!shortest_unsafe)
    r.shortest_arrive = shortest_arrival(c, shortest, sc, worker, req.depart, t1, bodies);
  r.alternatives = 1;
  record_candidate(out, c, sc, worker, *planned);
}

}  // namespace sitesim::activities::detail
