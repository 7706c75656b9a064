// Safety evaluation of a worker trajectory against an articulated machine's
// part (docs/spacetime.md, "Articulated machines"): per interval between the
// worker's knots and the part's slice ends, the part is its slice's stand-in
// (translating along its chord) grown by the slice's bound. In the stand-in's
// frame the worker moves on a segment: conflicts are the grown stand-in's
// chord (closed form, as for a box body); the separation is FCL's distance
// between a box stand-in and that relative segment (closed form for a disk),
// minus the bound: a lower bound on the true distance.
#include "sitesim/planning/conflict_time.h"

#include "body_pieces.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace sitesim::planning::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A box part's shape at the stand-in's pose centred at the origin (1 unit
/// thick about z = 0).
fcl::CollisionObjectd part_object(const BodyPiece& bp) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() =
      fcl::AngleAxisd(std::atan2(bp.h.y(), bp.h.x()), fcl::Vector3d::UnitZ()).toRotationMatrix();
  return fcl::CollisionObjectd(std::make_shared<fcl::Boxd>(2.0 * bp.ha, 2.0 * bp.hb, 1.0), tf);
}

/// The worker's centre path w0 -> w1 as a capsule of radius 0 (FCL's
/// capsule lies along its z axis: turned into the plane).
fcl::CollisionObjectd segment_object(const Vec2& w0, const Vec2& w1) {
  const Vec2 d = w1 - w0, mid = 0.5 * (w0 + w1);
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = fcl::Vector3d(mid.x(), mid.y(), 0.0);
  if (d.norm() > 0.0)
    tf.linear() =
        fcl::Quaterniond::FromTwoVectors(fcl::Vector3d::UnitZ(), fcl::Vector3d(d.x(), d.y(), 0.0))
            .toRotationMatrix();
  return fcl::CollisionObjectd(std::make_shared<fcl::Capsuled>(0.0, d.norm()), tf);
}

/// (tau, distance) of the closest approach of the worker's offset from the
/// stand-in's centre (d0 + v tau, tau in [0, T]) to the stand-in's shape.
std::pair<double, double> closest(const BodyPiece& bp, const Vec2& d0, const Vec2& v, double T) {
  // Crossing the shape: distance 0 where it enters (closed form).
  if (auto c = core_chord(bp.core(), std::max(bp.radius, 1e-300), d0, v);
      c && c->hi > 0.0 && c->lo < T)
    return {std::clamp(c->lo, 0.0, T), 0.0};
  if (!bp.boxed()) {
    // A disk part: the segment's distance to its centre, less its radius
    // (closed form; FCL's GJK on a cylinder converges only to its tolerance).
    const double vv = v.squaredNorm();
    const double tau = vv > 0.0 ? std::clamp(-d0.dot(v) / vv, 0.0, T) : 0.0;
    return {tau, std::max(0.0, (d0 + v * tau).norm() - bp.radius)};
  }
  const fcl::CollisionObjectd part = part_object(bp);
  const fcl::CollisionObjectd seg = segment_object(d0, d0 + v * T);
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  // FCL's independent GJK: the libccd one overestimates a segment's distance
  // to a box by up to decimetres, which would make this bound unsafe.
  request.gjk_solver_type = fcl::GJKSolverType::GST_INDEP;
  fcl::DistanceResultd result;
  fcl::distance(&part, &seg, request, result);
  const double vv = v.squaredNorm();
  const Vec2 p(result.nearest_points[1].x(), result.nearest_points[1].y());
  const double tau = vv > 0.0 ? std::clamp((p - d0).dot(v) / vv, 0.0, T) : 0.0;
  return {tau, std::max(0.0, result.min_distance)};
}

}  // namespace

void evaluate_machine_part(const Trajectory& worker, double rw, const MovingBody& body,
                           double buffer, std::size_t index, SafetyReport& out, bool summaries) {
  BodySafety summary{index, kInf, 0.0, Vec2::Zero(), 0.0, 0};
  std::vector<Conflict> found;
  if (!worker.knots.empty()) {
    const double ws = worker.start_time(), we = worker.end_time();
    const std::vector<BodyPiece> pieces = body_pieces(body, rw, buffer, ws, we);
    std::vector<double> ts{ws, we};
    for (const Knot& k : worker.knots) ts.push_back(k.t);
    for (const BodyPiece& bp : pieces) {
      if (bp.mp.ta > ws && bp.mp.ta < we) ts.push_back(bp.mp.ta);
      if (bp.mp.tb > ws && bp.mp.tb < we) ts.push_back(bp.mp.tb);
    }
    std::sort(ts.begin(), ts.end());
    ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
    std::size_t k = 0;
    for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
      const double ta = ts[i], tb = ts[i + 1], T = tb - ta, tm = 0.5 * (ta + tb);
      if (!(T > 0.0)) continue;
      while (k + 1 < pieces.size() && pieces[k].mp.tb <= tm) ++k;
      const BodyPiece& bp = pieces[k];
      if (!(bp.mp.ta <= tm && tm < bp.mp.tb)) continue;  // the part does not exist then
      const Vec2 vw = worker.velocity(tm), w0 = worker.position(tm) - vw * (tm - ta);
      // The worker's offset from the stand-in's centre: d0 + vr tau.
      // (A standing piece may start at -inf: no product with its zero velocity.)
      const Vec2 at_ta = bp.mp.w.isZero() ? bp.mp.pa : Vec2(bp.mp.pa + bp.mp.w * (ta - bp.mp.ta));
      const Vec2 d0 = w0 - at_ta, vr = vw - bp.mp.w;
      // Within R (1 - 1e-9) of the grown stand-in's core, as for box bodies.
      const double R = bp.R * (1.0 - 1e-9);
      auto c = core_chord(bp.core(), R, d0, vr);
      // The chord is the whole line's: a conflict only where it meets [0, T].
      if (c && !(std::max(0.0, c->lo) < std::min(T, c->hi))) c.reset();
      // FCL only where it can matter: in a conflict, or (for the summary)
      // where the closest approach can beat the least so far (the distance to
      // the core's centre less its half-diagonal and radius bounds it below).
      if (!c) {
        if (!summaries) continue;
        const double coarse =
            distance(Segment{d0, d0 + vr * T}, Segment{Vec2::Zero(), Vec2::Zero()}) -
            std::hypot(bp.ha, bp.hb) - bp.radius - bp.grow;
        if (coarse >= summary.min_separation) continue;
      }
      const auto [tau, dist] = closest(bp, d0, vr, T);
      const double sep = std::max(0.0, dist - bp.grow);
      if (sep < summary.min_separation)
        summary.min_separation = sep, summary.min_time = ta + tau, summary.at = w0 + vw * tau;
      if (!c) continue;
      const double lo = std::max(0.0, c->lo), hi = std::min(T, c->hi);
      if (hi <= lo) continue;
      if (!found.empty() && ta + lo <= found.back().end + 1e-9) {
        Conflict& fc = found.back();
        fc.end = ta + hi;
        if (sep < fc.min_separation)
          fc.min_separation = sep, fc.min_time = ta + tau, fc.at = w0 + vw * tau;
        continue;
      }
      Conflict fc;
      fc.body = index;
      fc.part = body.part;
      fc.begin = ta + lo;
      fc.end = ta + hi;
      fc.min_separation = sep;
      fc.min_time = ta + tau;
      fc.at = w0 + vw * tau;
      // Time to contact with the grown stand-in (the worker's radius from it), velocities of the onset kept.
      const Vec2 dl = d0 + vr * lo;
      const double touch_r = rw + bp.radius + bp.grow;
      if (core_dist2(bp.core(), dl) <= touch_r * touch_r) {
        fc.ttc = 0.0;
      } else if (auto touch = core_chord(bp.core(), touch_r, dl, vr); touch && touch->lo >= 0.0) {
        fc.ttc = touch->lo;
      }
      found.push_back(fc);
    }
  }
  std::vector<std::pair<double, double>> spans;
  for (const Conflict& c : found) spans.emplace_back(c.begin, c.end);
  summary.exposure = union_length(std::move(spans));  // the report's: conflict_time, by the caller
  summary.conflicts = found.size();
  if (summaries) out.bodies.push_back(summary);
  out.conflicts.insert(out.conflicts.end(), found.begin(), found.end());
}

}  // namespace sitesim::planning::detail
