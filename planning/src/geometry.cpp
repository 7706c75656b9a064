#include "sitesim/planning/geometry.h"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sitesim::planning {
namespace {

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint, false /*ccw*/, false /*open*/>;

BPolygon to_boost(const Polygon& poly) {
  BPolygon out;
  for (const Vec2& p : counter_clockwise(poly)) out.outer().emplace_back(p.x(), p.y());
  return out;
}

double clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

// 1 when c is on the left of a->b, -1 on the right, 0 collinear (exact for
// the doubles given: the cross product's sign is computed with a relative
// error bound, and collinearity is decided within that bound).
int orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double l = (b.x() - a.x()) * (c.y() - a.y());
  const double r = (b.y() - a.y()) * (c.x() - a.x());
  const double det = l - r;
  const double bound = 4.0 * std::numeric_limits<double>::epsilon() * (std::abs(l) + std::abs(r));
  if (det > bound) return 1;
  if (det < -bound) return -1;
  return 0;
}

bool on_segment(const Vec2& p, const Segment& s) {
  return std::min(s.a.x(), s.b.x()) <= p.x() && p.x() <= std::max(s.a.x(), s.b.x()) &&
         std::min(s.a.y(), s.b.y()) <= p.y() && p.y() <= std::max(s.a.y(), s.b.y());
}

}  // namespace

double cross(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

double signed_area(const Polygon& poly) {
  double twice = 0.0;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
    const Vec2& p = poly[i];
    const Vec2& q = poly[(i + 1) % n];
    twice += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * twice;
}

Polygon counter_clockwise(Polygon poly) {
  if (signed_area(poly) < 0.0) std::reverse(poly.begin(), poly.end());
  return poly;
}

Vec2 closest_point(const Vec2& p, const Segment& s) {
  const Vec2 d = s.b - s.a;
  const double len2 = d.squaredNorm();
  if (len2 == 0.0) return s.a;
  return s.a + clamp01((p - s.a).dot(d) / len2) * d;
}

double distance(const Vec2& p, const Segment& s) { return (p - closest_point(p, s)).norm(); }

bool intersects(const Segment& s, const Segment& t) {
  const int o1 = orientation(s.a, s.b, t.a);
  const int o2 = orientation(s.a, s.b, t.b);
  const int o3 = orientation(t.a, t.b, s.a);
  const int o4 = orientation(t.a, t.b, s.b);
  // A proper crossing needs strict sides. An endpoint called collinear (within
  // the rounding bound) touches only when it also lies on the other segment:
  // for nearly collinear segments the four tests need not agree, and "one
  // collinear, one not" must not count as a crossing of disjoint pieces.
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  if (o1 == 0 && on_segment(t.a, s)) return true;
  if (o2 == 0 && on_segment(t.b, s)) return true;
  if (o3 == 0 && on_segment(s.a, t)) return true;
  if (o4 == 0 && on_segment(s.b, t)) return true;
  return false;
}

double distance(const Segment& s, const Segment& t) {
  if (intersects(s, t)) return 0.0;
  return std::min({distance(s.a, t), distance(s.b, t), distance(t.a, s), distance(t.b, s)});
}

std::vector<Segment> edges(const Polygon& poly) {
  std::vector<Segment> out;
  out.reserve(poly.size());
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) out.push_back({poly[i], poly[(i + 1) % n]});
  return out;
}

Side locate(const Vec2& p, const Polygon& poly, double tol) {
  bool inside = false;
  for (std::size_t i = 0, n = poly.size(), j = n - 1; i < n; j = i++) {
    const Vec2& a = poly[j];
    const Vec2& b = poly[i];
    if (distance(p, Segment{a, b}) <= tol) return Side::boundary;
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside ? Side::inside : Side::outside;
}

double boundary_distance(const Vec2& p, const Polygon& poly) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& e : edges(poly)) best = std::min(best, distance(p, e));
  return best;
}

double boundary_distance(const Segment& s, const Polygon& poly) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& e : edges(poly)) best = std::min(best, distance(s, e));
  return best;
}

bool crosses_interior(const Segment& s, const Polygon& poly) {
  // Split s at every point where it meets the boundary; s enters the
  // interior exactly when the midpoint of some piece is strictly inside.
  const Vec2 d = s.b - s.a;
  std::vector<double> cuts{0.0, 1.0};
  for (const Segment& e : edges(poly)) {
    const Vec2 f = e.b - e.a;
    const double denom = d.x() * f.y() - d.y() * f.x();
    const Vec2 w = e.a - s.a;
    if (denom != 0.0) {
      const double u = (w.x() * f.y() - w.y() * f.x()) / denom;
      if (u > 0.0 && u < 1.0) cuts.push_back(u);
    }
    // Edge endpoints lying on s (covers collinear overlaps and vertex touches).
    const double len2 = d.squaredNorm();
    if (len2 > 0.0) {
      for (const Vec2& q : {e.a, e.b}) {
        const double u = (q - s.a).dot(d) / len2;
        if (u > 0.0 && u < 1.0) cuts.push_back(u);
      }
    }
  }
  std::sort(cuts.begin(), cuts.end());
  if (d.squaredNorm() == 0.0) return locate(s.a, poly) == Side::inside;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (cuts[i + 1] - cuts[i] <= 1e-12) continue;
    const Vec2 mid = s.a + 0.5 * (cuts[i] + cuts[i + 1]) * d;
    if (locate(mid, poly, 1e-9) == Side::inside) return true;
  }
  return false;
}

std::optional<std::string> simple_polygon_defect(const Polygon& poly) {
  std::vector<Vec2> distinct;
  for (const Vec2& p : poly) {
    if (std::none_of(distinct.begin(), distinct.end(), [&](const Vec2& q) { return q == p; }))
      distinct.push_back(p);
  }
  if (distinct.size() < 3) {
    return "needs at least 3 distinct points (got " + std::to_string(distinct.size()) + ")";
  }
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
    if (poly[i] == poly[(i + 1) % n]) {
      return "has a repeated consecutive point at index " + std::to_string((i + 1) % n);
    }
  }
  const std::vector<Segment> es = edges(poly);
  const std::size_t n = es.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool adjacent = (j == i + 1) || (i == 0 && j == n - 1);
      if (adjacent) {
        // Adjacent edges share one vertex; they must not fold back onto each other.
        const Vec2& shared = (j == i + 1) ? es[i].b : es[i].a;
        const Vec2& p = (j == i + 1) ? es[i].a : es[i].b;
        const Vec2& q = (j == i + 1) ? es[j].b : es[j].a;
        if (orientation(p, shared, q) == 0 && (p - shared).dot(q - shared) > 0.0) {
          std::ostringstream m;
          m << "folds back on itself at vertex " << ((j == i + 1) ? j : 0);
          return m.str();
        }
        continue;
      }
      if (intersects(es[i], es[j])) {
        std::ostringstream m;
        m << "is self-intersecting: edge " << i << " crosses edge " << j;
        return m.str();
      }
    }
  }
  if (std::abs(signed_area(poly)) <= 1e-12) return std::string("has zero area (all points collinear)");
  return std::nullopt;
}

bool covered_by(const Segment& s, const Polygon& poly) {
  bg::model::linestring<BPoint> line{{s.a.x(), s.a.y()}, {s.b.x(), s.b.y()}};
  if (s.a == s.b) return locate(s.a, poly) != Side::outside;
  return bg::covered_by(line, to_boost(poly));
}

bool within(const Polygon& inner, const Polygon& outer) {
  return bg::covered_by(to_boost(inner), to_boost(outer));
}

bool interiors_overlap(const Polygon& a, const Polygon& b) {
  std::vector<BPolygon> out;
  bg::intersection(to_boost(a), to_boost(b), out);
  double area = 0.0;
  for (const BPolygon& p : out) area += bg::area(p);
  return area > 1e-9;
}

Polygon convex_hull(const Polygon& points) {
  bg::model::multi_point<BPoint> mp;
  for (const Vec2& p : points) mp.emplace_back(p.x(), p.y());
  BPolygon hull;
  bg::convex_hull(mp, hull);
  Polygon out;
  for (const BPoint& p : hull.outer()) out.emplace_back(p.x(), p.y());
  if (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return counter_clockwise(out);
}

}  // namespace sitesim::planning
