// Closed-form extremes of linear functionals over one forbidden-region piece:
// the closure of {|e + u s - w t| <= R} (a box: {dist(e + u s - w t, core) <= R})
// intersected with a convex clip polygon.
#include "sitesim/planning/forbidden_region.h"

#include "box_math.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace sitesim::planning {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// d(s, t) of the piece.
Vec2 rel(const RegionPiece& p, const Vec2& z) { return p.e + p.u * z.x() - p.w * z.y(); }

bool in_closure(const RegionPiece& p, const Vec2& z) {
  if (p.boxed())
    return detail::core_dist2(detail::core_of(p), rel(p, z)) <= p.R * p.R * (1.0 + 1e-12);
  return rel(p, z).squaredNorm() <= p.R * p.R * (1.0 + 1e-12);
}

/// A convex clip polygon (today the piece's rectangle), in fixed storage:
/// this runs for every piece of every trip.
struct Poly {
  std::array<Vec2, 8> v;
  int n = 0;
};

Poly rect(double s0, double s1, double t0, double t1) {
  Poly p;
  p.v[0] = Vec2(s0, t0), p.v[1] = Vec2(s1, t0), p.v[2] = Vec2(s1, t1), p.v[3] = Vec2(s0, t1);
  p.n = 4;
  return p;
}

bool in_convex(const Poly& poly, const Vec2& z) {
  const double scale = 1e-9 * (1.0 + z.cwiseAbs().maxCoeff());
  for (int i = 0; i < poly.n; ++i) {
    if (cross(poly.v[i], poly.v[(i + 1) % poly.n], z) < -scale) return false;
  }
  return true;
}

/// Support points of the ellipse |J (z - z0)| <= R in directions +n and -n,
/// J = [u, -w]; nullopt when the conic is degenerate (parallel motion: cross(u, w) = 0).
std::optional<std::pair<Vec2, Vec2>> ellipse_support(const RegionPiece& p, const Vec2& n) {
  const double det = -p.u.x() * p.w.y() + p.w.x() * p.u.y();  // det [u, -w]
  if (std::abs(det) <= 1e-9 * p.w.norm()) return std::nullopt;
  // J^-1 = [[-w.y, w.x], [-u.y, u.x]] / det.
  Eigen::Matrix2d Jinv;
  Jinv << -p.w.y() / det, p.w.x() / det, -p.u.y() / det, p.u.x() / det;
  const Vec2 z0 = -Jinv * p.e;
  const Vec2 g = Jinv.transpose() * n;
  if (g.norm() == 0.0) return std::make_pair(z0, z0);
  if (p.boxed()) {
    // n . z = g . (d - e) with d = J z + e: the rounded rectangle's support points.
    const detail::BoxCore k = detail::core_of(p);
    const Vec2 hi = detail::rounded_support_point(k, p.R, g),
               lo = detail::rounded_support_point(k, p.R, -g);
    return std::make_pair(Vec2(Jinv * (hi - p.e)), Vec2(Jinv * (lo - p.e)));
  }
  const Vec2 off = Jinv * (g * (p.R / g.norm()));
  return std::make_pair(Vec2(z0 + off), Vec2(z0 - off));
}

/// Min and max of n . z over closure(E) within a bounded convex polygon (one
/// pass: both share the vertex and edge candidates); `argmax` gets a point
/// where the max is reached.
std::optional<Interval> extremes_over_polygon(const RegionPiece& p, const Poly& poly, const Vec2& n,
                                              Vec2* argmax = nullptr) {
  if (poly.n < 3) return std::nullopt;
  Interval out{kInf, -kInf};
  auto take = [&](const Vec2& z) {
    const double x = n.dot(z);
    out.lo = std::min(out.lo, x);
    if (x > out.hi && argmax) *argmax = z;
    out.hi = std::max(out.hi, x);
  };
  for (int i = 0; i < poly.n; ++i) {
    const Vec2& a = poly.v[i];
    const Vec2& b = poly.v[(i + 1) % poly.n];
    if (in_closure(p, a)) take(a);
    const Vec2 d0 = rel(p, a);
    const Vec2 g = rel(p, b) - d0;
    if (p.boxed()) {
      // Where the edge crosses the rounded rectangle's boundary (segment or arc).
      if (auto c = detail::core_chord(detail::core_of(p), p.R, d0, g)) {
        for (double lam : {c->lo, c->hi}) {
          if (lam >= 0.0 && lam <= 1.0) take(a + (b - a) * lam);
        }
      }
      continue;
    }
    const double gg = g.squaredNorm();
    if (gg <= 0.0) continue;
    const double mid = -g.dot(d0) / gg;
    const double perp = (d0.x() * g.y() - d0.y() * g.x());
    const double disc = p.R * p.R - perp * perp / gg;
    if (disc < 0.0) continue;
    const double half = std::sqrt(disc / gg);
    for (double lam : {mid - half, mid + half}) {
      if (lam >= 0.0 && lam <= 1.0) take(a + (b - a) * lam);
    }
  }
  if (auto z = ellipse_support(p, n)) {
    if (in_convex(poly, z->first)) take(z->first);
    if (in_convex(poly, z->second)) take(z->second);
  }
  if (out.lo > out.hi) return std::nullopt;
  return out;
}

/// The parked piece's s band |e + u s| < R within [s0, s1].
std::optional<Interval> parked_band(const RegionPiece& p) {
  if (p.boxed()) {
    auto c = detail::core_chord(detail::core_of(p), p.R, p.e, p.u);
    if (!c) return std::nullopt;
    const Interval band{std::max(p.s0, c->lo), std::min(p.s1, c->hi)};
    if (band.lo >= band.hi) return std::nullopt;
    return band;
  }
  const double mid = -p.e.dot(p.u);
  const double perp = p.e.x() * p.u.y() - p.e.y() * p.u.x();
  const double disc = p.R * p.R - perp * perp;
  if (disc <= 0.0) return std::nullopt;
  const double half = std::sqrt(disc);
  const Interval band{std::max(p.s0, mid - half), std::min(p.s1, mid + half)};
  if (band.lo >= band.hi) return std::nullopt;
  return band;
}

}  // namespace

std::optional<Interval> piece_range(const RegionPiece& p, double a, double b) {
  if (p.parked()) {
    auto band = parked_band(p);
    if (!band) return std::nullopt;
    const double t_lo = b > 0.0 ? b * p.t0 : (b < 0.0 ? b * p.t1 : 0.0);
    const double t_hi = b > 0.0 ? b * p.t1 : (b < 0.0 ? b * p.t0 : 0.0);
    return Interval{std::min(a * band->lo, a * band->hi) + t_lo,
                    std::max(a * band->lo, a * band->hi) + t_hi};
  }
  return extremes_over_polygon(p, rect(p.s0, p.s1, p.t0, p.t1), Vec2(a, b));
}

std::optional<Vec2> piece_argmax(const RegionPiece& p, double a, double b) {
  if (p.parked()) {
    auto band = parked_band(p);
    if (!band || (b > 0.0 && !std::isfinite(p.t1)) || (b < 0.0 && !std::isfinite(p.t0)))
      return std::nullopt;
    return Vec2(a >= 0.0 ? band->hi : band->lo, b > 0.0 ? p.t1 : p.t0);
  }
  Vec2 z;
  if (!extremes_over_polygon(p, rect(p.s0, p.s1, p.t0, p.t1), Vec2(a, b), &z)) return std::nullopt;
  return z;
}

std::optional<double> piece_max(const RegionPiece& p, double a, double b) {
  auto range = piece_range(p, a, b);
  if (!range) return std::nullopt;
  return range->hi;
}

}  // namespace sitesim::planning
