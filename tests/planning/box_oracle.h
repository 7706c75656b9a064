#pragma once
// Oracles for box bodies, independent of the planner's closed forms: the
// heading by the format's rule read straight off the knots, the exact
// point-to-rectangle distance by Boost.Geometry, random box instances and a
// fine-grid (s, t) reachability search against the true box.
#include "sitesim/planning/velocity_plan.h"

#include "velocity_oracle.h"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include <cmath>
#include <optional>
#include <random>
#include <vector>

namespace sitesim::planning::box_oracle {

/// Heading at time t: the direction of the knot pair holding t when it moves
/// (its opposite when the pair is driven backwards: Knot::reverse of its
/// first knot); standing, the last travel's before t; before any travel, the
/// first travel's (or the body's initial heading); +x when it never moves.
inline Vec2 heading(const MovingBody& b, double t) {
  const auto& k = b.trajectory.knots;
  auto moving = [&](std::size_t i) {
    return k[i + 1].t > k[i].t && (k[i + 1].p - k[i].p).norm() > 1e-12;
  };
  auto facing = [&](std::size_t i) {
    const Vec2 d = (k[i + 1].p - k[i].p).normalized();
    return k[i].reverse ? Vec2(-d) : d;
  };
  std::optional<std::size_t> last, first;
  for (std::size_t i = 0; i + 1 < k.size(); ++i) {
    if (!moving(i)) continue;
    if (!first) first = i;
    if (k[i].t <= t) last = i;
  }
  if (last) return facing(*last);
  if (b.initial_heading) return *b.initial_heading;
  if (first) return facing(*first);
  return Vec2(1.0, 0.0);
}

/// Distance from p to the oriented rectangle centred at c, unit heading h,
/// half-length a along h and half-width w across (Boost.Geometry).
inline double rectangle_distance(const Vec2& p, const Vec2& c, const Vec2& h, double a, double w) {
  namespace bg = boost::geometry;
  using P = bg::model::d2::point_xy<double>;
  const Vec2 n(-h.y(), h.x());
  bg::model::polygon<P, false> poly;  // counter-clockwise
  for (const auto& [x, y] :
       {std::pair(a, -w), std::pair(a, w), std::pair(-a, w), std::pair(-a, -w), std::pair(a, -w)}) {
    const Vec2 q = c + h * x + n * y;
    bg::append(poly.outer(), P(q.x(), q.y()));
  }
  return bg::distance(P(p.x(), p.y()), poly);
}

/// True when a knot pair driven backwards and moving holds t (closed: at
/// its ends too, so the oracle never misses the zone at an instant).
inline bool reversing(const MovingBody& b, double t) {
  const auto& k = b.trajectory.knots;
  for (std::size_t i = 0; i + 1 < k.size(); ++i)
    if (k[i].reverse && k[i + 1].t > k[i].t && k[i].t <= t && t <= k[i + 1].t &&
        (k[i + 1].p - k[i].p).norm() > 1e-12)
      return true;
  return false;
}

/// Distance from p to the reversing zone at t (the rectangle reversing_zone
/// long, the footprint's width, behind the rear), +inf while it has none.
inline double zone_separation(const MovingBody& b, const Vec2& p, double t) {
  if (!b.box || b.reversing_zone <= 0.0 || !reversing(b, t)) return INFINITY;
  const Vec2 h = heading(b, t),
             c = b.trajectory.position(t) - h * (0.5 * b.box->length + 0.5 * b.reversing_zone);
  return rectangle_distance(p, c, h, 0.5 * b.reversing_zone, 0.5 * b.box->width);
}

/// Distance from p to the body at time t: to its rectangle (0 inside) for a
/// box, to its centre for a disk.
inline double separation(const MovingBody& b, const Vec2& p, double t) {
  const Vec2 c = b.trajectory.position(t);
  if (!b.box) return (p - c).norm();
  return rectangle_distance(p, c, heading(b, t), 0.5 * b.box->length, 0.5 * b.box->width);
}

/// The smaller of separation() and zone_separation(): what the worker must keep.
inline double nearest(const MovingBody& b, const Vec2& p, double t) {
  return std::min(separation(b, p, t), zone_separation(b, p, t));
}

/// The distance below which the worker conflicts with the body.
inline double threshold(const MovingBody& b, double rw, double buffer) {
  return rw + buffer + (b.box ? 0.0 : b.radius);
}

/// A random instance like oracle::random_instance, with box bodies (length
/// 2..9, width 1..3) driving back and forth between 2-3 random points.
inline oracle::Instance random_box_instance(std::mt19937& rng) {
  std::uniform_real_distribution<double> len(2.0, 9.0), wid(1.0, 3.0);
  std::uniform_int_distribution<int> nbody(1, 3);
  oracle::Instance in = oracle::random_worker(rng);
  const int n = nbody(rng);
  for (int b = 0; b < n; ++b) {
    const RouteMotion m = oracle::random_route(rng, 0.5, 2.5);
    MovingBody body{"b" + std::to_string(b), 0.0, route_trajectory(m, 400.0)};
    body.box = BoxFootprint{len(rng), wid(rng)};
    in.bodies.push_back(body);
  }
  return in;
}

/// random_box_instance with reversing: each leg of a body's route driven
/// backwards with probability 1/2 (back-and-forth: the way out; loop: the
/// closing leg too) and a reversing zone 1..6 long behind it.
inline oracle::Instance random_reversing_instance(std::mt19937& rng) {
  std::uniform_real_distribution<double> len(2.0, 9.0), wid(1.0, 3.0), zone(1.0, 6.0), u(0.0, 1.0);
  std::uniform_int_distribution<int> nbody(1, 3);
  oracle::Instance in = oracle::random_worker(rng);
  const int n = nbody(rng);
  for (int b = 0; b < n; ++b) {
    RouteMotion m = oracle::random_route(rng, 0.5, 2.5, true);
    for (std::size_t k = 0; k < m.route.size(); ++k)
      m.reverse.push_back((k > 0 || m.pattern == MotionPattern::loop) && u(rng) < 0.5);
    MovingBody body{"b" + std::to_string(b), 0.0, route_trajectory(m, 400.0),
                    BoxFootprint{len(rng), wid(rng)}, first_leg_heading(m)};
    body.reversing_zone = zone(rng);
    in.bodies.push_back(body);
  }
  return in;
}

/// The same bodies as disks of the circumscribed radius.
inline std::vector<MovingBody> circumscribed(const std::vector<MovingBody>& bodies) {
  std::vector<MovingBody> out;
  for (const MovingBody& b : bodies) {
    out.push_back({b.id, b.box ? std::hypot(0.5 * b.box->length, 0.5 * b.box->width) : b.radius,
                   b.trajectory});
  }
  return out;
}

/// oracle::grid_arrival with the true separation (cells free when every body
/// is at least threshold + margin away at the grid time).
inline std::optional<double> grid_arrival(const oracle::Instance& in, double dt, double margin,
                                          bool conservative, double until) {
  return oracle::grid_search(in, dt, conservative, until, [&](const Vec2& p, double t) {
    for (const auto& b : in.bodies) {
      // Cheap reject first: the centre farther than the circumradius + threshold.
      const double reach =
          threshold(b, in.rw, in.buffer) + margin +
          (b.box ? std::hypot(0.5 * b.box->length + b.reversing_zone, 0.5 * b.box->width) : 0.0);
      if ((p - b.trajectory.position(t)).norm() >= reach) continue;
      if (nearest(b, p, t) < threshold(b, in.rw, in.buffer) + margin) return false;
    }
    return true;
  });
}

/// The least of clearance(body, worker position, t) over `bodies` and the
/// plan's instants every `step` s: the sampling oracle's loop, whatever the
/// bodies' model (these boxes, or another test's true accelerating bodies).
template <class Bodies, class Clearance>
double sampled_min(const WorkerPath& path, const VelocityPlan& p, const Bodies& bodies,
                   Clearance&& clearance, double step = 0.01) {
  const Trajectory tr = plan_trajectory(path, p);
  double worst = INFINITY;
  for (double t = p.depart; t <= p.arrive; t += step) {
    const Vec2 q = tr.position(t);
    for (const auto& b : bodies) worst = std::min(worst, clearance(b, q, t));
  }
  return worst;
}

/// Smallest separation minus threshold over the plan, sampled every `step` s.
inline double sampled_clearance(const oracle::Instance& in, const VelocityPlan& p,
                                double step = 0.01) {
  return sampled_min(
      in.path, p, in.bodies,
      [&](const MovingBody& b, const Vec2& q, double t) {
        return nearest(b, q, t) - threshold(b, in.rw, in.buffer);
      },
      step);
}

}  // namespace sitesim::planning::box_oracle
