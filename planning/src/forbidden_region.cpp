// Forbidden-region pieces (paper III.B, the ellipse per worker segment x body
// segment) and the index that skips pairs that cannot interact.
#include "sitesim/planning/forbidden_region.h"
#include "sitesim/planning/assert.h"

#include "body_pieces.h"
#include "box_math.h"
#include "motion_pieces.h"

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <numeric>
#include <tuple>

namespace sitesim::planning {
namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kBig = detail::kBigTime;

using detail::box3;
using detail::Box3;
using detail::motion_pieces;
using detail::MotionPiece;
using Entry = std::pair<Box3, std::size_t>;

/// Fast path of bounding_box for a moving body (cross(u, w) != 0): the
/// unclipped ellipse |J (z - z0)| <= R, J = [u, -w], spans z0 +- R |row_k(J^-1)|
/// in coordinate k (the support value R |J^-T e_k|). When that box lies inside
/// the clip rectangle it is the piece's box; when it misses the rectangle the
/// piece is empty; otherwise (clipped) nullopt and the exact polygon path runs.
/// Same values as piece_max, which then takes the ellipse's support points.
std::optional<std::optional<StBox>> ellipse_box(const RegionPiece& p) {
  const double det = -p.u.x() * p.w.y() + p.w.x() * p.u.y();  // det [u, -w]
  if (std::abs(det) <= 1e-9 * p.w.norm()) return std::nullopt;
  // J^-1 = [[-w.y, w.x], [-u.y, u.x]] / det; z0 = -J^-1 e.
  const Vec2 row_s(-p.w.y() / det, p.w.x() / det), row_t(-p.u.y() / det, p.u.x() / det);
  const double s_c = -row_s.dot(p.e), t_c = -row_t.dot(p.e);
  double hs = p.R * row_s.norm(), ht = p.R * row_t.norm();
  if (p.boxed()) {
    // The rounded rectangle's support function: R |g| + a |g.h| + b |g.perp(h)|.
    hs += detail::core_support(detail::core_of(p), row_s);
    ht += detail::core_support(detail::core_of(p), row_t);
  }
  const StBox e{s_c - hs, s_c + hs, t_c - ht, t_c + ht};
  if (e.s_max <= p.s0 || e.s_min >= p.s1 || e.t_max <= p.t0 || e.t_min >= p.t1) {
    return std::optional<StBox>{};  // misses the rectangle: empty (or touching only)
  }
  if (e.s_min >= p.s0 && e.s_max <= p.s1 && e.t_min >= p.t0 && e.t_max <= p.t1) return e;
  return std::nullopt;
}

std::optional<StBox> bounding_box(const RegionPiece& p) {
  if (!p.parked()) {
    if (auto fast = ellipse_box(p)) return *fast;
  }
  auto s_range = piece_range(p, 1.0, 0.0);
  auto t_range = piece_range(p, 0.0, 1.0);
  if (!s_range || !t_range) return std::nullopt;
  StBox b{s_range->lo, s_range->hi, t_range->lo, t_range->hi};
  if (b.s_min >= b.s_max || b.t_min >= b.t_max) return std::nullopt;  // touching only
  return b;
}

}  // namespace

bool RegionPiece::parked() const { return w.isZero(); }

bool RegionPiece::contains(double s, double t) const {
  if (s < s0 || s > s1 || t < t0 || t > t1) return false;
  const Vec2 d = parked() ? Vec2(e + u * s) : Vec2(e + u * s - w * t);
  if (boxed()) return detail::core_dist2(detail::core_of(*this), d) < R * R;
  return d.squaredNorm() < R * R;
}

std::optional<Interval> RegionPiece::closure_t_interval(double s) const {
  if (s < s0 || s > s1) return std::nullopt;
  RegionPiece grown = *this;
  grown.R += 1e-9 * (R + ha + hb);
  return grown.line_interval(s, 0.0, 0.0, 1.0);
}

std::optional<Interval> RegionPiece::t_interval(double s) const {
  if (s < s0 || s > s1) return std::nullopt;
  return line_interval(s, 0.0, 0.0, 1.0);
}

std::optional<Interval> RegionPiece::line_interval(double sa, double ta, double ds,
                                                   double dt) const {
  // d(lambda) = d0 + lambda g; |d| < R is an open lambda interval (or all/none when g = 0).
  const Vec2 d0 = parked() ? Vec2(e + u * sa) : Vec2(e + u * sa - w * ta);
  const Vec2 g = u * ds - w * dt;
  const double gg = g.squaredNorm();
  Interval in{-kInf, kInf};
  if (boxed()) {
    auto c = detail::core_chord(detail::core_of(*this), R, d0, g);
    if (!c) return std::nullopt;
    in = *c;
  } else if (gg <= 1e-24) {
    if (d0.squaredNorm() >= R * R) return std::nullopt;
  } else {
    const double perp = d0.x() * g.y() - d0.y() * g.x();
    const double disc = R * R - perp * perp / gg;
    if (disc <= 0.0) return std::nullopt;
    const double mid = -g.dot(d0) / gg;
    const double half = std::sqrt(disc / gg);
    in = {mid - half, mid + half};
  }
  // Clip to the piece's rectangle: s in [s0, s1], t in [t0, t1].
  auto clip = [&in](double start, double step, double lo, double hi) {
    if (step == 0.0) {
      if (start < lo || start > hi) in = {1.0, 0.0};
      return;
    }
    double a = (lo - start) / step, b = (hi - start) / step;
    if (a > b) std::swap(a, b);
    in.lo = std::max(in.lo, a);
    in.hi = std::min(in.hi, b);
  };
  clip(sa, ds, s0, s1);
  clip(ta, dt, t0, t1);
  if (!(in.lo < in.hi)) return std::nullopt;
  return in;
}

std::optional<RegionPiece> make_piece(const WorkerPath& path, std::size_t j, const Vec2& pa,
                                      const Vec2& w, double ta, double tb, double R) {
  return make_piece(path, j, pa, w, ta, tb, R, Vec2(1.0, 0.0), 0.0, 0.0);
}

std::optional<RegionPiece> make_piece(const WorkerPath& path, std::size_t j, const Vec2& pa,
                                      const Vec2& w, double ta, double tb, double R, const Vec2& h,
                                      double ha, double hb) {
  RegionPiece p;
  p.h = h;
  p.ha = ha;
  p.hb = hb;
  p.segment = j;
  p.s0 = path.cum()[j];
  p.s1 = path.cum()[j + 1];
  p.t0 = ta;
  p.t1 = tb;
  p.u = path.direction(j);
  p.w = w;
  p.R = R;
  // worker(s) - body(t) = A + u (s - s0) - pa - w (t - ta).
  p.e = path.points()[j] - p.u * p.s0 - pa;
  if (!w.isZero()) p.e += w * ta;
  auto box = bounding_box(p);
  if (!box) return std::nullopt;
  p.box = *box;
  return p;
}

std::vector<RegionPiece> forbidden_regions(const WorkerPath& path,
                                           const std::vector<MovingBody>& bodies,
                                           const RegionQuery& q) {
  SITESIM_PLANNING_EXPECTS(q.worker_radius >= 0.0, "forbidden_regions: worker radius must be >= 0");
  SITESIM_PLANNING_EXPECTS(q.worker_speed > 0.0 && std::isfinite(q.worker_speed),
                           "forbidden_regions: worker speed must be finite and > 0");
  SITESIM_PLANNING_EXPECTS(q.safety_buffer >= 0.0, "forbidden_regions: safety buffer must be >= 0");
  SITESIM_PLANNING_EXPECTS(
      std::isfinite(q.depart) && !(q.horizon < q.depart) && !std::isnan(q.horizon),
      "forbidden_regions: need a finite departure and horizon >= departure");
  std::vector<RegionPiece> out;
  const std::size_t m = path.segment_count();
  if (m == 0) return out;
  std::vector<Entry> entries;
  for (std::size_t j = 0; j < m; ++j) {
    const double reach = q.depart + path.cum()[j] / q.worker_speed;
    entries.emplace_back(box3(path.points()[j], path.points()[j + 1], 0.0, reach, kBig), j);
  }
  const bgi::rtree<Entry, bgi::rstar<16>> tree(entries.begin(), entries.end());
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    // A machine's part never leaves the disk of its whole reach about the
    // pivot (its slices and the envelopes before and after them): a machine
    // whose disk no segment meets has no piece, and its slices are not built.
    if (bodies[b].machine) {
      const Vec2 pivot = bodies[b].machine->pivot();
      const double reach = detail::body_shape(bodies[b], q).reach;
      bool near = false;
      for (std::size_t j = 0; j < m && !near; ++j)
        near = distance(Segment{path.points()[j], path.points()[j + 1]}, Segment{pivot, pivot}) <
               reach;
      if (!near) continue;
    }
    // Pieces starting after the horizon are skipped below: not built either.
    const std::vector<detail::BodyPiece> pieces = detail::body_pieces(
        bodies[b], q.worker_radius, q.safety_buffer, q.depart, q.horizon, q.horizon);
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      const detail::BodyPiece& bp = pieces[k];
      const MotionPiece& mp = bp.mp;
      if (mp.ta > q.horizon) continue;
      std::vector<Entry> hits;
      tree.query(bgi::intersects(box3(mp.pa, mp.end(), bp.reach, mp.ta, mp.tb)),
                 std::back_inserter(hits));
      for (const Entry& h : hits) {
        // Exact spatial pre-check: the swept segment must come within reach of the worker segment.
        const Segment ws{path.points()[h.second], path.points()[h.second + 1]};
        if (distance(ws, Segment{mp.pa, mp.end()}) >= bp.reach) continue;
        auto piece = bp.boxed() ? make_piece(path, h.second, mp.pa, mp.w, mp.ta, mp.tb, bp.R, bp.h,
                                             bp.ha, bp.hb)
                                : make_piece(path, h.second, mp.pa, mp.w, mp.ta, mp.tb, bp.R);
        if (!piece) continue;
        piece->body = b;
        piece->piece = k;
        piece->part = bp.part;
        out.push_back(*piece);
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const RegionPiece& x, const RegionPiece& y) {
    return std::tie(x.body, x.segment, x.piece) < std::tie(y.body, y.segment, y.piece);
  });
  return out;
}

std::vector<RegionComponent> merge_regions(const std::vector<RegionPiece>& pieces) {
  // Union-find over box overlap, per body. The overlapping pairs come from a
  // 2-D R-tree of the body's boxes grown by the tolerance (a body that crosses
  // the path many times over a long window has hundreds of pieces on one
  // s-range: a sweep in s alone would compare them all pairwise).
  std::vector<std::size_t> parent(pieces.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&parent](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::vector<std::size_t> order(pieces.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::tie(pieces[a].body, pieces[a].box.s_min, a) <
           std::tie(pieces[b].body, pieces[b].box.s_min, b);
  });
  const double tol = 1e-9;
  using Point2 = bg::model::point<double, 2, bg::cs::cartesian>;
  using Box2 = bg::model::box<Point2>;
  using Entry2 = std::pair<Box2, std::size_t>;
  auto grown = [&](const StBox& b) {
    return Box2(Point2(b.s_min - tol, detail::finite_time(b.t_min - tol)),
                Point2(b.s_max + tol, detail::finite_time(b.t_max + tol)));
  };
  std::vector<Entry2> entries, hits;
  for (std::size_t x = 0; x < order.size();) {
    std::size_t y = x;
    entries.clear();
    for (; y < order.size() && pieces[order[y]].body == pieces[order[x]].body; ++y)
      entries.emplace_back(grown(pieces[order[y]].box), order[y]);
    if (entries.size() > 1) {
      const bgi::rtree<Entry2, bgi::rstar<16>> tree(entries.begin(), entries.end());
      for (const Entry2& e : entries) {
        const StBox& a = pieces[e.second].box;
        hits.clear();
        tree.query(bgi::intersects(e.first), std::back_inserter(hits));
        for (const Entry2& h : hits) {
          // The same test as before the index: boxes overlap or touch within tol.
          const StBox& b = pieces[h.second].box;
          if (b.s_min <= a.s_max + tol && a.s_min <= b.s_max + tol && b.t_min <= a.t_max + tol &&
              a.t_min <= b.t_max + tol)
            parent[find(e.second)] = find(h.second);
        }
      }
    }
    x = y;
  }
  std::vector<RegionComponent> comps;
  std::vector<std::size_t> slot(pieces.size(), pieces.size());
  for (std::size_t i : order) {
    const std::size_t r = find(i);
    if (slot[r] == pieces.size()) {
      slot[r] = comps.size();
      comps.push_back({pieces[i].body, pieces[i].box});
      continue;
    }
    StBox& box = comps[slot[r]].box;
    box.s_min = std::min(box.s_min, pieces[i].box.s_min);
    box.s_max = std::max(box.s_max, pieces[i].box.s_max);
    box.t_min = std::min(box.t_min, pieces[i].box.t_min);
    box.t_max = std::max(box.t_max, pieces[i].box.t_max);
  }
  std::sort(comps.begin(), comps.end(), [](const RegionComponent& a, const RegionComponent& b) {
    return std::tie(a.body, a.box.s_min, a.box.t_min) < std::tie(b.body, b.box.s_min, b.box.t_min);
  });
  return comps;
}

}  // namespace sitesim::planning
