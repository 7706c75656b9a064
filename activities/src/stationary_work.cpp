// Stationary work: exposure of a worker who stays, and the standing body it
// is for the others (docs/spacetime.md, "Stationary work").
#include "stationary_work.h"

#include "trip_layout.h"

#include "sitesim/planning/area_safety.h"
#include "sitesim/planning/safety.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace sitesim::activities::detail {

void add_station_bodies(const Scenario& sc, const std::vector<StationRequest>& stations,
                        std::vector<BodyTimeline::Entry>& bodies,
                        std::vector<std::string>& owners) {
  if (stations.empty()) return;
  // Off the site before `from` and after `until`, where fleet units on an
  // off-site leg are too: no worker path comes near.
  const Vec2 away = away_from(sc.site.boundary);
  owners.resize(bodies.size());
  // One body per work_at entry, present over each of its spans (on a calendar
  // one span per working span): a long stay is not hundreds of bodies.
  std::map<std::pair<std::size_t, const WorkAt*>, std::size_t>
      body_of;  // (worker, entry) -> body index
  for (const StationRequest& s : stations) {
    if (!s.work->point) continue;
    const Worker& w = sc.workers[s.worker];
    const Vec2 p = *s.work->point;
    auto [it, fresh] = body_of.try_emplace({s.worker, s.work}, bodies.size());
    if (fresh) {
      bodies.push_back(
          {planning::MovingBody{"worker:" + w.id, w.radius, {}, std::nullopt, std::nullopt},
           std::nullopt});
      owners.push_back(w.id);
    }
    auto& knots = bodies[it->second].body.trajectory.knots;
    knots.insert(knots.end(), {{s.from, away}, {s.from, p}, {s.until, p}, {s.until, away}});
  }
}

PlannedStation evaluate_station(const Scenario& sc, const StationRequest& st,
                                const BodyTimeline& timeline) {
  const Worker& w = sc.workers[st.worker];
  PlannedStation out;
  StationRecord& r = out.record;
  r.worker = w.id;
  r.source = st.source;
  r.activity = st.activity;
  r.area = !st.work->point;
  r.at = st.work->point ? *st.work->point : st.work->area.front();
  r.from = st.from;
  r.until = st.until;
  std::vector<planning::MovingBody> all = timeline.window(st.from, st.until), bodies;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (timeline.owner(i).empty()) bodies.push_back(std::move(all[i]));
  planning::SafetyReport rep;
  if (st.work->point) {
    planning::Trajectory stay;
    stay.knots = {{st.from, *st.work->point}, {st.until, *st.work->point}};
    rep = planning::evaluate_conflicts(stay, w.radius, bodies, sc.planning.safety_buffer);
  } else {
    rep = planning::evaluate_area(st.work->area, w.radius, bodies, sc.planning.safety_buffer,
                                  st.from, st.until);
  }
  r.conflicts = static_cast<int>(rep.conflicts.size());
  r.exposure = rep.exposure;
  for (const auto& c : rep.conflicts) {
    r.min_separation =
        r.min_separation ? std::min(*r.min_separation, c.min_separation) : c.min_separation;
    out.conflicts.push_back({0, w.id, bodies[c.body].id, false, c.begin, c.end, c.min_separation,
                             c.at, c.ttc, c.pet, std::string(planning::part_name(c.part))});
  }
  return out;
}

}  // namespace sitesim::activities::detail
