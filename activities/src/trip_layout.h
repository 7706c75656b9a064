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
  /// The layouts whose roadmaps are chained for the window's search (filled
  /// only when a layout changes inside it): the layouts in force in the
  /// window, the first kWindowLayouts of them, then `present` and `every`
  /// (docs/runner.md, "Layout changes during a trip").
  std::vector<std::vector<int>> layouts;
};

/// Most layouts in force in one window whose roadmaps are chained (later
/// changes of a window stay space-time obstacles on the chained roadmap).
inline constexpr std::size_t kWindowLayouts = 6;

/// Spacing (length units) of the ring of stand-in disks on an obstacle's
/// edges (radius half of it) that keeps a worker out while it stands; the
/// ring reaches at most half a spacing beyond the obstacle.
inline constexpr double kRingSpacing = 0.3;
/// How long (s) the coarse cover of the whole polygon stands when the
/// obstacle appears: a worker inside it then has no plan.
inline constexpr double kAppearInstant = 1e-3;

/// A point outside the site's bounding box by more than the box's own size:
/// a body parked there has no region on any worker path (obstacle stand-ins
/// while absent, fleet units on an off-site leg).
planning::Vec2 away_from(const planning::Polygon& boundary);

/// The layout of the window [t0, t1] given the epochs (sorted by start, the
/// first at or before t0).
TripLayout trip_layout(const Site& site, const std::vector<LayoutEpoch>& epochs, double t0,
                       double t1);

/// Centres (appended to `centres`) every `spacing` or less along each edge.
void edge_points(const planning::Polygon& poly, double spacing,
                 std::vector<planning::Vec2>& centres);

/// Centres (appended to `centres`) and the one radius (returned) of disks
/// whose union holds the whole polygon: edge points and interior grid points
/// every G, radius 1.21 G (a point of the polygon is within G / sqrt 2 of a
/// grid point, or the way there crosses an edge within G / 2 of an edge
/// point); G is the spacing that keeps about 200 grid points, at least
/// kRingSpacing.
double cover_disks(const planning::Polygon& poly, std::vector<planning::Vec2>& centres);

/// The conflicts with the stand-ins (bodies from index `first` on) merged per
/// obstacle into one conflict per overlapping run (a walk through an obstacle
/// meets many of its disks); exposure recomputed as planning::conflict_time
/// (a body's overlapping parts and stand-ins count once).
void merge_stand_in_conflicts(planning::SafetyReport& report,
                              const std::vector<planning::MovingBody>& bodies, std::size_t first);

}  // namespace sitesim::activities::detail
