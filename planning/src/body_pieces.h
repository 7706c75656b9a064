#pragma once
// Private to the space-time code: a body's motion as linear pieces, each with
// the shape it has on that piece (a rounded rectangle: a core rectangle grown
// by R). A disk or box body has the same shape on each of its motion pieces;
// an articulated machine's part is a translating stand-in per certified time
// slice (docs/spacetime.md, "Articulated machines"). forbidden_regions,
// RegionIndex and the safety evaluation read bodies through this one list.

#include "box_math.h"
#include "motion_pieces.h"

#include "sitesim/planning/safety.h"

#include <vector>

namespace sitesim::planning::detail {

struct BodyPiece {
  MotionPiece mp;
  Vec2 h{1.0, 0.0};  ///< unit heading of the core
  double ha = 0.0;   ///< core half-length along h (0: a disk)
  double hb = 0.0;   ///< core half-width across h
  double R = 0.0;  ///< forbidden within R of the core: r_worker + buffer (+ a disk's radius) + grow
  double radius =
      0.0;  ///< of R, the part's own radius (a disk part, a box turning in place; 0 otherwise)
  double grow = 0.0;   ///< of R, the slice's certified bound (0 for ordinary bodies)
  double reach = 0.0;  ///< R + the core's half-diagonal: the pair indexes grow by it
  /// Which part: a box reversing gives, for each piece it drives backwards,
  /// its body's piece and then its reversing zone's (mp: the zone's centre,
  /// rigidly attached behind the rear: docs/spacetime.md, "Reversing").
  BodyPart part = BodyPart::body;
  bool boxed() const { return ha > 0.0 || hb > 0.0; }
  BoxCore core() const { return {h, ha, hb}; }
};

/// The pieces of `body` in time order (index = RegionPiece::piece; a
/// reversing zone's piece follows its body's, over the same times). For a
/// machine part, the slices cover [max(first knot, t_lo), min(last knot,
/// t_hi)] and a disk of its whole reach about the pivot stands before and
/// after (conservative where the slices are not built). A disk body's list
/// may end after its first piece starting after `t_stop` (a prefix: the
/// indices are those of the whole list), for a caller that never reads later
/// pieces: a trajectory planned far beyond the window costs what the window
/// holds.
std::vector<BodyPiece> body_pieces(const MovingBody& body, double worker_radius, double buffer,
                                   double t_lo = -kBigTime, double t_hi = kBigTime,
                                   double t_stop = kBigTime);

/// evaluate_safety's per-body step for a machine part: conflicts against its
/// slices (each grown by its bound), the separation a lower bound on the
/// distance to the part (the distance to the slice's pose, from FCL, minus
/// the slice's grow).
void evaluate_machine_part(const Trajectory& worker, double worker_radius, const MovingBody& body,
                           double buffer, std::size_t index, SafetyReport& out, bool summaries);

}  // namespace sitesim::planning::detail
