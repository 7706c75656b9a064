// Conflicts of moving bodies with a work area (docs/spacetime.md, "Stationary
// work"): per linear piece of a body's motion, the set of times its centre is
// within R of the polygon is the union of one open interval per edge (the
// line through a capsule, which is convex) and the intervals the centre
// spends inside the polygon (between consecutive edge crossings).
#include "sitesim/planning/area_safety.h"
#include "sitesim/planning/conflict_time.h"
#include "sitesim/planning/machine.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <tuple>

namespace sitesim::planning {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Span {
  double lo = kInf, hi = -kInf;
  bool empty() const { return !(lo < hi); }
  void cover(const Span& o) {
    if (o.empty()) return;
    lo = std::min(lo, o.lo);
    hi = std::max(hi, o.hi);
  }
};

// {s : |p + v s - c| < r}: the open interval between the roots of a quadratic.
Span disk_span(const Vec2& p, const Vec2& v, const Vec2& c, double r) {
  const Vec2 d = p - c;
  const double a = v.squaredNorm(), b = d.dot(v), k = d.squaredNorm() - r * r;
  if (a <= 0.0) return k < 0.0 ? Span{-kInf, kInf} : Span{};
  const double disc = b * b - a * k;
  if (disc <= 0.0) return {};
  const double q = std::sqrt(disc);
  return {(-b - q) / a, (-b + q) / a};
}

// {s : lo < x0 + x1 s < hi}.
Span slab(double x0, double x1, double lo, double hi) {
  if (x1 == 0.0) return x0 > lo && x0 < hi ? Span{-kInf, kInf} : Span{};
  double a = (lo - x0) / x1, b = (hi - x0) / x1;
  if (a > b) std::swap(a, b);
  return {a, b};
}

// {s : distance(p + v s, [a, b]) < r}: the line through the capsule.
Span capsule_span(const Vec2& p, const Vec2& v, const Vec2& a, const Vec2& b, double r) {
  Span out = disk_span(p, v, a, r);
  out.cover(disk_span(p, v, b, r));
  const Vec2 ab = b - a;
  const double len = ab.norm();
  if (len > 0.0) {
    const Vec2 e = ab / len, n{-e.y(), e.x()};
    const Span u = slab((p - a).dot(e), v.dot(e), 0.0, len),
               w = slab((p - a).dot(n), v.dot(n), -r, r);
    out.cover(Span{std::max(u.lo, w.lo), std::min(u.hi, w.hi)});
  }
  return out;
}

// The sub-intervals of [s0, s1] on which p + v s is strictly inside `poly`.
void inside_spans(const Vec2& p, const Vec2& v, double s0, double s1, const Polygon& poly,
                  std::vector<Span>& out) {
  std::vector<double> cuts{s0, s1};
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    const Vec2 e = b - a;
    const double den = v.x() * e.y() - v.y() * e.x();
    if (den == 0.0) continue;
    const Vec2 w = a - p;
    const double s = (w.x() * e.y() - w.y() * e.x()) / den;
    if (s > s0 && s < s1) cuts.push_back(s);
  }
  std::sort(cuts.begin(), cuts.end());
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (!(cuts[i] < cuts[i + 1])) continue;
    if (locate(p + v * (0.5 * (cuts[i] + cuts[i + 1])), poly, 0.0) == Side::inside)
      out.push_back({cuts[i], cuts[i + 1]});
  }
}

// The times in [s0, s1] (sorted, merged) with p + v s within r of the area.
std::vector<Span> near_spans(const Vec2& p, const Vec2& v, double s0, double s1,
                             const Polygon& poly, double r) {
  std::vector<Span> parts;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    Span c = capsule_span(p, v, poly[i], poly[(i + 1) % poly.size()], r);
    c.lo = std::max(c.lo, s0);
    c.hi = std::min(c.hi, s1);
    if (!c.empty()) parts.push_back(c);
  }
  if (v.squaredNorm() > 0.0) {
    inside_spans(p, v, s0, s1, poly, parts);
  } else if (locate(p, poly, 0.0) == Side::inside && s0 < s1) {
    parts.push_back({s0, s1});
  }
  std::sort(parts.begin(), parts.end(), [](const Span& a, const Span& b) { return a.lo < b.lo; });
  std::vector<Span> out;
  for (const Span& s : parts) {
    if (!out.empty() && s.lo <= out.back().hi)
      out.back().hi = std::max(out.back().hi, s.hi);
    else
      out.push_back(s);
  }
  return out;
}

// Distance from x to the area (0 inside) and the area's point closest to x.
std::pair<double, Vec2> area_distance(const Vec2& x, const Polygon& poly) {
  if (locate(x, poly, 0.0) != Side::outside) return {0.0, x};
  double best = kInf;
  Vec2 at = x;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Segment e{poly[i], poly[(i + 1) % poly.size()]};
    const Vec2 c = closest_point(x, e);
    if (const double d = (x - c).norm(); d < best) {
      best = d;
      at = c;
    }
  }
  return {best, at};
}

// Least distance of the segment x(s) = p + v s, s in [s0, s1], to the area,
// and where: at an end of the segment, at a crossing of the boundary (0), or
// at the segment's point closest to a vertex (the distance between a segment
// and an edge is reached at one of those).
void closest_on(const Vec2& p, const Vec2& v, double s0, double s1, const Polygon& poly,
                double& best, double& when) {
  auto consider = [&](double s) {
    const double d = area_distance(p + v * s, poly).first;
    if (d < best) {
      best = d;
      when = s;
    }
  };
  consider(s0);
  consider(s1);
  const double vv = v.squaredNorm();
  if (vv <= 0.0) return;
  std::vector<Span> inside;
  inside_spans(p, v, s0, s1, poly, inside);
  if (!inside.empty()) consider(inside.front().lo);
  for (const Vec2& c : poly) consider(std::clamp((c - p).dot(v) / vv, s0, s1));
}

// How far from its trajectory's point a body can reach: the disk about it
// that holds every point of the body, so that the zone test below never
// misses a conflict (docs/spacetime.md, "Stationary work"). A box's
// circumscribed disk, its reversing zone behind it included; an articulated
// part's whole reach about the pivot (its trajectory stands there,
// MovingBody::machine); grown by an accelerating body's chord slack.
double reach_radius(const MovingBody& body) {
  if (body.machine) return body.machine->extent(body.part);
  if (body.box)
    return std::hypot(0.5 * body.box->length + body.reversing_zone, 0.5 * body.box->width) +
           body.slack;
  return body.radius + body.slack;
}

}  // namespace

SafetyReport evaluate_area(const Polygon& area, double worker_radius,
                           const std::vector<MovingBody>& bodies, double safety_buffer, double t0,
                           double t1) {
  SafetyReport out;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const MovingBody& body = bodies[b];
    const double rb = reach_radius(body);
    const double R = (worker_radius + rb + safety_buffer) * (1.0 - 1e-9);
    const double touch = worker_radius + rb;
    // The body's linear pieces over [t0, t1] (clamped before and after).
    std::vector<double> ts{t0, t1};
    for (const Knot& k : body.trajectory.knots)
      if (k.t > t0 && k.t < t1) ts.push_back(k.t);
    std::sort(ts.begin(), ts.end());
    ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
    std::vector<Span> spans;  // absolute times, merged across pieces
    for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
      const double ta = ts[i], tb = ts[i + 1], tm = 0.5 * (ta + tb);
      const Vec2 v = body.trajectory.velocity(tm);
      const Vec2 p = body.trajectory.position(tm) - v * (tm - ta);
      for (Span s : near_spans(p, v, 0.0, tb - ta, area, R)) {
        s.lo += ta;
        s.hi += ta;
        if (!spans.empty() && s.lo <= spans.back().hi)
          spans.back().hi = std::max(spans.back().hi, s.hi);
        else
          spans.push_back(s);
      }
    }
    for (const Span& s : spans) {
      Conflict c;
      c.body = b;
      c.begin = s.lo;
      c.end = s.hi;
      double best = kInf, when = s.lo;
      for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
        const double lo = std::max(ts[i], s.lo), hi = std::min(ts[i + 1], s.hi);
        if (!(lo < hi)) continue;
        const double tm = 0.5 * (ts[i] + ts[i + 1]);
        const Vec2 v = body.trajectory.velocity(tm);
        const Vec2 p = body.trajectory.position(tm) - v * (tm - lo);
        double d = kInf, at = 0.0;
        closest_on(p, v, 0.0, hi - lo, area, d, at);
        if (d < best) {
          best = d;
          when = lo + at;
        }
      }
      c.min_time = when;
      const auto [dist, where] = area_distance(body.trajectory.position(when), area);
      c.min_separation = dist;
      c.at = where;
      // Time to collision: the onset's motion kept until the centre is `touch` from the area.
      const double tm = std::min(s.lo + 1e-9 * (1.0 + std::abs(s.lo)), 0.5 * (s.lo + s.hi));
      const Vec2 v = body.trajectory.velocity(tm);
      const Vec2 p = body.trajectory.position(s.lo);
      if (area_distance(p, area).first <= touch) {
        c.ttc = 0.0;
      } else if (v.squaredNorm() > 0.0) {
        const auto hit = near_spans(p, v, 0.0, 1e12, area, touch);
        if (!hit.empty()) c.ttc = hit.front().lo;
      }
      out.conflicts.push_back(c);
    }
  }
  std::sort(out.conflicts.begin(), out.conflicts.end(), [](const Conflict& x, const Conflict& y) {
    return std::tie(x.begin, x.body) < std::tie(y.begin, y.body);
  });
  out.exposure = conflict_time(out.conflicts, bodies);
  return out;
}

}  // namespace sitesim::planning
