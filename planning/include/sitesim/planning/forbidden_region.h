#pragma once
/// Forbidden regions in the (s, t) plane of a worker path (paper III.B).
///
/// For a worker path segment (s in [s0, s1]) and one linear motion piece of a
/// disk body (t in [t0, t1]), the relative position worker - body is affine in
/// (s, t): d(s, t) = e + u s - w t, with u the segment's unit direction and w
/// the body's velocity. The forbidden set |d| < R (R = r_worker + r_body +
/// buffer) is the interior of a conic whose discriminant is -4 cross(u, w)^2
/// (paper: -4(a v_y - b v_x)^2): an ellipse, degenerating to a strip when the
/// body is parked (w = 0, a band of s for all t) or moves parallel to the
/// segment (a slanted band). Each `RegionPiece` is that set clipped to the
/// rectangle [s0, s1] x [t0, t1]; everything here is closed form, no sampling.
///
/// A box body (docs/spacetime.md, "Box bodies") is the same affine preimage of
/// a rounded rectangle instead of a disk: the points within R of its core, the
/// rectangle of half-length `ha` along the unit heading `h` and half-width `hb`
/// across it (R = r_worker + buffer). A disk is the core ha = hb = 0. The
/// preimage is convex, bounded by segments (the images of the box's sides) and
/// elliptic arcs (the images of its rounded corners).

#include "sitesim/planning/body_part.h"
#include "sitesim/planning/moving_body.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace sitesim::planning {

/// An interval of a real parameter; open or closed is stated where it is used.
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

/// An axis-aligned box in the (s, t) plane: s in length units, t in seconds.
struct StBox {
  double s_min = 0.0;
  double s_max = 0.0;
  double t_min = 0.0;
  double t_max = 0.0;
};

/// One exact piece: worker segment `segment` x motion piece `piece` of body `body`.
/// Invariants: s0 < s1; t0 < t1 (t0 may be -inf and t1 +inf for a body parked
/// before its first / after its last knot, where w = 0); the piece is non-empty.
struct RegionPiece {
  std::size_t body = 0;     ///< index into the bodies given to forbidden_regions
  std::size_t segment = 0;  ///< worker path segment index
  std::size_t piece = 0;    ///< body motion piece index (0 = parked before the first knot)
  double s0 = 0.0, s1 = 0.0;
  double t0 = 0.0, t1 = 0.0;
  Vec2 e{0.0, 0.0};  ///< d(s, t) = e + u s - w t (length units)
  Vec2 u{1.0, 0.0};  ///< unit direction of the worker segment
  Vec2 w{0.0, 0.0};  ///< body velocity (length/s)
  double R = 0.0;    ///< combined radius r_worker + r_body + buffer (> 0); a box: r_worker + buffer
  Vec2 h{1.0, 0.0};  ///< a box's unit heading (its long axis)
  double ha = 0.0;   ///< a box's half-length along h (0 for a disk)
  double hb = 0.0;   ///< a box's half-width across h (0 for a disk)
  StBox box;         ///< bounding box of the piece (the paper's quadrilateral)
  /// The part of the body: its footprint, (a reversing box) the zone behind
  /// it, whose piece has the zone's centre in `e` and its half-length in
  /// `ha`, or a machine's part (body_part.h).
  BodyPart part = BodyPart::body;

  /// True when the body parks (w = 0): the piece is a vertical band of s.
  bool parked() const;
  /// True for a box core (ha or hb > 0), false for a disk.
  bool boxed() const { return ha > 0.0 || hb > 0.0; }
  /// The closed chord at s: the open chord of the set grown by a relative
  /// 1e-9 of its size, so never smaller than the closure (a box's sides map to
  /// vertical edges, where the open chord at the s-range's end is empty).
  std::optional<Interval> closure_t_interval(double s) const;
  /// True when (s, t) lies in the open forbidden set of this piece.
  bool contains(double s, double t) const;
  /// The open interval of t blocked at arc length s (clipped to [t0, t1]), if any.
  std::optional<Interval> t_interval(double s) const;
  /// Along the line (s, t) = (sa, ta) + lambda (ds, dt): the open lambda
  /// interval inside the piece (clipped to its rectangle), if any.
  std::optional<Interval> line_interval(double sa, double ta, double ds, double dt) const;
};

/// What the regions are computed for.
struct RegionQuery {
  double worker_radius = 0.5;  ///< length units, > 0
  double safety_buffer = 0.0;  ///< length units, >= 0
  double worker_speed =
      1.0;              ///< length/s, > 0: segment j is never reached before depart + s_j / speed
  double depart = 0.0;  ///< s
  double horizon = 1e300;  ///< s: body pieces that start after it are ignored
};

/// All non-empty pieces, in (body, segment, piece, part) order. Pairs that cannot
/// interact are skipped through a 3-D R-tree over (x, y, t) boxes: a worker
/// segment's box grown by R and spanning [depart + s_j / speed, horizon]
/// against each body piece's swept box and time window (no all-pairs loop).
std::vector<RegionPiece> forbidden_regions(const WorkerPath& path,
                                           const std::vector<MovingBody>& bodies,
                                           const RegionQuery& query);

/// The exact piece for worker segment j and the body motion from (ta, pa) with
/// velocity w over [ta, tb], or nullopt when it is empty. Exposed for tests.
std::optional<RegionPiece> make_piece(const WorkerPath& path, std::size_t j, const Vec2& pa,
                                      const Vec2& w, double ta, double tb, double R);

/// make_piece for a box core: heading h (unit), half-length ha, half-width hb;
/// R is then r_worker + buffer.
std::optional<RegionPiece> make_piece(const WorkerPath& path, std::size_t j, const Vec2& pa,
                                      const Vec2& w, double ta, double tb, double R, const Vec2& h,
                                      double ha, double hb);

/// A point of the closed piece where a*s + b*t is largest (nullopt when the
/// piece is empty or the maximum is unbounded); same candidates as piece_max.
std::optional<Vec2> piece_argmax(const RegionPiece& piece, double a, double b);

/// The extreme max over the closed piece of a*s + b*t (nullopt when the
/// piece is empty; +inf when unbounded). Exact: candidates are clip-polygon
/// vertices, clip-edge/conic intersections and the ellipse's support point.
std::optional<double> piece_max(const RegionPiece& piece, double a, double b);

/// [min, max] over the closed piece of a*s + b*t in one pass (same candidates
/// as piece_max); nullopt when empty, infinite ends when unbounded.
std::optional<Interval> piece_range(const RegionPiece& piece, double a, double b);

/// A connected forbidden region of one body as its (s, t) bounding box.
struct RegionComponent {
  std::size_t body = 0;
  StBox box;
};

/// Pieces of the same body merged into components: two pieces join when their
/// bounding boxes overlap or touch (a slight over-merge of true connectivity
/// when two ellipses' boxes overlap but the ellipses do not). Sorted by body,
/// then s_min, then t_min.
std::vector<RegionComponent> merge_regions(const std::vector<RegionPiece>& pieces);

}  // namespace sitesim::planning
