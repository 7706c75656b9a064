#pragma once
/// Safety evaluation of a given worker trajectory against moving bodies (paper
/// Problem 2), with surrogate safety measures in the style of SUMO's SSM device.
/// Separation = distance between the disk centres (length units); a conflict
/// is a maximal time interval with separation < r_worker + r_body + buffer.
/// A box body's separation is the distance from the worker's centre to its
/// rectangle (0 inside), its threshold r_worker + buffer (docs/spacetime.md,
/// "Box bodies").

#include "sitesim/planning/body_part.h"
#include "sitesim/planning/moving_body.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace sitesim::planning {

/// One conflict between the worker and one body.
struct Conflict {
  std::size_t body = 0;         ///< index into the bodies evaluated
  double begin = 0.0;           ///< s, first time separation < threshold
  double end = 0.0;             ///< s, last such time (end > begin)
  double min_separation = 0.0;  ///< smallest centre distance during the conflict
  double min_time = 0.0;        ///< s, when it occurs
  Vec2 at{0.0, 0.0};            ///< worker position at min_time
  /// Time to collision at onset: time until the disks touch (centre distance
  /// r_worker + r_body) if both kept their velocities of the onset; 0 when they
  /// already touch, nullopt when they are not closing or would miss.
  std::optional<double> ttc;
  /// Post-encroachment time: |t_body - t_worker| at the point where the two
  /// centre paths travelled during the conflict cross (the smallest over
  /// crossings); nullopt when they do not cross. A box part: the smallest
  /// time between the worker's centre passing a point (during the conflict)
  /// and the part's rectangle covering it (during the worker's trip), one
  /// leaving the shared area and the other entering it; 0 when the rectangle
  /// covers the worker's centre, nullopt when it covers none of its points.
  std::optional<double> pet;
  /// The part of the body involved: its footprint, the reversing zone of a
  /// reversing box (then separations are to the zone's rectangle), or a
  /// machine's part (body_part.h).
  BodyPart part = BodyPart::body;
};

/// Per-body summary over the whole worker trajectory.
struct BodySafety {
  std::size_t body = 0;
  double min_separation =
      0.0;  ///< over the worker's time span (+inf if empty); a box: to its own rectangle
  double min_time = 0.0;  ///< s
  Vec2 at{0.0, 0.0};      ///< worker position at min_time
  /// s spent in conflict with this body (a box: with its footprint or its
  /// zone, the union of the spans; a machine's part: with that part alone).
  double exposure = 0.0;
  std::size_t conflicts = 0;
};

/// The evaluation of one worker trajectory.
struct SafetyReport {
  std::vector<Conflict> conflicts;  ///< sorted by (begin, body)
  std::vector<BodySafety> bodies;   ///< one per body, in input order
  /// s, time in conflict (conflict_time.h): per body id the union of its
  /// conflicts' spans (a machine's parts, a box's zone count once), summed
  /// over the bodies.
  double exposure = 0.0;
};

/// Evaluates `worker` (a disk of radius worker_radius > 0 on its knot span)
/// against every body (clamped trajectories) in closed form: on each interval
/// between consecutive knots of either, the relative motion is linear and the
/// squared separation a quadratic in t. To absorb rounding, the threshold is
/// R (1 - 1e-9) with R = r_worker + r_body + buffer, so a plan that only touches
/// a region's boundary is not a conflict.
SafetyReport evaluate_safety(const Trajectory& worker, double worker_radius,
                             const std::vector<MovingBody>& bodies, double safety_buffer);

/// The conflicts and exposure of evaluate_safety only (`bodies` left empty),
/// cheaper: a body whose bounding box over the worker's time span stays at
/// least R from the worker's bounding box cannot conflict and is skipped.
/// Same conflicts, in the same order, as evaluate_safety.
SafetyReport evaluate_conflicts(const Trajectory& worker, double worker_radius,
                                const std::vector<MovingBody>& bodies, double safety_buffer);

/// The naive trajectory: `path` walked at constant `speed` (> 0) from `depart`
/// without stopping.
Trajectory naive_trajectory(const WorkerPath& path, double speed, double depart);

}  // namespace sitesim::planning
