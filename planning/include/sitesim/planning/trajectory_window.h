#pragma once
/// The one window of body motion: what a trip's bodies (the runner's
/// BodyTimeline), the report's (s, t) diagrams and RouteTimeline::window
/// (route_timeline.h, which generates the same knots from a route's period
/// instead of slicing them) cut out of a motion for a time span.
#include "sitesim/planning/moving_body.h"
#include "sitesim/planning/trajectory.h"

namespace sitesim::planning {

/// The part of `tr` that decides its motion over [t0, t1]: every knot inside
/// [t0, t1], the last knot before t0 and the first after t1 (those that
/// exist). No knot is made up or interpolated, so the result is the same
/// motion as `tr` on [t0, t1] to the bit, and beyond it up to those two
/// knots; outside them it is clamped as every Trajectory is.
Trajectory window(const Trajectory& tr, double t0, double t1);

/// The body over [t0, t1]: its trajectory's window and, for a box, its
/// heading at t0 from the whole motion as the initial heading.
MovingBody window(const MovingBody& body, double t0, double t1);

}  // namespace sitesim::planning
