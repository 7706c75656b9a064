// Closed-form conflict detection per pair of linear pieces (paper Problem 2).
#include "sitesim/planning/safety.h"

#include "box_math.h"
#include "box_pet.h"
#include "motion_pieces.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace sitesim::planning {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Sorted, de-duplicated knot times of both trajectories inside [t0, t1].
std::vector<double> breakpoints(const Trajectory& a, const Trajectory& b, double t0, double t1) {
  std::vector<double> ts{t0, t1};
  for (const Trajectory* tr : {&a, &b}) {
    auto lo = std::lower_bound(tr->knots.begin(), tr->knots.end(), t0,
                               [](const Knot& k, double t) { return k.t < t; });
    for (auto it = lo; it != tr->knots.end() && it->t <= t1; ++it) ts.push_back(it->t);
  }
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  return ts;
}

/// The linear motion of both on one breakpoint interval [ta, tb]: positions
/// at ta (as the limit from inside) and velocities.
struct PieceMotion {
  Vec2 w0, b0, vw, vb;
};

/// No knot of either lies strictly inside (ta, tb), so each motion is linear
/// there: read it at the midpoint (position and the velocity of the piece
/// holding it). Reading the ends instead would take the far side of a jump
/// (two knots at one time: position() returns the later one) for the motion
/// leading up to it.
PieceMotion piece_motion(const Trajectory& w, const Trajectory& b, double ta, double tb) {
  const double tm = 0.5 * (ta + tb), back = tm - ta;
  PieceMotion m;
  m.vw = w.velocity(tm);
  m.vb = b.velocity(tm);
  m.w0 = w.position(tm) - m.vw * back;
  m.b0 = b.position(tm) - m.vb * back;
  return m;
}

/// Smallest positive root time of |d + v t| = r, or nullopt.
std::optional<double> first_contact(const Vec2& d, const Vec2& v, double r) {
  if (d.norm() <= r) return 0.0;
  const double vv = v.squaredNorm();
  if (vv <= 0.0 || d.dot(v) >= 0.0) return std::nullopt;
  const double perp = d.x() * v.y() - d.y() * v.x();
  const double disc = r * r - perp * perp / vv;
  if (disc < 0.0) return std::nullopt;
  return (-d.dot(v) - std::sqrt(disc * vv)) / vv;
}

/// Where the trajectory goes on [ta, tb] (no knot strictly inside): the ends
/// as limits from inside, so that a jump at ta or tb stays out.
Segment inside_segment(const Trajectory& tr, double ta, double tb) {
  const double tm = 0.5 * (ta + tb);
  const Vec2 p = tr.position(tm), vel = tr.velocity(tm);
  return {p - vel * (tm - ta), p + vel * (tb - tm)};
}

/// Passage times at crossings of two timed polylines sampled on [t0, t1].
std::optional<double> post_encroachment(const Trajectory& w, const Trajectory& b, double t0,
                                        double t1) {
  const std::vector<double> ts = breakpoints(w, b, t0, t1);
  std::optional<double> best;
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    const Segment sw = inside_segment(w, ts[i], ts[i + 1]);
    const Vec2 dw = sw.b - sw.a;
    if (dw.norm() <= 1e-12) continue;
    for (std::size_t j = 0; j + 1 < ts.size(); ++j) {
      const Segment sb = inside_segment(b, ts[j], ts[j + 1]);
      const Vec2 db = sb.b - sb.a;
      const double den = dw.x() * db.y() - dw.y() * db.x();
      if (std::abs(den) <= 1e-12 * dw.norm() * db.norm() || db.norm() <= 1e-12) continue;
      const Vec2 r = sb.a - sw.a;
      const double lw = (r.x() * db.y() - r.y() * db.x()) / den;
      const double lb = (r.x() * dw.y() - r.y() * dw.x()) / den;
      if (lw < 0.0 || lw > 1.0 || lb < 0.0 || lb > 1.0) continue;
      const double tw = ts[i] + lw * (ts[i + 1] - ts[i]);
      const double tb = ts[j] + lb * (ts[j + 1] - ts[j]);
      const double pet = std::abs(tb - tw);
      if (!best || pet < *best) best = pet;
    }
  }
  return best;
}

/// Axis-aligned bounding box of a trajectory on [t0, t1] (its knots there and
/// the clamped positions at both ends: the motion is linear in between).
struct Box2 {
  Vec2 lo{kInf, kInf}, hi{-kInf, -kInf};
  void add(const Vec2& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); }
  double distance(const Box2& o) const {
    const Vec2 gap = (o.lo - hi).cwiseMax(lo - o.hi).cwiseMax(Vec2::Zero());
    return gap.norm();
  }
};

Box2 span_box(const Trajectory& tr, double t0, double t1) {
  Box2 box;
  box.add(tr.position(t0));
  box.add(tr.position(t1));
  auto lo = std::lower_bound(tr.knots.begin(), tr.knots.end(), t0, [](const Knot& k, double t) { return k.t < t; });
  for (auto it = lo; it != tr.knots.end() && it->t <= t1; ++it) box.add(it->p);
  return box;
}

/// The closest approach of the offset d0 + v tau (tau in [0, T]) to the box
/// core: (tau, distance), exact. Outside the core the distance from a segment
/// to a rectangle is reached at a segment end or at the foot of a corner;
/// crossing the core it is 0 where it enters.
std::pair<double, double> box_closest(const detail::BoxCore& k, const Vec2& d0, const Vec2& v, double T) {
  if (auto c = detail::core_chord(k, 1e-300, d0, v)) {
    const double tau = std::clamp(c->lo, 0.0, T);
    if (c->hi > 0.0 && c->lo < T) return {tau, std::sqrt(detail::core_dist2(k, d0 + v * tau))};
  }
  std::pair<double, double> best{0.0, std::sqrt(detail::core_dist2(k, d0))};
  auto take = [&](double tau) {
    const double d = std::sqrt(detail::core_dist2(k, d0 + v * tau));
    if (d < best.second) best = {tau, d};
  };
  take(T);
  const double vv = v.squaredNorm();
  if (vv > 0.0) {
    const Vec2 perp(-k.h.y(), k.h.x());
    for (const double sx : {-1.0, 1.0}) {
      for (const double sy : {-1.0, 1.0}) {
        const Vec2 corner = k.h * (sx * k.a) + perp * (sy * k.b);
        take(std::clamp((corner - d0).dot(v) / vv, 0.0, T));
      }
    }
  }
  return best;
}

/// Extends the last conflict of `found` or opens a new one for the open
/// span (ta + lo, ta + hi) whose closest approach is (ta + tmin, dmin).
Conflict* add_span(std::vector<Conflict>& found, std::size_t index, BodyPart part, double b, double e, double dmin,
                   double tmin, const Vec2& at) {
  if (!found.empty() && b <= found.back().end + 1e-9) {
    Conflict& c = found.back();
    c.end = e;
    if (dmin < c.min_separation) c.min_separation = dmin, c.min_time = tmin, c.at = at;
    return nullptr;
  }
  Conflict c;
  c.body = index;
  c.part = part;
  c.begin = b;
  c.end = e;
  c.min_separation = dmin;
  c.min_time = tmin;
  c.at = at;
  found.push_back(c);
  return &found.back();
}

/// Conflicts and closest approach of the worker with a box body, part by
/// part: its rectangle, and its reversing zone's while it reverses (the
/// heading of the body's piece at the interval's midpoint). The summary's
/// separation is to the body's own rectangle.
void evaluate_box(const Trajectory& worker, double rw, const MovingBody& body, const detail::BodyShape& shape,
                  std::size_t index, BodySafety& summary, std::vector<Conflict>& out) {
  const double R = shape.R * (1.0 - 1e-9);
  const std::vector<detail::MotionPiece> pieces = detail::motion_pieces(body.trajectory);
  const std::vector<Vec2> headings = detail::piece_headings(pieces, body.initial_heading);
  const std::vector<double> ts = breakpoints(worker, body.trajectory, worker.start_time(), worker.end_time());
  std::vector<Conflict> found[2];
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    const double ta = ts[i], tb = ts[i + 1], T = tb - ta;
    const PieceMotion m = piece_motion(worker, body.trajectory, ta, tb);
    const double tm = 0.5 * (ta + tb);
    auto it = std::upper_bound(pieces.begin(), pieces.end(), tm,
                               [](double t, const detail::MotionPiece& p) { return t < p.ta; });
    const std::size_t k = it == pieces.begin() ? 0 : static_cast<std::size_t>(it - pieces.begin()) - 1;
    detail::PartCore parts[2];
    const int n = detail::piece_parts(shape, headings.empty() ? Vec2(1.0, 0.0) : headings[k],
                                      !pieces.empty() && pieces[k].reverse, parts);
    for (int pi = 0; pi < n; ++pi) {
      const detail::BoxCore& core = parts[pi].core;
      const Vec2 d0 = m.w0 - m.b0 - parts[pi].offset, v = m.vw - m.vb;
      const auto [tmin, dmin] = box_closest(core, d0, v, T);
      if (parts[pi].part == BodyPart::body && dmin < summary.min_separation) {
        summary.min_separation = dmin;
        summary.min_time = ta + tmin;
        summary.at = m.w0 + m.vw * tmin;
      }
      if (dmin >= R) continue;
      auto c = detail::core_chord(core, R, d0, v);
      if (!c) continue;
      const double lo = std::max(0.0, c->lo), hi = std::min(T, c->hi);
      if (hi <= lo) continue;
      Conflict* fc = add_span(found[pi], index, parts[pi].part, ta + lo, ta + hi, dmin, ta + tmin, m.w0 + m.vw * tmin);
      if (!fc) continue;
      // Time to contact with the part's rectangle itself (separation r_worker), velocities of the onset kept.
      const Vec2 dl = d0 + v * lo;
      if (detail::core_dist2(core, dl) <= rw * rw) {
        fc->ttc = 0.0;
      } else if (auto touch = detail::core_chord(core, rw, dl, v); touch && touch->lo >= 0.0) {
        fc->ttc = touch->lo;
      }
    }
  }
  for (auto& f : found) {
    for (Conflict& c : f) {
      c.pet = detail::box_post_encroachment(worker, body, shape, c.part, c.begin, c.end, worker.start_time(),
                                            worker.end_time());
    }
    out.insert(out.end(), f.begin(), f.end());
  }
}

/// Conflicts and closest approach of the worker with one body.
void evaluate_body(const Trajectory& worker, double rw, const MovingBody& body, double buffer,
                   std::size_t index, SafetyReport& out, bool summaries) {
  BodySafety summary{index, kInf, 0.0, Vec2::Zero(), 0.0, 0};
  const detail::BodyShape shape = detail::body_shape(body, rw, buffer);
  const double R = shape.R * (1.0 - 1e-9);
  std::vector<Conflict> found;
  if (shape.boxed) {
    evaluate_box(worker, rw, body, shape, index, summary, found);
  } else {
    const std::vector<double> ts = breakpoints(worker, body.trajectory, worker.start_time(), worker.end_time());
    for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
      const double ta = ts[i], tb = ts[i + 1], T = tb - ta;
      const PieceMotion m = piece_motion(worker, body.trajectory, ta, tb);
      const Vec2 d0 = m.w0 - m.b0, v = m.vw - m.vb;
      const double vv = v.squaredNorm();
      const double tmin = vv > 0.0 ? std::clamp(-d0.dot(v) / vv, 0.0, T) : 0.0;
      const double dmin = (d0 + v * tmin).norm();
      if (dmin < summary.min_separation) {
        summary.min_separation = dmin;
        summary.min_time = ta + tmin;
        summary.at = m.w0 + m.vw * tmin;
      }
      if (dmin >= R) continue;
      // |d0 + v tau| < R on an open interval around tmin (all of [0, T] when v = 0).
      double lo = 0.0, hi = T;
      if (vv > 0.0) {
        const double perp = d0.x() * v.y() - d0.y() * v.x();
        const double half = std::sqrt(std::max(0.0, R * R - perp * perp / vv) / vv);
        const double mid = -d0.dot(v) / vv;
        lo = std::max(0.0, mid - half);
        hi = std::min(T, mid + half);
      }
      if (hi <= lo) continue;
      Conflict* c = add_span(found, index, BodyPart::body, ta + lo, ta + hi, dmin, ta + tmin, m.w0 + m.vw * tmin);
      if (c) c->ttc = first_contact(d0 + v * lo, v, rw + body.radius);
    }
    for (Conflict& c : found) c.pet = post_encroachment(worker, body.trajectory, c.begin, c.end);
  }
  // Time in conflict with any part: the union of the spans (a body's and its zone's may overlap).
  std::vector<std::pair<double, double>> spans;
  for (const Conflict& c : found) spans.emplace_back(c.begin, c.end);
  std::sort(spans.begin(), spans.end());
  double reach = -kInf;
  for (const auto& [b, e] : spans) {
    summary.exposure += std::max(0.0, e - std::max(b, reach));
    reach = std::max(reach, e);
  }
  summary.conflicts = found.size();
  out.exposure += summary.exposure;
  if (summaries) out.bodies.push_back(summary);
  out.conflicts.insert(out.conflicts.end(), found.begin(), found.end());
}

void sort_conflicts(SafetyReport& out) {
  std::sort(out.conflicts.begin(), out.conflicts.end(), [](const Conflict& x, const Conflict& y) {
    return std::tie(x.begin, x.body, x.part) < std::tie(y.begin, y.body, y.part);
  });
}

}  // namespace

SafetyReport evaluate_safety(const Trajectory& worker, double worker_radius,
                             const std::vector<MovingBody>& bodies, double safety_buffer) {
  SafetyReport out;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    evaluate_body(worker, worker_radius, bodies[b], safety_buffer, b, out, true);
  }
  sort_conflicts(out);
  return out;
}

SafetyReport evaluate_conflicts(const Trajectory& worker, double worker_radius,
                                const std::vector<MovingBody>& bodies, double safety_buffer) {
  SafetyReport out;
  if (worker.knots.empty()) return out;
  const double t0 = worker.start_time(), t1 = worker.end_time();
  const Box2 wbox = span_box(worker, t0, t1);
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const double R = detail::body_shape(bodies[b], worker_radius, safety_buffer).reach;
    if (wbox.distance(span_box(bodies[b].trajectory, t0, t1)) >= R) continue;
    evaluate_body(worker, worker_radius, bodies[b], safety_buffer, b, out, false);
  }
  sort_conflicts(out);
  return out;
}

Trajectory naive_trajectory(const WorkerPath& path, double speed, double depart) {
  Trajectory tr;
  for (std::size_t i = 0; i < path.points().size(); ++i) {
    tr.knots.push_back({depart + path.cum()[i] / speed, path.points()[i]});
  }
  return tr;
}

}  // namespace sitesim::planning
