#pragma once
/// The scenario's scripted equipment as planning bodies (paper section IV.A:
/// the dump truck's back-and-forth route).

#include "sitesim/activities/scenario.h"
#include "sitesim/planning/moving_body.h"

#include <vector>

namespace sitesim::activities {

/// The scripted motion of one `equipment` entry.
planning::RouteMotion route_motion(const Equipment& equipment);
/// route_motion with the scenario's speed-limit zones.
planning::RouteMotion route_motion(const Scenario& scenario, const Equipment& equipment);

/// The site's speed-limit zones as planning zones.
std::vector<planning::SpeedZone> speed_zones(const Site& site);

/// One body per `equipment` entry, its motion covering [0, horizon] s (all
/// knots: O(horizon x frequency); planning::RouteTimeline keeps it by its period).
std::vector<planning::MovingBody> scripted_bodies(const Scenario& scenario, double horizon);

/// The obstacle polygons of a layout (indices into site.obstacles).
std::vector<planning::Polygon> layout_polygons(const Scenario& scenario,
                                               const std::vector<int>& present);

/// Indices of the obstacles present at the start (initially: present).
std::vector<int> initial_layout(const Scenario& scenario);

}  // namespace sitesim::activities
