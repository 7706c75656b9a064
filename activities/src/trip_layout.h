#pragma once
// Private to the trip pass: the layout a trip sees over its window. Obstacles
// present for the whole window are static obstacles of the trip's roadmap;
// an obstacle added or removed inside the window is a space-time obstacle
// instead, present exactly while the layout holds it (docs/runner.md,
// "Layout changes during a trip").

#include <vector>

#include "sitesim/activities/results.h"
#include "sitesim/activities/scenario.h"
#include "sitesim/planning/moving_body.h"
#include "sitesim/planning/safety.h"

namespace sitesim::activities::detail {

struct TripLayout {
  /// Obstacles present throughout the window (the trip's roadmap layout).
  std::vector<int> present;
  /// Stand-in bodies for the obstacles present in part of the window only.
  std::vector<planning::MovingBody> changing;
  /// Every obstacle present at some time of the window (a layout whose
  /// roadmap holds the ways round the obstacles put up in it).
  std::vector<int> every;
};

/// Spacing of the stand-in disks (length units): a stand-in reaches at most
/// kCoverSlack x this beyond the obstacle, the price of covering a polygon
/// with disks.
inline constexpr double kCoverSpacing = 0.2;
inline constexpr double kCoverSlack = 1.21;  // > 1/sqrt(2) + 1/2

/// The layout of the window [t0, t1] given the epochs (sorted by start, the
/// first at or before t0).
TripLayout trip_layout(const Site& site, const std::vector<LayoutEpoch>& epochs, double t0, double t1);

/// Centres (appended to `centres`) and the one radius (returned) of disks
/// whose union holds `poly`: boundary points every `spacing` along each edge
/// and the interior grid points of that spacing, radius kCoverSlack x
/// spacing (a point of the polygon is within spacing / sqrt 2 of a grid
/// point, or the way there crosses an edge within spacing / 2 of a boundary
/// point). The spacing is kCoverSpacing, larger for a polygon whose grid
/// would exceed about 20000 points or its edges 8000.
double cover_disks(const planning::Polygon& poly, std::vector<planning::Vec2>& centres);

/// The conflicts with the stand-ins (bodies from index `first` on) merged per
/// obstacle into one conflict per overlapping run (a walk through an obstacle
/// meets many of its disks); exposure recomputed as the total conflict time.
void merge_stand_in_conflicts(planning::SafetyReport& report, const std::vector<planning::MovingBody>& bodies,
                              std::size_t first);

}  // namespace sitesim::activities::detail
