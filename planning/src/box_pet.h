#pragma once
// Private to the safety code: post-encroachment time against one part of a
// box body, from the area the two share (docs/spacetime.md, "Safety of box
// bodies").

#include "body_pieces.h"

#include "sitesim/planning/safety.h"

#include <optional>

namespace sitesim::planning::detail {

/// The smallest gap |t - tau| between the worker's centre passing a point
/// (at tau in [t0, t1], the conflict) and the part's rectangle covering that
/// point (at t in [from, to], the worker's trip): the time between one
/// leaving the shared area and the other entering it. 0 when the rectangle
/// covers the worker's centre; nullopt when it covers no point the worker
/// passes. Exact: per pair of linear pieces the (tau, t) set is a convex
/// polygon (the affine preimage of the rectangle clipped to the pieces'
/// times) and |tau - t| is smallest at one of its vertices. `pieces` are the
/// body's (body_pieces); a disk stand-in among them (a box turning in place)
/// counts by its bounding square, which holds it (a PET no larger).
std::optional<double> box_post_encroachment(const Trajectory& worker,
                                            const std::vector<BodyPiece>& pieces, BodyPart part,
                                            double t0, double t1, double from, double to);

}  // namespace sitesim::planning::detail
