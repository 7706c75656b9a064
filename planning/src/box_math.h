#pragma once
// Private to the space-time code: the rounded rectangle {d : dist(d, B) < R}
// of a box core B (centred at the origin, unit heading h, half-length a along
// h, half-width b across it) — the set of worker-minus-body offsets that a
// box body forbids (docs/spacetime.md, "Box bodies"). It is the union of two
// open rectangles (B grown by R along and across h) and four open disks of
// radius R at B's corners; it is convex, so a line meets it in one interval.

#include "sitesim/planning/forbidden_region.h"
#include "sitesim/planning/machine.h"

#include "motion_pieces.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace sitesim::planning::detail {

struct BoxCore {
  Vec2 h{1.0, 0.0};  ///< unit heading
  double a = 0.0;    ///< half-length along h
  double b = 0.0;    ///< half-width across h
};

inline BoxCore core_of(const RegionPiece& p) { return {p.h, p.ha, p.hb}; }

/// d in the body frame: (along h, across h), across = d . perp(h), perp(h) = (-h.y, h.x).
inline Vec2 body_frame(const Vec2& h, const Vec2& d) {
  return {d.dot(h), h.x() * d.y() - h.y() * d.x()};
}

/// Squared distance from d to the core rectangle (0 inside).
inline double core_dist2(const BoxCore& k, const Vec2& d) {
  const Vec2 q = body_frame(k.h, d);
  const double dx = std::max(std::abs(q.x()) - k.a, 0.0), dy = std::max(std::abs(q.y()) - k.b, 0.0);
  return dx * dx + dy * dy;
}

/// The open interval of lambda where dist(d0 + lambda g, B) < R, nullopt when
/// empty; (-inf, inf) when g = 0 and d0 lies inside. Union of the chords of
/// the two grown rectangles (slab clipping) and the four corner disks (a
/// quadratic each); the set is convex, so the union is one interval.
inline std::optional<Interval> core_chord(const BoxCore& k, double R, const Vec2& d0,
                                          const Vec2& g) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const Vec2 q0 = body_frame(k.h, d0), qg = body_frame(k.h, g);
  double lo = kInf, hi = -kInf;
  auto slab = [&](double ex, double ey) {
    double l = -kInf, r = kInf;
    for (int c = 0; c < 2; ++c) {
      const double p = c ? q0.y() : q0.x(), v = c ? qg.y() : qg.x(), e = c ? ey : ex;
      if (v == 0.0) {
        if (!(std::abs(p) < e)) return;
        continue;
      }
      double t1 = (-e - p) / v, t2 = (e - p) / v;
      if (t1 > t2) std::swap(t1, t2);
      l = std::max(l, t1);
      r = std::min(r, t2);
    }
    if (l < r) lo = std::min(lo, l), hi = std::max(hi, r);
  };
  slab(k.a + R, k.b);
  slab(k.a, k.b + R);
  const double gg = qg.squaredNorm();
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      const Vec2 c0 = q0 - Vec2(sx * k.a, sy * k.b);
      if (gg == 0.0) {
        if (c0.squaredNorm() < R * R) lo = -kInf, hi = kInf;
        continue;
      }
      const double perp = c0.x() * qg.y() - c0.y() * qg.x();
      const double disc = R * R - perp * perp / gg;
      if (disc <= 0.0) continue;
      const double mid = -qg.dot(c0) / gg, half = std::sqrt(disc / gg);
      lo = std::min(lo, mid - half);
      hi = std::max(hi, mid + half);
    }
  }
  if (!(lo < hi)) return std::nullopt;
  return Interval{lo, hi};
}

/// The support function of the core, max over B of g . d.
inline double core_support(const BoxCore& k, const Vec2& g) {
  const Vec2 q = body_frame(k.h, g);
  return k.a * std::abs(q.x()) + k.b * std::abs(q.y());
}

/// A point of the rounded rectangle's closure extreme in direction g (g != 0).
inline Vec2 rounded_support_point(const BoxCore& k, double R, const Vec2& g) {
  const Vec2 q = body_frame(k.h, g);
  const Vec2 perp(-k.h.y(), k.h.x());
  const double sx = q.x() > 0.0 ? 1.0 : (q.x() < 0.0 ? -1.0 : 0.0);
  const double sy = q.y() > 0.0 ? 1.0 : (q.y() < 0.0 ? -1.0 : 0.0);
  return k.h * (sx * k.a) + perp * (sy * k.b) + g * (R / g.norm());
}

/// What a body forbids a worker centre: within R of its core (a disk: R =
/// r_worker + r_body + buffer about its centre; a box: R = r_worker + buffer
/// about its rectangle). `reach` bounds the distance from the body's
/// reference point to any forbidden offset (the pair indexes grow by it).
struct BodyShape {
  bool boxed = false;
  double R = 0.0;
  double ha = 0.0, hb = 0.0;
  double reach = 0.0;  ///< covers the reversing zone too
  /// The reversing zone (docs/spacetime.md, "Reversing"): a box of
  /// half-length zone_ha and half-width hb whose centre lies zone_offset
  /// along the heading from the reference point (negative: behind). 0: none.
  double zone_ha = 0.0;
  double zone_offset = 0.0;
};

/// An accelerating body's chord slack grows R (docs/spacetime.md,
/// "Accelerating bodies"): the true body lies within `slack` of the chord's.
inline BodyShape body_shape(const MovingBody& body, double worker_radius, double buffer) {
  BodyShape s;
  if (body.machine) {
    // An articulated part: a disk of its whole reach about the pivot, for the
    // pair filters only (its pieces come from body_pieces). A slice's
    // stand-in lies within its grow of the part, and forbids within
    // r_worker + buffer + grow of itself: two slice bounds.
    s.R = s.reach = worker_radius + buffer + body.machine->extent(body.part) +
                    2.0 * body.machine->slice_bound();
    return s;
  }
  if (!body.box) {
    s.R = s.reach = worker_radius + body.radius + buffer + body.slack;
    return s;
  }
  s.boxed = true;
  s.R = worker_radius + buffer + body.slack;
  s.ha = 0.5 * body.box->length;
  s.hb = 0.5 * body.box->width;
  s.reach = s.R + std::hypot(s.ha, s.hb);
  if (body.reversing_zone > 0.0) {
    s.zone_ha = 0.5 * body.reversing_zone;
    s.zone_offset = -(s.ha + s.zone_ha);
    s.reach = s.R + std::hypot(s.ha + body.reversing_zone, s.hb);
  }
  return s;
}

inline BodyShape body_shape(const MovingBody& body, const RegionQuery& q) {
  return body_shape(body, q.worker_radius, q.safety_buffer);
}

}  // namespace sitesim::planning::detail
