#pragma once
// Path simplification: the sampled medial axis zig-zags by ~0.01 around the
// true GVD, and the space-time planner's cost grows with the number of path
// segments, so returned paths are thinned (Douglas-Peucker) as long as every
// new segment stays free and keeps the clearance the path already had.

#include "roadmap_impl.h"

#include <vector>

namespace sitesim::planning::detail {

/// A polyline with, per segment i (points[i] -> points[i+1]), its exact
/// clearance and whether it is a start/goal connector.
struct RawPath {
  std::vector<Vec2> points;
  std::vector<double> clearance;  ///< size points.size() - 1, length units
  std::vector<bool> connector;    ///< size points.size() - 1
};

/// Douglas-Peucker over the roadmap part (the points between the two
/// connectors; connectors and their feet are kept as they are) with tolerance
/// `tolerance` (length units, >= 0): a run of points is replaced by its chord
/// when every point is within the tolerance of the chord, the chord is free and
/// its exact clearance is >= `min_clearance`. Segments of the result carry their
/// own exact clearance; first and last point unchanged.
RawPath douglas_peucker(const ObstacleIndex& walls, const RawPath& path, double tolerance,
                        double min_clearance);

}  // namespace sitesim::planning::detail
