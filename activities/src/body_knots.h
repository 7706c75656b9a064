#pragma once
// The rows of equipment.csv for one replication: every body's knots with the
// heading of its travel. Fleet units give all their knots; a scripted body
// (kept by its period) gives the knots of the windows asked for, generated
// from its cycle, so a long horizon costs nothing outside them.

#include "trip_planner.h"

#include <utility>
#include <vector>

namespace sitesim::activities::detail {

/// Headings (degrees counter-clockwise from +x) of consecutive knots of one
/// motion: the direction of the travel leaving a knot (its opposite when that
/// travel is driven backwards: where the body faces); a standing knot keeps
/// the last travel's; before any travel, the first travel's; 0 if it never moves.
std::vector<double> knot_headings(const std::vector<planning::Knot>& knots);

/// Every body of `bodies`, in order; scripted ones over `windows` (sorted,
/// disjoint [t0, t1] pairs), each window's knots with the one before and after
/// it, a knot two windows share kept once.
std::vector<BodyKnots> body_knots(const BodyTimeline& bodies,
                                  const std::vector<std::pair<double, double>>& windows);

}  // namespace sitesim::activities::detail
