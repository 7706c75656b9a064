#pragma once
/// Safety of a worker who stays in a work area (a polygon) for a time: the
/// worker may be anywhere in it, so a body conflicts with the area while its
/// disk comes within r_worker + buffer of the polygon, i.e. while the body's
/// centre is within R = r_worker + r_body + buffer of it (0 inside). A box
/// body counts as the disk that circumscribes its footprint (conservative:
/// never less exposure than the box itself). docs/spacetime.md, "Stationary
/// work".

#include "sitesim/planning/geometry.h"
#include "sitesim/planning/safety.h"

#include <vector>

namespace sitesim::planning {

/// The conflicts of every body with `area` (a simple polygon) over [t0, t1],
/// in closed form per linear piece of each body's clamped trajectory: the
/// times its centre is inside the polygon grown by R (each edge's capsule of
/// radius R, and the interior). Conflict fields as evaluate_conflicts gives
/// them: `min_separation` is the body centre's distance to the polygon (0
/// inside), `at` the polygon's point closest to it, `ttc` the time until that
/// distance reaches r_worker + r_body at the onset's velocity, `pet` unset.
/// The threshold is R (1 - 1e-9), as evaluate_safety's. `bodies` is left empty.
SafetyReport evaluate_area(const Polygon& area, double worker_radius,
                           const std::vector<MovingBody>& bodies, double safety_buffer, double t0,
                           double t1);

}  // namespace sitesim::planning
