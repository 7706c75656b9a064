#include "trip_planner.h"

#include "sitesim/planning/machine.h"

#include "trip_candidate.h"
#include "trip_layout.h"

#include "sitesim/planning/path_search.h"
#include "sitesim/planning/trajectory_window.h"
#include "sitesim/planning/safety.h"
#include "sitesim/planning/velocity_plan.h"

#include <algorithm>
#include <cmath>

namespace sitesim::activities::detail {
namespace {

using planning::WorkerPath;

double key_value(const Candidate& c, RankKey key) {
  switch (key) {
    case RankKey::conflicts:
      return static_cast<double>(c.naive.conflicts.size());
    case RankKey::length:
      return c.path.length();
    case RankKey::arrival:
      return c.plan.arrive;
    case RankKey::wait:
      return c.plan.wait;
    case RankKey::exposure:
      return c.executed.exposure;
    case RankKey::clearance:
      return -c.min_clearance;
  }
  return 0.0;
}

// Safe plans first, then the scenario's rank keys (paper IV.A: conflicts,
// then length), then candidate order (shortest first) for determinism.
bool better(const Candidate& a, const Candidate& b, const std::vector<RankKey>& keys) {
  const bool sa = a.plan.status == planning::PlanStatus::safe,
             sb = b.plan.status == planning::PlanStatus::safe;
  if (sa != sb) return sa;
  for (RankKey k : keys) {
    const double va = key_value(a, k), vb = key_value(b, k);
    if (va != vb) return va < vb;
  }
  return false;
}

void add_conflicts(PlannedTrip& out, const planning::SafetyReport& report,
                   const std::vector<planning::MovingBody>& bodies, bool residual) {
  for (const auto& c : report.conflicts) {
    out.conflicts.push_back({out.record.index, out.record.worker, bodies[c.body].id, residual,
                             c.begin, c.end, c.min_separation, c.at, c.ttc, c.pet,
                             std::string(planning::part_name(c.part))});
  }
}

// Paths mode plans on the departure layout's roadmap, which holds every
// obstacle present at departure: only the stand-ins of obstacles absent then
// are needed (one removed later stays a static obstacle: a conservative rule).
std::vector<planning::MovingBody> added_during(const Scenario& sc,
                                               const std::vector<LayoutEpoch>& epochs,
                                               const LayoutEpoch& epoch, double t0, double t1) {
  auto changing = trip_layout(sc.site, epochs, t0, t1).changing;
  std::erase_if(changing, [&](const planning::MovingBody& b) {
    for (int i : epoch.present)
      if (sc.site.obstacles[static_cast<std::size_t>(i)].id == b.id) return true;
    return false;
  });
  return changing;
}

}  // namespace

planning::Vec2 heading_before(const planning::MovingBody& body,
                              const planning::RouteTimeline* route, double t0) {
  planning::MovingBody b{body.id, 0.0, {}, std::nullopt, body.initial_heading};
  if (route) {
    // One period back holds a travel of the cycle if the body has started (else: its first leg's).
    b.trajectory = route->window(route->period() > 0.0 ? t0 - route->period() : t0, t0);
  } else {
    // The knots from the last travel that begins before t0 up to t0 (the first travel's when none).
    const auto& k = body.trajectory.knots;
    auto hi = std::upper_bound(k.begin(), k.end(), t0,
                               [](double t, const planning::Knot& x) { return t < x.t; });
    auto lo = hi == k.begin() ? hi : hi - 1;
    while (lo != k.begin() && (lo - 1)->p == lo->p) --lo;
    if (lo != k.begin()) --lo;
    if (lo == k.begin())
      return planning::body_heading(body, t0);  // no travel before: the whole motion decides
    if (hi != k.end()) ++hi;
    b.trajectory.knots.assign(lo, hi);
  }
  return planning::body_heading(b, t0);
}

const std::string& BodyTimeline::owner(std::size_t i) const {
  static const std::string none;
  return i < owners_.size() ? owners_[i] : none;
}

std::vector<planning::MovingBody> BodyTimeline::window(double t0, double t1,
                                                       const std::string& skip) const {
  std::vector<planning::MovingBody> out;
  out.reserve(bodies_.size());
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const auto& [b, route] = bodies_[i];
    planning::MovingBody s{b.id, b.radius, {}, b.box};
    s.slack = b.slack;
    s.turns_in_place = b.turns_in_place;
    s.reversing_zone = b.reversing_zone;
    s.machine = b.machine;
    s.part = b.part;
    if (!skip.empty() && owner(i) == skip && !b.trajectory.knots.empty()) {
      s.trajectory.knots = {
          {t0, b.trajectory.knots.front().p}};  // its own standing body is not in its way
      out.push_back(std::move(s));
      continue;
    }
    if (b.machine) {
      // The slices are built for the window only.
      s.trajectory.knots = {{t0, b.machine->pivot()}, {t1, b.machine->pivot()}};
      out.push_back(std::move(s));
      continue;
    }
    if (b.box) s.initial_heading = heading_before(b, route ? &*route : nullptr, t0);
    // Both cut as planning::window (trajectory_window.h): the knots inside, and one either side.
    s.trajectory = route ? route->window(t0, t1) : planning::window(b.trajectory, t0, t1);
    out.push_back(std::move(s));
  }
  return out;
}

void evaluate_candidate(Candidate& c, const Worker& worker, double depart, double safety_buffer,
                        const std::vector<planning::MovingBody>& bodies,
                        std::size_t timeline_bodies) {
  // A safe plan without stops is the naive walk itself: its (checked) safety
  // report is empty, so the naive walk need not be evaluated again.
  const bool walked_through = c.plan.status == planning::PlanStatus::safe && c.plan.wait == 0.0;
  if (!walked_through) {
    c.naive = planning::evaluate_conflicts(planning::naive_trajectory(c.path, worker.speed, depart),
                                           worker.radius, bodies, safety_buffer);
    merge_stand_in_conflicts(c.naive, bodies, timeline_bodies);
  }
  if (c.plan.status != planning::PlanStatus::safe) {
    c.executed = planning::evaluate_conflicts(planning::plan_trajectory(c.path, c.plan),
                                              worker.radius, bodies, safety_buffer);
    merge_stand_in_conflicts(c.executed, bodies, timeline_bodies);
  }
}

std::vector<planning::MovingBody> window_bodies(const BodyTimeline& timeline,
                                                const std::vector<planning::MovingBody>& changing,
                                                double t0, double t1, const std::string& worker) {
  auto bodies = timeline.window(t0, t1, worker);
  bodies.insert(bodies.end(), changing.begin(), changing.end());
  return bodies;
}

void record_candidate(PlannedTrip& out, const Candidate& c, const Scenario& sc,
                      const Worker& worker, const std::vector<planning::MovingBody>& bodies) {
  TripRecord& r = out.record;
  r.status = c.plan.status == planning::PlanStatus::safe ? planning::PlanStatus::safe
                                                         : planning::PlanStatus::unavoidable;
  r.length = c.path.length();
  r.arrive = c.plan.arrive;
  r.wait = c.plan.wait;
  r.naive_arrive = r.depart + c.path.length() / worker.speed;
  r.naive_conflicts = static_cast<int>(c.naive.conflicts.size());
  r.residual_conflicts = static_cast<int>(c.executed.conflicts.size());
  r.exposure = c.executed.exposure;
  r.min_clearance = c.min_clearance;
  r.detour = r.length - r.shortest_length;
  r.path = c.path.points();
  // Motion is known only up to the run's horizon (after it equipment and
  // fleet units stand where they are): a plan or naive walk that goes on past
  // it may miss conflicts there, so it is flagged rather than counted safe.
  if (std::max(r.arrive, r.naive_arrive) > sc.run.horizon) r.reason = "past_horizon";
  // The executed knots (trajectories.csv) end at the record's arrival: the
  // plan's last segment end can differ from `arrive` in the last bit.
  out.trajectory = planning::plan_trajectory(c.path, c.plan);
  out.trajectory.knots.back().t = r.arrive;
  r.plan = c.plan.segments;
  // `bodies` are the chosen candidate's: one per timeline body, in order (report
  // indices match), then its window's obstacle stand-ins.
  add_conflicts(out, c.naive, bodies, false);
  add_conflicts(out, c.executed, bodies, true);
}

PlannedTrip plan_trip(const Scenario& sc, const TripRequest& req,
                      const std::vector<LayoutEpoch>& epochs, const BodyTimeline& timeline,
                      planning::RoadmapCache& roadmaps) {
  const Worker& worker = sc.workers[req.worker];
  const Trip& trip = *req.trip;
  PlannedTrip out;
  TripRecord& r = out.record;
  r.worker = worker.id;
  r.source = req.source;
  r.activity = req.activity;
  r.depart = req.depart;
  auto epoch_it = std::upper_bound(epochs.begin(), epochs.end(), req.depart,
                                   [](double t, const LayoutEpoch& e) { return t < e.start; });
  r.epoch = static_cast<int>(std::distance(epochs.begin(), epoch_it)) - 1;
  const LayoutEpoch& epoch = epochs[static_cast<std::size_t>(std::max(0, r.epoch))];

  std::vector<Candidate> candidates;
  if (!trip.path.empty()) {
    // A given trajectory (paper Problem 2): evaluated as it is.
    candidates.push_back({WorkerPath(trip.path), 0.0, {}, {}, {}});
  } else {
    if (sc.planning.search == SearchMode::roadmap) {
      plan_roadmap_trip(out, sc, req, roadmaps, epochs, epoch.present, timeline);
      return out;
    }
    const auto roadmap =
        roadmaps.get(epoch.present, {sc.planning.sample_spacing, sc.planning.convexify});
    const planning::PathQuery q{*trip.from, *trip.to, worker.radius + sc.planning.margin};
    const auto paths = planning::k_shortest_paths(*roadmap, q, sc.planning.alternatives);
    if (paths.empty() || paths.front().status != planning::PathStatus::found) {
      r.status = planning::PlanStatus::unreachable;
      r.reason = paths.empty() ? "unreachable" : planning::to_string(paths.front().status);
      return out;
    }
    for (const auto& p : paths)
      candidates.push_back({WorkerPath(p.points), p.min_clearance, {}, {}, {}});
  }

  const planning::PlanOptions opts{
      .mode = sc.planning.velocity, .safety_buffer = sc.planning.safety_buffer, .horizon = 0.0};
  // Each candidate's own bodies: its window decides which obstacle stand-ins
  // follow the timeline's bodies, so conflict indices are per candidate.
  std::vector<std::vector<planning::MovingBody>> bodies_of(candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    Candidate& c = candidates[i];
    std::vector<planning::MovingBody>& bodies = bodies_of[i];
    const double naive_duration = c.path.length() / worker.speed;
    const double windows[] = {short_window(naive_duration), long_window(naive_duration)};
    for (int w = 0; w < 2; ++w) {
      const double t1 = req.depart + windows[w];
      bodies = window_bodies(timeline, added_during(sc, epochs, epoch, req.depart, t1), req.depart,
                             t1, worker.id);
      planning::PlanOptions o = opts;
      o.horizon = t1;
      o.least_exposure = w == 1;  // a short window without a safe plan is planned again
      c.plan = planning::plan_velocity(c.path, bodies, worker.radius, worker.speed, req.depart, o);
      if (c.plan.status == planning::PlanStatus::safe) break;
    }
    evaluate_candidate(c, worker, req.depart, sc.planning.safety_buffer, bodies,
                       timeline.entries().size());
  }
  std::size_t best = 0;
  for (std::size_t i = 1; i < candidates.size(); ++i)
    if (better(candidates[i], candidates[best], sc.planning.rank)) best = i;
  // Candidates are in increasing length: the first is the shortest route.
  r.shortest_length = candidates.front().path.length();
  if (candidates.front().plan.status == planning::PlanStatus::safe)
    r.shortest_arrive = candidates.front().plan.arrive;
  r.alternatives = static_cast<int>(candidates.size());
  record_candidate(out, candidates[best], sc, worker, bodies_of[best]);
  return out;
}

}  // namespace sitesim::activities::detail
