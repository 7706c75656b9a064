// Closed-form conflict detection per pair of linear pieces (paper Problem 2).
#include "sitesim/planning/safety.h"
#include "sitesim/planning/assert.h"
#include "sitesim/planning/conflict_time.h"

#include "body_pieces.h"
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
  auto lo = std::lower_bound(tr.knots.begin(), tr.knots.end(), t0,
                             [](const Knot& k, double t) { return k.t < t; });
  for (auto it = lo; it != tr.knots.end() && it->t <= t1; ++it) box.add(it->p);
  return box;
}

/// A screen before the exact check of a body (evaluate_conflicts): the trip's
/// time cut into slices of at most kScreenSlice s; a body whose box on every
/// slice stays R from the worker's box on it never comes within R (the boxes
/// hold the positions on the slice), so it has no conflict. Whole-trip boxes
/// alone keep every body that crosses the worker's area at any time.
constexpr double kScreenSlice = 4.0;
constexpr std::size_t kScreenSlices = 256;

std::vector<double> screen_cuts(double t0, double t1) {
  const double span = t1 - t0;
  const std::size_t n =
      std::isfinite(span) && span > 0.0
          ? std::clamp<std::size_t>(static_cast<std::size_t>(std::ceil(span / kScreenSlice)), 1,
                                    kScreenSlices)
          : 1;
  std::vector<double> cuts(n + 1);
  for (std::size_t i = 0; i <= n; ++i)
    cuts[i] = i == n ? t1 : t0 + span * static_cast<double>(i) / static_cast<double>(n);
  return cuts;
}

/// The box of the trajectory on each slice [cuts[i], cuts[i + 1]] (cuts
/// increasing): its positions at both cuts and every knot in between, ends
/// included (both sides of a jump at a cut), in one pass over the knots.
std::vector<Box2> chunk_boxes(const Trajectory& tr, const std::vector<double>& cuts) {
  const std::vector<Knot>& knots = tr.knots;
  std::vector<Box2> out(cuts.size() - 1);
  if (knots.empty()) {
    for (Box2& b : out) b.add(Vec2::Zero());
    return out;
  }
  // Positions at the cuts (clamped outside the knots' span, linear inside).
  std::vector<Vec2> at(cuts.size());
  std::size_t k = 0;  // the first knot with t >= the cut
  for (std::size_t i = 0; i < cuts.size(); ++i) {
    while (k < knots.size() && knots[k].t < cuts[i]) ++k;
    if (k == 0 || k == knots.size()) {
      at[i] = k == 0 ? knots.front().p : knots.back().p;
    } else {
      const Knot& a = knots[k - 1];
      const Knot& b = knots[k];
      at[i] = b.t == cuts[i] ? b.p : Vec2(a.p + (b.p - a.p) * ((cuts[i] - a.t) / (b.t - a.t)));
    }
  }
  k = 0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    while (k < knots.size() && knots[k].t < cuts[i]) ++k;
    Box2& box = out[i];
    box.add(at[i]);
    box.add(at[i + 1]);
    for (std::size_t j = k; j < knots.size() && knots[j].t <= cuts[i + 1]; ++j) box.add(knots[j].p);
  }
  return out;
}

bool apart_throughout(const std::vector<Box2>& a, const std::vector<Box2>& b, double R) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].distance(b[i]) < R) return false;
  return true;
}

/// The closest approach of the offset d0 + v tau (tau in [0, T]) to the box
/// core: (tau, distance), exact. Outside the core the distance from a segment
/// to a rectangle is reached at a segment end or at the foot of a corner;
/// crossing the core it is 0 where it enters.
std::pair<double, double> box_closest(const detail::BoxCore& k, const Vec2& d0, const Vec2& v,
                                      double T) {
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

/// The closest approach of one piece lowers the body's minimum separation.
void note_closest(BodySafety& s, double dmin, double t, const Vec2& at) {
  if (dmin < s.min_separation) {
    s.min_separation = dmin;
    s.min_time = t;
    s.at = at;
  }
}

/// A piece's conflict interval [b, e] with its closest approach (dmin at
/// time t, place at): it extends the last conflict when they touch (within
/// 1e-9 s), else opens a new one. Returns the new conflict (its TTC still
/// to set), or null when it extended the last.
Conflict* append_conflict(std::vector<Conflict>& found, std::size_t body, BodyPart part, double b,
                          double e, double dmin, double t, const Vec2& at) {
  if (!found.empty() && b <= found.back().end + 1e-9) {
    Conflict& c = found.back();
    c.end = e;
    if (dmin < c.min_separation) c.min_separation = dmin, c.min_time = t, c.at = at;
    return nullptr;
  }
  Conflict c;
  c.body = body;
  c.part = part;
  c.begin = b;
  c.end = e;
  c.min_separation = dmin;
  c.min_time = t;
  c.at = at;
  found.push_back(c);
  return &found.back();
}

/// Conflicts and closest approach of the worker with a box body, part by
/// part through its body_pieces: its rectangle (the heading of its piece at
/// the interval's midpoint; while it turns in place, the disk of its
/// half-diagonal) and, while it reverses, its reversing zone's. The
/// summary's separation is to the body itself. An accelerating body's
/// separations are lower bounds: the distance to its chord motion less the
/// slack, and its conflicts are taken with R grown by it (docs/spacetime.md,
/// "Accelerating bodies").
void evaluate_box(const Trajectory& worker, double rw, const MovingBody& body, double buffer,
                  std::size_t index, BodySafety& summary, std::vector<Conflict>& out) {
  const std::vector<detail::BodyPiece> pieces = detail::body_pieces(body, rw, buffer);
  if (pieces.empty()) return;
  const std::vector<double> ts =
      breakpoints(worker, body.trajectory, worker.start_time(), worker.end_time());
  std::vector<Conflict> found[2];  // the body's, its zone's
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    const double ta = ts[i], tb = ts[i + 1], T = tb - ta, tm = 0.5 * (ta + tb);
    const PieceMotion m = piece_motion(worker, body.trajectory, ta, tb);
    auto it = std::upper_bound(pieces.begin(), pieces.end(), tm,
                               [](double t, const detail::BodyPiece& p) { return t < p.mp.ta; });
    std::size_t k = it == pieces.begin() ? 0 : static_cast<std::size_t>(it - pieces.begin()) - 1;
    while (k > 0 && pieces[k].part != BodyPart::body) --k;  // the body's piece, then its zone's
    for (std::size_t j = k; j < pieces.size() && (j == k || pieces[j].part != BodyPart::body);
         ++j) {
      const detail::BodyPiece& bp = pieces[j];
      const bool own = bp.part == BodyPart::body;
      const detail::BoxCore core = bp.core();
      // Of R, what the core does not hold: the slack, a turning box's half-diagonal.
      const double extra = bp.R - rw - buffer;
      const Vec2 d0 = m.w0 - m.b0 - (bp.mp.pa - pieces[k].mp.pa), v = m.vw - m.vb;
      const auto [tmin, raw] = box_closest(core, d0, v, T);
      const double dmin = std::max(0.0, raw - extra);
      if (own) note_closest(summary, dmin, ta + tmin, m.w0 + m.vw * tmin);
      const double R = bp.R * (1.0 - 1e-9);
      if (raw >= R) continue;
      auto c = detail::core_chord(core, R, d0, v);
      if (!c) continue;
      const double lo = std::max(0.0, c->lo), hi = std::min(T, c->hi);
      if (hi <= lo) continue;
      Conflict* fc = append_conflict(found[own ? 0 : 1], index, bp.part, ta + lo, ta + hi, dmin,
                                     ta + tmin, m.w0 + m.vw * tmin);
      if (!fc) continue;
      // Time to contact with the part itself (separation r_worker), velocities of the onset kept.
      const Vec2 dl = d0 + v * lo;
      const double touch_r = rw + extra;
      if (detail::core_dist2(core, dl) <= touch_r * touch_r) {
        fc->ttc = 0.0;
      } else if (auto touch = detail::core_chord(core, touch_r, dl, v); touch && touch->lo >= 0.0) {
        fc->ttc = touch->lo;
      }
    }
  }
  for (auto& f : found) {
    for (Conflict& c : f)
      c.pet = detail::box_post_encroachment(worker, pieces, c.part, c.begin, c.end,
                                            worker.start_time(), worker.end_time());
    out.insert(out.end(), f.begin(), f.end());
  }
}

/// Conflicts and closest approach of the worker with one body (a disk here;
/// a box in evaluate_box, a machine's part in evaluate_machine_part).
void evaluate_body(const Trajectory& worker, double rw, const MovingBody& body, double buffer,
                   std::size_t index, SafetyReport& out, bool summaries) {
  if (body.machine)
    return detail::evaluate_machine_part(worker, rw, body, buffer, index, out, summaries);
  BodySafety summary{index, kInf, 0.0, Vec2::Zero(), 0.0, 0};
  std::vector<Conflict> found;
  if (body.box) {
    evaluate_box(worker, rw, body, buffer, index, summary, found);
  } else {
    const double R = detail::body_shape(body, rw, buffer).R * (1.0 - 1e-9);
    const double slack = body.slack;
    const std::vector<double> ts =
        breakpoints(worker, body.trajectory, worker.start_time(), worker.end_time());
    for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
      const double ta = ts[i], tb = ts[i + 1], T = tb - ta;
      const PieceMotion m = piece_motion(worker, body.trajectory, ta, tb);
      const Vec2 d0 = m.w0 - m.b0, v = m.vw - m.vb;
      const double vv = v.squaredNorm();
      const double tmin = vv > 0.0 ? std::clamp(-d0.dot(v) / vv, 0.0, T) : 0.0;
      const double raw = (d0 + v * tmin).norm(), dmin = std::max(0.0, raw - slack);
      note_closest(summary, dmin, ta + tmin, m.w0 + m.vw * tmin);
      if (raw >= R) continue;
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
      if (Conflict* c = append_conflict(found, index, BodyPart::body, ta + lo, ta + hi, dmin,
                                        ta + tmin, m.w0 + m.vw * tmin))
        c->ttc = first_contact(d0 + v * lo, v, rw + body.radius + slack);
    }
    for (Conflict& c : found) c.pet = post_encroachment(worker, body.trajectory, c.begin, c.end);
  }
  // Time in conflict with any part: the union of the spans (a body's and its zone's may overlap).
  std::vector<std::pair<double, double>> spans;
  for (const Conflict& c : found) spans.emplace_back(c.begin, c.end);
  summary.exposure = union_length(std::move(spans));
  summary.conflicts = found.size();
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
  SITESIM_PLANNING_EXPECTS(worker_radius >= 0.0 && safety_buffer >= 0.0,
                           "evaluate_safety: worker radius and safety buffer must be >= 0");
  SafetyReport out;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    evaluate_body(worker, worker_radius, bodies[b], safety_buffer, b, out, true);
  }
  sort_conflicts(out);
  out.exposure = conflict_time(out.conflicts, bodies);
  return out;
}

SafetyReport evaluate_conflicts(const Trajectory& worker, double worker_radius,
                                const std::vector<MovingBody>& bodies, double safety_buffer) {
  SITESIM_PLANNING_EXPECTS(worker_radius >= 0.0 && safety_buffer >= 0.0,
                           "evaluate_conflicts: worker radius and safety buffer must be >= 0");
  SafetyReport out;
  if (worker.knots.empty()) return out;
  const double t0 = worker.start_time(), t1 = worker.end_time();
  const Box2 wbox = span_box(worker, t0, t1);
  const std::vector<double> cuts = screen_cuts(t0, t1);
  const std::vector<Box2> wboxes = chunk_boxes(worker, cuts);
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const double R = detail::body_shape(bodies[b], worker_radius, safety_buffer).reach;
    if (wbox.distance(span_box(bodies[b].trajectory, t0, t1)) >= R) continue;
    if (apart_throughout(wboxes, chunk_boxes(bodies[b].trajectory, cuts), R)) continue;
    evaluate_body(worker, worker_radius, bodies[b], safety_buffer, b, out, false);
  }
  sort_conflicts(out);
  out.exposure = conflict_time(out.conflicts, bodies);
  return out;
}

Trajectory naive_trajectory(const WorkerPath& path, double speed, double depart) {
  SITESIM_PLANNING_EXPECTS(speed > 0.0 && std::isfinite(speed),
                           "naive_trajectory: speed must be finite and > 0");
  Trajectory tr;
  for (std::size_t i = 0; i < path.points().size(); ++i) {
    tr.knots.push_back({depart + path.cum()[i] / speed, path.points()[i]});
  }
  return tr;
}

}  // namespace sitesim::planning
