#include "sitesim/planning/geometry.h"

#include "segment_cuts.h"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <algorithm>
#include <cmath>
#include <set>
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
  for (const Segment& e : edges(poly)) detail::add_segment_cuts(s, e, cuts);
  std::sort(cuts.begin(), cuts.end());
  if (d.squaredNorm() == 0.0) return locate(s.a, poly) == Side::inside;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (cuts[i + 1] - cuts[i] <= 1e-12) continue;
    const Vec2 mid = s.a + 0.5 * (cuts[i] + cuts[i + 1]) * d;
    if (locate(mid, poly, 1e-9) == Side::inside) return true;
  }
  return false;
}

namespace {

bool lex_less(const Vec2& a, const Vec2& b) {
  return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
}

std::string crossing(std::size_t i, std::size_t j) {
  return "is self-intersecting: edge " + std::to_string(std::min(i, j)) + " crosses edge " +
         std::to_string(std::max(i, j));
}

// A vertex that occurs twice (not consecutively): the edges leaving both copies touch.
std::optional<std::string> repeated_vertex(const Polygon& poly) {
  std::vector<std::size_t> order(poly.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return lex_less(poly[a], poly[b]) || (poly[a] == poly[b] && a < b);
  });
  for (std::size_t k = 0; k + 1 < order.size(); ++k)
    if (poly[order[k]] == poly[order[k + 1]]) return crossing(order[k], order[k + 1]);
  return std::nullopt;
}

std::size_t distinct_points(const Polygon& poly) {
  std::vector<Vec2> pts(poly.begin(), poly.end());
  std::sort(pts.begin(), pts.end(), lex_less);
  return static_cast<std::size_t>(std::unique(pts.begin(), pts.end()) - pts.begin());
}

// Adjacent edges share one vertex; they must not fold back onto each other.
std::optional<std::string> fold_back(const Polygon& poly) {
  for (std::size_t k = 0, n = poly.size(); k < n; ++k) {
    const Vec2& p = poly[(k + n - 1) % n];
    const Vec2& q = poly[(k + 1) % n];
    if (orientation(p, poly[k], q) == 0 && (p - poly[k]).dot(q - poly[k]) > 0.0)
      return "folds back on itself at vertex " + std::to_string(k);
  }
  return std::nullopt;
}

// Shamos-Hoey sweep: some two non-adjacent edges share a point exactly when
// two of them do that are neighbours in the sweep order at some event, so
// O(n log n) instead of testing all pairs. Needs distinct vertices and no
// fold-back (adjacent edges then share only their common vertex).
class EdgeSweep {
 public:
  explicit EdgeSweep(const Polygon& poly) : n_(poly.size()) {
    for (std::size_t i = 0; i < n_; ++i) {
      const Vec2& a = poly[i];
      const Vec2& b = poly[(i + 1) % n_];
      edges_.push_back(lex_less(a, b) ? Segment{a, b} : Segment{b, a});
      given_.push_back({a, b});
    }
  }
  std::optional<std::pair<std::size_t, std::size_t>> first_crossing() {
    struct Event {
      Vec2 at;
      bool insert;
      std::size_t edge;
    };
    std::vector<Event> events;
    for (std::size_t i = 0; i < n_; ++i) {
      events.push_back({edges_[i].a, true, i});
      events.push_back({edges_[i].b, false, i});
    }
    std::sort(events.begin(), events.end(), [](const Event& x, const Event& y) {
      if (x.at != y.at) return lex_less(x.at, y.at);
      if (x.insert != y.insert) return !x.insert;  // removals first
      return x.edge < y.edge;
    });
    Active active(Below{&edges_});
    std::vector<Active::iterator> where(n_);
    std::vector<char> placed(n_, 0);
    for (const Event& ev : events) {
      if (ev.insert) {
        auto [it, fresh] = active.insert(ev.edge);
        if (!fresh) {  // collinear with an active edge: they overlap unless rounding hid a gap
          if (hit(ev.edge, *it)) return std::pair{ev.edge, *it};
          continue;
        }
        where[ev.edge] = it;
        placed[ev.edge] = 1;
        if (it != active.begin() && hit(*std::prev(it), ev.edge))
          return std::pair{*std::prev(it), ev.edge};
        if (std::next(it) != active.end() && hit(*std::next(it), ev.edge))
          return std::pair{*std::next(it), ev.edge};
      } else {
        if (!placed[ev.edge]) continue;
        auto next = active.erase(where[ev.edge]);
        if (next != active.begin() && next != active.end() && hit(*std::prev(next), *next))
          return std::pair{*std::prev(next), *next};
      }
    }
    return std::nullopt;
  }

 private:
  // Strict order of two edges active at the same sweep position: `a` below `b`.
  struct Below {
    const std::vector<Segment>* e;
    bool operator()(std::size_t a, std::size_t b) const {
      if (a == b) return false;
      const Segment& s = (*e)[a];
      const Segment& t = (*e)[b];
      if (!lex_less(t.a, s.a)) {
        int o = orientation(s.a, s.b, t.a);
        if (o == 0) o = orientation(s.a, s.b, t.b);
        return o > 0;
      }
      int o = orientation(t.a, t.b, s.a);
      if (o == 0) o = orientation(t.a, t.b, s.b);
      return o < 0;
    }
  };
  using Active = std::set<std::size_t, Below>;
  bool adjacent(std::size_t i, std::size_t j) const {
    return (i + 1) % n_ == j || (j + 1) % n_ == i;
  }
  // On the edges as the polygon gives them: intersects() rounds near-collinear
  // cases by its operands' order, and every other caller (and the all-pairs
  // reference) sees the edges that way.
  bool hit(std::size_t i, std::size_t j) const {
    return !adjacent(i, j) && intersects(given_[i], given_[j]);
  }

  std::size_t n_;
  std::vector<Segment> edges_;  ///< endpoints in sweep (lexicographic) order
  std::vector<Segment> given_;  ///< as the polygon lists them
};

// The sweep orders edges with orientation()'s tolerance, which is not
// transitive for edges collinear within a few ulps, so it can miss a touch
// there. Every pair of non-adjacent edges whose boxes meet is tested with the
// same predicate (an R-tree of edge boxes), up to a budget of pair tests that
// keeps pathological combs (every box meets thousands) near-linear; past the
// budget the sweep's verdict stands.
std::optional<std::pair<std::size_t, std::size_t>> crossing_among_box_pairs(const Polygon& poly) {
  using Box = bg::model::box<BPoint>;
  const std::size_t n = poly.size();
  std::vector<std::pair<Box, std::size_t>> boxes;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 &a = poly[i], &b = poly[(i + 1) % n];
    // Padded: intersects() also counts touches within its rounding tolerance.
    const double pad =
        1e-9 *
        (1.0 + std::max({std::abs(a.x()), std::abs(a.y()), std::abs(b.x()), std::abs(b.y())}));
    boxes.emplace_back(Box(BPoint(std::min(a.x(), b.x()) - pad, std::min(a.y(), b.y()) - pad),
                           BPoint(std::max(a.x(), b.x()) + pad, std::max(a.y(), b.y()) + pad)),
                       i);
  }
  const bg::index::rtree<std::pair<Box, std::size_t>, bg::index::rstar<16>> tree(boxes.begin(),
                                                                                 boxes.end());
  std::size_t budget = 8 * n + 100000;
  for (std::size_t i = 0; i < n; ++i) {
    const Segment si{poly[i], poly[(i + 1) % n]};
    for (auto it = tree.qbegin(bg::index::intersects(boxes[i].first)); it != tree.qend(); ++it) {
      const std::size_t j = it->second;
      if (j <= i || j == i + 1 || (i == 0 && j == n - 1)) continue;
      if (budget-- == 0) return std::nullopt;
      if (intersects(si, Segment{poly[j], poly[(j + 1) % n]})) return std::pair{i, j};
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> simple_polygon_defect(const Polygon& poly) {
  if (const std::size_t d = distinct_points(poly); d < 3) {
    return "needs at least 3 distinct points (got " + std::to_string(d) + ")";
  }
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
    if (poly[i] == poly[(i + 1) % n]) {
      return "has a repeated consecutive point at index " + std::to_string((i + 1) % n);
    }
  }
  if (auto f = fold_back(poly)) return f;
  if (auto r = repeated_vertex(poly)) return r;
  if (auto c = EdgeSweep(poly).first_crossing()) return crossing(c->first, c->second);
  if (auto c = crossing_among_box_pairs(poly)) return crossing(c->first, c->second);
  if (std::abs(signed_area(poly)) <= 1e-12)
    return std::string("has zero area (all points collinear)");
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
