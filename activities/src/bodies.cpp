#include "sitesim/activities/bodies.h"

namespace sitesim::activities {

planning::RouteMotion route_motion(const Equipment& e) {
  planning::RouteMotion m;
  m.route = e.route;
  m.speed = e.speed;
  m.pattern = e.pattern == Pattern::once   ? planning::MotionPattern::once
              : e.pattern == Pattern::loop ? planning::MotionPattern::loop
                                           : planning::MotionPattern::back_and_forth;
  m.start = e.start;
  m.until = e.until;
  m.dwell = e.dwell;
  m.dynamics = e.dynamics;
  m.reverse = e.reverse;
  return m;
}

planning::RouteMotion route_motion(const Scenario& sc, const Equipment& e) {
  planning::RouteMotion m = route_motion(e);
  m.zones = speed_zones(sc.site);
  return m;
}

std::vector<planning::SpeedZone> speed_zones(const Site& site) {
  std::vector<planning::SpeedZone> out;
  for (const SpeedLimitZone& z : site.zones) out.push_back({z.polygon, z.speed_limit});
  return out;
}

std::vector<planning::MovingBody> scripted_bodies(const Scenario& sc, double horizon) {
  std::vector<planning::MovingBody> out;
  for (const Equipment& e : sc.equipment) {
    const planning::RouteMotion m = route_motion(sc, e);
    out.push_back({e.id, e.radius, planning::route_trajectory(m, horizon), e.footprint,
                   planning::first_leg_heading(m)});
    planning::set_drive_allowances(out.back(), e.dynamics);
    out.back().reversing_zone = e.reversing_zone;
  }
  return out;
}

std::vector<planning::Polygon> layout_polygons(const Scenario& sc,
                                               const std::vector<int>& present) {
  std::vector<planning::Polygon> out;
  for (int i : present) out.push_back(sc.site.obstacles[static_cast<std::size_t>(i)].polygon);
  return out;
}

std::vector<int> initial_layout(const Scenario& sc) {
  std::vector<int> out;
  for (std::size_t i = 0; i < sc.site.obstacles.size(); ++i)
    if (sc.site.obstacles[i].initially_present) out.push_back(static_cast<int>(i));
  return out;
}

}  // namespace sitesim::activities
