#pragma once
// Thinning of the replay data of report.html: which trips are
// embedded, which time windows the replay covers, and how body trajectories
// are decimated, so that a 30-day project stays a page of a few megabytes.

#include "sitesim/activities/results.h"
#include "sitesim/planning/trajectory.h"

#include <cstddef>
#include <vector>

namespace sitesim::cli::report {

/// A closed time window [t0, t1] (s), t0 <= t1.
struct Window {
  double t0 = 0.0;
  double t1 = 0.0;
};

/// Deviations evaluated per knot, at most, by decimate_knots.
inline constexpr std::size_t kDecimateWorkPerKnot = 64;

/// Douglas-Peucker on a trajectory in time (at most kDecimateWorkPerKnot
/// deviations per knot; knots of intervals left when that budget is spent
/// are all kept): keeps the first and last knot, and every knot where
/// Knot::reverse changes (driving backwards begins or ends there), and
/// drops a knot only when the simplified motion stays within `tolerance`
/// (length units, >= 0) of the original at every time. Both motions are
/// piecewise linear with breakpoints among the original knots, so checking the
/// deviation at the original knots bounds it everywhere. At a jump (equal
/// times) the deviation is the distance to the jump's segment.
std::vector<planning::Knot> decimate_knots(const std::vector<planning::Knot>& knots,
                                           double tolerance);

/// Sorts windows and merges the overlapping or touching ones.
std::vector<Window> merge_windows(std::vector<Window> windows);

/// The knots of `trajectory` inside each window (sorted, disjoint), with
/// interpolated knots at every window's ends, each window decimated with
/// `tolerance`, concatenated in time order. Empty when the trajectory is.
std::vector<planning::Knot> replay_knots(const planning::Trajectory& trajectory,
                                         const std::vector<Window>& windows, double tolerance);

/// Most vertices an obstacle or boundary outline keeps in the page.
inline constexpr std::size_t kMaxOutlineVertices = 2000;
/// Layouts whose obstacles have more vertices than this in all are listed
/// but their roadmap is not drawn: rebuilding it for the page would cost as
/// much as the run's planning, for lines too dense to see.
inline constexpr std::size_t kMaxRoadmapObstacleVertices = 20000;

/// The outline drawn for a polygon: Visvalingam-Whyatt by height, O(n log n).
/// Repeatedly drops the vertex closest to the chord of its two neighbours
/// while that distance is at most `tolerance` (length units) or more than
/// `max_vertices` remain; never fewer than 3. The result is a subsequence of
/// `poly` (same order, same first vertex kept unless it was dropped).
planning::Polygon thin_outline(const planning::Polygon& poly, double tolerance,
                               std::size_t max_vertices);

/// The indices (into `trips`, ascending) of at most `max_trips` trips to embed:
/// first the notable ones (residual conflicts, unavoidable, naive conflicts,
/// then the longest waits; ties by departure order), up to half the cap,
/// then the others evenly spread over the departure order.
std::vector<std::size_t> select_trips(const std::vector<activities::TripRecord>& trips,
                                      std::size_t max_trips);

}  // namespace sitesim::cli::report
