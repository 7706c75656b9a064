#pragma once
// Seeded random sites for the roadmap tests, and oracles written
// independently of planning/src (brute force over all walls, grid flood fill,
// grid distance transform).

#include "sitesim/planning/geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace sitesim::planning::test {

/// A site: boundary, obstacles and the kind of generator that made it.
struct Site {
  Polygon boundary;
  std::vector<Polygon> obstacles;
  std::string kind;
};

/// Portable uniform doubles from a seeded mt19937_64 (std:: distributions differ
/// between standard libraries).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : gen_(seed) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(gen_() >> 11) * 0x1.0p-53;
  }
  int index(int n) { return static_cast<int>(uniform(0.0, static_cast<double>(n) - 1e-9)); }

 private:
  std::mt19937_64 gen_;
};

inline Polygon rect(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

/// Closest distance between two segments, by minimising over the four
/// endpoint-to-segment distances unless they cross (written independently of
/// geometry.cpp: parametric clamped projection and exact orientation tests).
inline double point_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double l2 = d.dot(d);
  double t = l2 > 0 ? (p - a).dot(d) / l2 : 0.0;
  t = std::max(0.0, std::min(1.0, t));
  return (a + t * d - p).norm();
}
inline double orient(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}
inline double segment_segment(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a),
               o4 = orient(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
    return 0.0;
  return std::min({point_segment(a, c, d), point_segment(b, c, d), point_segment(c, a, b),
                   point_segment(d, a, b)});
}

/// Brute-force clearance: distance from segment ab to every wall of the site.
inline double brute_clearance(const Site& s, const Vec2& a, const Vec2& b) {
  double best = std::numeric_limits<double>::infinity();
  auto scan = [&](const Polygon& p) {
    for (std::size_t i = 0; i < p.size(); ++i)
      best = std::min(best, segment_segment(a, b, p[i], p[(i + 1) % p.size()]));
  };
  scan(s.boundary);
  for (const Polygon& o : s.obstacles) scan(o);
  return best;
}

/// Even-odd point in polygon (strict interior up to rounding).
inline bool inside(const Vec2& p, const Polygon& poly) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2& a = poly[j];
    const Vec2& b = poly[i];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      in = !in;
  }
  return in;
}

inline bool free_point(const Site& s, const Vec2& p) {
  if (!inside(p, s.boundary)) return false;
  return std::none_of(s.obstacles.begin(), s.obstacles.end(),
                      [&](const Polygon& o) { return inside(p, o); });
}

/// Grid over the boundary's box: per cell centre, distance to the nearest wall
/// (brute force) when free, -1 when not.
struct Grid {
  double h = 0.5;
  Vec2 lo{0, 0};
  int nx = 0, ny = 0;
  std::vector<double> dist;
  int cell(const Vec2& p) const {
    const int i = static_cast<int>((p.x() - lo.x()) / h),
              j = static_cast<int>((p.y() - lo.y()) / h);
    return (i < 0 || j < 0 || i >= nx || j >= ny) ? -1 : j * nx + i;
  }
  Vec2 centre(int c) const { return lo + Vec2((c % nx + 0.5) * h, (c / nx + 0.5) * h); }
};

inline Grid distance_grid(const Site& s, double h) {
  Grid g;
  g.h = h;
  Vec2 hi = s.boundary[0];
  g.lo = s.boundary[0];
  for (const Vec2& p : s.boundary) {
    g.lo = g.lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  g.nx = static_cast<int>(std::ceil((hi.x() - g.lo.x()) / h));
  g.ny = static_cast<int>(std::ceil((hi.y() - g.lo.y()) / h));
  g.dist.assign(static_cast<std::size_t>(g.nx * g.ny), -1.0);
  for (int c = 0; c < g.nx * g.ny; ++c) {
    const Vec2 p = g.centre(c);
    if (free_point(s, p)) g.dist[static_cast<std::size_t>(c)] = brute_clearance(s, p, p);
  }
  return g;
}

/// Union-find labels of grid cells: cells with keep(c) joined to their
/// 4-neighbours (or 8 with `diagonal`) that also pass keep.
template <class Keep>
std::vector<int> components(const Grid& g, Keep keep, bool diagonal) {
  std::vector<int> parent(g.dist.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[static_cast<std::size_t>(x)] != x)
      x = parent[static_cast<std::size_t>(x)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    return x;
  };
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const int c = j * g.nx + i;
      if (!keep(c)) continue;
      const int di[] = {1, 0, 1, -1}, dj[] = {0, 1, 1, 1};
      for (int k = 0; k < (diagonal ? 4 : 2); ++k) {
        const int ii = i + di[k], jj = j + dj[k];
        if (ii < 0 || ii >= g.nx || jj >= g.ny) continue;
        const int n = jj * g.nx + ii;
        if (keep(n)) parent[static_cast<std::size_t>(find(c))] = find(n);
      }
    }
  }
  std::vector<int> label(g.dist.size(), -1);
  for (int c = 0; c < static_cast<int>(label.size()); ++c) {
    if (keep(c)) label[static_cast<std::size_t>(c)] = find(c);
  }
  return label;
}

/// Star-shaped non-convex polygon around c with radii in [r0, r1].
inline Polygon star(Rng& rng, const Vec2& c, double r0, double r1, int n) {
  Polygon p;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    const double r = rng.uniform(r0, r1);
    p.emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
  }
  return p;
}

inline Polygon l_shape(double x, double y, double w, double h, double t) {
  return {{x, y}, {x + w, y}, {x + w, y + t}, {x + t, y + t}, {x + t, y + h}, {x, y + h}};
}

inline Vec2 bbox_lo(const Polygon& p) {
  Vec2 lo = p[0];
  for (const Vec2& q : p) lo = lo.cwiseMin(q);
  return lo;
}
inline Vec2 bbox_hi(const Polygon& p) {
  Vec2 hi = p[0];
  for (const Vec2& q : p) hi = hi.cwiseMax(q);
  return hi;
}

/// True when the boxes of a and b, grown by gap, overlap.
inline bool boxes_near(const Polygon& a, const Polygon& b, double gap) {
  const Vec2 alo = bbox_lo(a), ahi = bbox_hi(a), blo = bbox_lo(b), bhi = bbox_hi(b);
  return alo.x() - gap < bhi.x() && blo.x() - gap < ahi.x() && alo.y() - gap < bhi.y() &&
         blo.y() - gap < ahi.y();
}

/// Site number `seed` of one of six kinds: rectangles, non-convex, near-touching,
/// narrow gaps, a wall splitting the site (with or without a door), touching and
/// overlapping obstacles; some with an L-shaped boundary.
inline Site random_site(std::uint64_t seed) {
  Rng rng(seed * 7919 + 17);
  Site s;
  const double W = 60.0;
  const int kind = static_cast<int>(seed % 6);
  s.boundary = (seed % 5 == 4) ? Polygon{{0, 0}, {W, 0}, {W, 30}, {30, 30}, {30, W}, {0, W}}
                               : rect(0, 0, W, W);
  auto fits = [&](const Polygon& p, double gap) {
    const Vec2 lo = bbox_lo(p), hi = bbox_hi(p);
    if (lo.x() < 1 || lo.y() < 1 || hi.x() > W - 1 || hi.y() > W - 1) return false;
    for (const Vec2& q : p)
      if (!inside(q, s.boundary)) return false;
    if (!within(p, s.boundary)) return false;
    return std::none_of(s.obstacles.begin(), s.obstacles.end(),
                        [&](const Polygon& o) { return boxes_near(o, p, gap); });
  };
  const char* names[] = {"rectangles",  "non-convex", "near-touching",
                         "narrow-gaps", "wall",       "touching"};
  s.kind = names[kind];
  if (kind == 4) {
    const double x = rng.uniform(20, 26);
    if (seed % 4 == 0) {
      s.obstacles.push_back(rect(x, 0, x + 2, W));  // closed wall: two regions
    } else {
      const double door = rng.uniform(8, 20);
      s.obstacles.push_back(rect(x, 0, x + 2, door));
      s.obstacles.push_back(rect(x, door + rng.uniform(2.5, 5), x + 2, W));
    }
  }
  const int count = 3 + rng.index(6);
  for (int tries = 0;
       tries < 200 && static_cast<int>(s.obstacles.size()) < count + (kind == 4 ? 2 : 0); ++tries) {
    const Vec2 c(rng.uniform(5, W - 5), rng.uniform(5, W - 5));
    const double w = rng.uniform(3, 10), h = rng.uniform(3, 10);
    Polygon p;
    if (kind == 1) {
      p = (tries % 2) ? star(rng, c, 2.0, 6.0, 7 + rng.index(5))
                      : l_shape(c.x() - w / 2, c.y() - h / 2, w, h, 2.0);
    } else {
      p = rect(c.x() - w / 2, c.y() - h / 2, c.x() + w / 2, c.y() + h / 2);
    }
    if (kind == 2 && !s.obstacles.empty() && kind != 4) {
      // Right beside the previous one, a hair apart.
      const Polygon& prev = s.obstacles.back();
      const double gap = rng.uniform(0.01, 0.4);
      const double x0 = bbox_hi(prev).x() + gap;
      p = rect(x0, bbox_lo(prev).y() + rng.uniform(-2, 2), x0 + w, bbox_lo(prev).y() + h);
      if (fits(p, -gap * 0.5)) s.obstacles.push_back(p);
      continue;
    }
    if (kind == 5 && !s.obstacles.empty() && tries % 2) {
      const Polygon& prev = s.obstacles.back();
      const double x0 = bbox_hi(prev).x() - rng.uniform(0.0, 1.5) * (tries % 4 == 1 ? 1.0 : 0.0);
      p = rect(x0, bbox_lo(prev).y() + 1, x0 + w, bbox_lo(prev).y() + 1 + h);
      const Polygon keep = s.obstacles.back();
      s.obstacles.pop_back();
      const bool ok = fits(p, 0.5);
      s.obstacles.push_back(keep);
      if (ok && within(p, s.boundary)) s.obstacles.push_back(p);
      continue;
    }
    const double gap = kind == 3 ? rng.uniform(1.0, 2.5) : 2.5;
    if (fits(p, gap)) s.obstacles.push_back(p);
  }
  return s;
}

}  // namespace sitesim::planning::test
