// Closed-form extremes of linear functionals over one forbidden-region piece:
// the closure of {|e + u s - w t| <= R} intersected with a convex clip polygon.
#include "sitesim/planning/forbidden_region.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sitesim::planning {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// d(s, t) of the piece.
Vec2 rel(const RegionPiece& p, const Vec2& z) { return p.e + p.u * z.x() - p.w * z.y(); }

bool in_closure(const RegionPiece& p, const Vec2& z) {
  return rel(p, z).squaredNorm() <= p.R * p.R * (1.0 + 1e-12);
}

/// Sutherland-Hodgman: keeps the part of a convex polygon with n . z <= c.
std::vector<Vec2> clip_halfplane(const std::vector<Vec2>& poly, const Vec2& n, double c) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    const double fa = n.dot(a) - c;
    const double fb = n.dot(b) - c;
    if (fa <= 0.0) out.push_back(a);
    if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0)) out.push_back(a + (b - a) * (fa / (fa - fb)));
  }
  return out;
}

bool in_convex(const std::vector<Vec2>& poly, const Vec2& z) {
  const double scale = 1e-9 * (1.0 + z.cwiseAbs().maxCoeff());
  for (std::size_t i = 0; i < poly.size(); ++i) {
    if (cross(poly[i], poly[(i + 1) % poly.size()], z) < -scale) return false;
  }
  return true;
}

/// Support point of the ellipse |J (z - z0)| <= R in direction n, J = [u, -w];
/// nullopt when the conic is degenerate (parallel motion: cross(u, w) = 0).
std::optional<Vec2> ellipse_support(const RegionPiece& p, const Vec2& n) {
  Eigen::Matrix2d J;
  J.col(0) = p.u;
  J.col(1) = -p.w;
  if (std::abs(J.determinant()) <= 1e-9 * p.w.norm()) return std::nullopt;
  const Eigen::Matrix2d Jinv = J.inverse();
  const Vec2 z0 = -Jinv * p.e;
  const Vec2 g = Jinv.transpose() * n;
  if (g.norm() == 0.0) return z0;
  return Vec2(z0 + Jinv * (g * (p.R / g.norm())));
}

/// Max of n . z over closure(E) within a bounded convex polygon.
std::optional<double> max_over_polygon(const RegionPiece& p, const std::vector<Vec2>& poly,
                                       const Vec2& n) {
  if (poly.size() < 3) return std::nullopt;
  double best = -kInf;
  bool any = false;
  auto take = [&](const Vec2& z) { best = std::max(best, n.dot(z)); any = true; };
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    if (in_closure(p, a)) take(a);
    const Vec2 d0 = rel(p, a);
    const Vec2 g = rel(p, b) - d0;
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
  if (auto z = ellipse_support(p, n); z && in_convex(poly, *z)) take(*z);
  if (!any) return std::nullopt;
  return best;
}

std::vector<Vec2> rect(double s0, double s1, double t0, double t1) {
  return {Vec2(s0, t0), Vec2(s1, t0), Vec2(s1, t1), Vec2(s0, t1)};
}

/// The parked piece's s band |e + u s| < R within [s0, s1].
std::optional<Interval> parked_band(const RegionPiece& p) {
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

std::optional<double> piece_max(const RegionPiece& p, double a, double b) {
  if (p.parked()) {
    auto band = parked_band(p);
    if (!band) return std::nullopt;
    const double t_part = b > 0.0 ? b * p.t1 : (b < 0.0 ? b * p.t0 : 0.0);
    if (std::isinf(t_part)) return kInf;
    return std::max(a * band->lo, a * band->hi) + t_part;
  }
  return max_over_polygon(p, rect(p.s0, p.s1, p.t0, p.t1), Vec2(a, b));
}

std::optional<Interval> band_projection(const RegionPiece& p, double v, double c_lo,
                                        double c_hi) {
  if (p.parked()) {
    auto band = parked_band(p);
    if (!band) return std::nullopt;
    // t in [t0, t1] meets [c_lo + s/v, c_hi + s/v] iff v (t0 - c_hi) <= s <= v (t1 - c_lo).
    const Interval out{std::max(band->lo, v * (p.t0 - c_hi)), std::min(band->hi, v * (p.t1 - c_lo))};
    if (out.lo >= out.hi) return std::nullopt;
    return out;
  }
  std::vector<Vec2> poly = rect(p.s0, p.s1, p.t0, p.t1);
  // t - s/v <= c_hi and -(t - s/v) <= -c_lo.
  poly = clip_halfplane(poly, Vec2(-1.0 / v, 1.0), c_hi);
  poly = clip_halfplane(poly, Vec2(1.0 / v, -1.0), -c_lo);
  auto hi = max_over_polygon(p, poly, Vec2(1.0, 0.0));
  auto lo = max_over_polygon(p, poly, Vec2(-1.0, 0.0));
  if (!hi || !lo || -*lo >= *hi) return std::nullopt;
  return Interval{-*lo, *hi};
}

}  // namespace sitesim::planning
