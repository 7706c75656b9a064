// Post-encroachment time for box bodies: the shared area is the set of
// points the worker's centre passes that the body's rectangle covers.
#include "box_pet.h"

#include "motion_pieces.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace sitesim::planning::detail {
namespace {

/// A convex polygon in the (tau, t) plane, clipped half-plane by half-plane.
/// A rectangle cut by 4 half-planes has at most 8 vertices.
struct Poly {
  std::array<Vec2, 12> v;
  int n = 0;
};

/// Keeps the part of `p` where alpha + beta . z <= c (Sutherland-Hodgman for one edge).
Poly clip(const Poly& p, double alpha, const Vec2& beta, double c) {
  Poly out;
  auto f = [&](const Vec2& z) { return alpha + beta.dot(z) - c; };
  for (int i = 0; i < p.n; ++i) {
    const Vec2& a = p.v[i];
    const Vec2& b = p.v[(i + 1) % p.n];
    const double fa = f(a), fb = f(b);
    if (fa <= 0.0) out.v[out.n++] = a;
    if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0))
      out.v[out.n++] = a + (b - a) * (fa / (fa - fb));
  }
  return out;
}

}  // namespace

std::optional<double> box_post_encroachment(const Trajectory& worker,
                                            const std::vector<BodyPiece>& pieces, BodyPart part,
                                            double t0, double t1, double from, double to) {
  const std::vector<MotionPiece> wp = motion_pieces(worker);
  std::optional<double> best;
  for (const MotionPiece& w : wp) {
    const double ta = std::max(w.ta, t0), tb = std::min(w.tb, t1);
    if (!(ta < tb)) continue;
    for (const BodyPiece& bp : pieces) {
      if (bp.part != part) continue;
      const MotionPiece& b = bp.mp;
      const double sa = std::max(b.ta, from), sb = std::min(b.tb, to);
      if (!(sa < sb)) continue;
      const double ha = bp.boxed() ? bp.ha : bp.radius, hb = bp.boxed() ? bp.hb : bp.radius;
      // d(tau, t) = worker(tau) - centre(t) = d0 + w.w (tau - ta) - b.w (t - sa).
      auto at = [](const MotionPiece& m, double t) {
        return m.w.isZero() ? m.pa : Vec2(m.pa + m.w * (t - m.ta));
      };
      const Vec2 d0 = at(w, ta) - at(b, sa);
      const Vec2 h = bp.h, perp(-h.y(), h.x());
      Poly poly;
      poly.v[0] = Vec2(ta, sa), poly.v[1] = Vec2(tb, sa), poly.v[2] = Vec2(tb, sb),
      poly.v[3] = Vec2(ta, sb);
      poly.n = 4;
      for (const auto& [axis, half] : {std::pair(h, ha), std::pair(perp, hb)}) {
        // q(tau, t) = axis . d = alpha + beta . (tau, t); |q| <= half.
        const Vec2 beta(axis.dot(w.w), -axis.dot(b.w));
        const double alpha = axis.dot(d0) - beta.x() * ta - beta.y() * sa;
        poly = clip(poly, alpha, beta, half);
        poly = clip(poly, -alpha, -beta, half);
      }
      if (poly.n == 0) continue;
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (int i = 0; i < poly.n; ++i) {
        const double g = poly.v[i].x() - poly.v[i].y();
        lo = std::min(lo, g), hi = std::max(hi, g);
      }
      const double gap = lo <= 0.0 && hi >= 0.0 ? 0.0 : std::min(std::abs(lo), std::abs(hi));
      if (!best || gap < *best) best = gap;
    }
  }
  return best;
}

}  // namespace sitesim::planning::detail
