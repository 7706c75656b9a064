#include "fuzz_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace sitesim::fuzz {
namespace {

using planning::PlanAction;
using planning::PlanStatus;
using planning::VelocityPlan;

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double edge_distance(const Vec2& p, const Polygon& poly) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.size(); ++i)
    d = std::min(d, point_segment_distance(p, poly[i], poly[(i + 1) % poly.size()]));
  return d;
}

// Crossing-number point-in-polygon test (the boundary itself is undecided:
// callers combine it with edge_distance).
bool inside(const Vec2& p, const Polygon& poly) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

// Samples of [a, b] at most `step` apart (at most 4096), ends included.
std::vector<Vec2> samples(const Vec2& a, const Vec2& b, double step, double* used) {
  const double len = (b - a).norm();
  const int n = std::clamp(static_cast<int>(std::ceil(len / step)), 1, 4096);
  if (used) *used = len / n;
  std::vector<Vec2> out;
  for (int k = 0; k <= n; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / n));
  return out;
}

double extent(const Polygon& boundary) {
  double m = 1.0;
  for (const Vec2& p : boundary) m = std::max({m, std::abs(p.x()), std::abs(p.y())});
  return m;
}

// The worker's own position at arc length s along its polyline.
Vec2 path_position(const std::vector<Vec2>& pts, double s) {
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const double len = (pts[i] - pts[i - 1]).norm();
    if (s <= len)
      return pts[i - 1] + (pts[i] - pts[i - 1]) * (len > 0.0 ? std::max(s, 0.0) / len : 0.0);
    s -= len;
  }
  return pts.back();
}

double path_length(const std::vector<Vec2>& pts) {
  double l = 0.0;
  for (std::size_t i = 1; i < pts.size(); ++i) l += (pts[i] - pts[i - 1]).norm();
  return l;
}

// A body's centre at time t: clamped outside its knots, linear between, the
// later knot winning at a jump.
Vec2 body_position(const planning::Trajectory& tr, double t) {
  const auto& k = tr.knots;
  if (k.empty()) return {0.0, 0.0};
  const auto after = std::upper_bound(k.begin(), k.end(), t,
                                      [](double x, const planning::Knot& n) { return x < n.t; });
  if (after == k.begin()) return k.front().p;
  if (after == k.end()) return k.back().p;
  const auto& k0 = *(after - 1);  // the last knot at or before t
  return k0.p + (after->p - k0.p) * ((t - k0.t) / (after->t - k0.t));
}

// The worker's arc length at time t under the plan (segments already checked contiguous).
double plan_arc_length(const VelocityPlan& plan, double t) {
  for (const auto& seg : plan.segments) {
    if (t <= seg.t1) {
      if (seg.action == PlanAction::stop || t <= seg.t0) return seg.s0;
      return seg.s0 + (seg.s1 - seg.s0) * (t - seg.t0) / (seg.t1 - seg.t0);
    }
  }
  return plan.segments.empty() ? 0.0 : plan.segments.back().s1;
}

bool close(double a, double b, double scale) { return std::abs(a - b) <= 1e-9 * (1.0 + scale); }

void check_shape(const VelocityPlan& plan, const PlanCheck& c, const std::string& mode) {
  const double length = path_length(c.points);
  const double scale = std::abs(plan.arrive) + length;
  require(std::isfinite(plan.depart) && std::isfinite(plan.arrive) && std::isfinite(plan.wait),
          "plan figures not finite", mode);
  require(close(plan.depart, c.depart, scale), "plan departs at another time", mode);
  double s = 0.0, t = plan.depart, wait = 0.0;
  for (const auto& seg : plan.segments) {
    std::ostringstream o;
    o.precision(17);
    o << mode << ": " << (seg.action == PlanAction::move ? "MOVE" : "STOP") << " s " << seg.s0
      << ".." << seg.s1 << " t " << seg.t0 << ".." << seg.t1 << " (segment "
      << (&seg - plan.segments.data()) << " of " << plan.segments.size() << ")";
    const std::string where = o.str();
    require(std::isfinite(seg.t0) && std::isfinite(seg.t1) && std::isfinite(seg.s0) &&
                std::isfinite(seg.s1),
            "segment not finite", where);
    require(close(seg.s0, s, scale) && close(seg.t0, t, scale), "segments not contiguous", where);
    require(seg.t1 > seg.t0, "segment without duration", where);
    if (seg.action == PlanAction::move) {
      require(seg.s1 > seg.s0 && close(seg.s1 - seg.s0, c.worker_speed * (seg.t1 - seg.t0), scale),
              "MOVE not at the worker's speed", where);
    } else {
      require(seg.s1 == seg.s0, "STOP moves", where);
      wait += seg.t1 - seg.t0;
    }
    s = seg.s1;
    t = seg.t1;
  }
  require(close(s, length, scale), "plan does not reach the goal", mode);
  require(close(t, plan.arrive, scale) && close(wait, plan.wait, scale), "arrive/wait inconsistent",
          mode);
  require(close(plan.arrive, plan.depart + length / c.worker_speed + plan.wait, scale),
          "arrive != depart + length / speed + wait", mode);
}

// Sample times over [depart, arrive]: uniform steps short enough that the
// relative motion stays below a small fraction of the smallest combined
// radius (at most 20000), plus every plan and body knot inside.
std::vector<double> sample_times(const VelocityPlan& plan, const PlanCheck& c) {
  double speed = c.worker_speed, r_min = std::numeric_limits<double>::infinity();
  for (const auto& b : c.bodies) {
    r_min = std::min(r_min, c.worker_radius + b.radius);
    for (std::size_t i = 1; i < b.trajectory.knots.size(); ++i) {
      const auto& k0 = b.trajectory.knots[i - 1];
      const auto& k1 = b.trajectory.knots[i];
      if (k1.t > k0.t)
        speed = std::max(speed, c.worker_speed + (k1.p - k0.p).norm() / (k1.t - k0.t));
    }
  }
  const double span = plan.arrive - plan.depart;
  const int n = std::clamp(static_cast<int>(std::ceil(span * speed * 4.0 / r_min)), 1, 20000);
  std::vector<double> ts;
  for (int k = 0; k <= n; ++k) ts.push_back(plan.depart + span * k / n);
  for (const auto& seg : plan.segments) ts.push_back(seg.t1);
  for (const auto& b : c.bodies)
    for (const auto& k : b.trajectory.knots)
      if (k.t > plan.depart && k.t < plan.arrive) ts.push_back(k.t);
  return ts;
}

void check_separation(const VelocityPlan& plan, const PlanCheck& c, const std::string& mode) {
  // A conflict is an interval of positive length (safety.h): a trip of length
  // 0 takes no time and cannot have one, wherever the bodies stand.
  if (c.bodies.empty() || !(plan.arrive > plan.depart)) return;
  for (double t : sample_times(plan, c)) {
    const Vec2 w = path_position(c.points, plan_arc_length(plan, t));
    for (std::size_t i = 0; i < c.bodies.size(); ++i) {
      const auto& b = c.bodies[i];
      const double R = c.worker_radius + b.radius + c.safety_buffer;
      const double d = (w - body_position(b.trajectory, t)).norm();
      if (d < R * (1.0 - 1e-6)) {
        std::ostringstream o;
        o.precision(17);
        o << mode << ": at t=" << t << " worker " << describe(w) << " is " << d << " from body "
          << i << " (combined radius " << R << ")";
        violated("a plan reported safe conflicts with a body", o.str());
      }
    }
  }
}

}  // namespace

void violated(const std::string& what, const std::string& detail) {
  std::fprintf(stderr, "planner_fuzz: invariant violated: %s: %s\n", what.c_str(), detail.c_str());
  std::abort();
}

bool finite(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

std::string describe(const Vec2& p) {
  std::ostringstream o;
  o.precision(17);
  o << "(" << p.x() << ", " << p.y() << ")";
  return o.str();
}

Verdict segment_free(const Vec2& a, const Vec2& b, const Polygon& boundary,
                     const std::vector<Polygon>& walls, double step) {
  const double tol = 1e-6 * extent(boundary);
  for (const Vec2& p : samples(a, b, step, nullptr)) {
    if (!finite(p)) return {false, "not finite " + describe(p)};
    if (!inside(p, boundary) && edge_distance(p, boundary) > tol)
      return {false, "outside the site at " + describe(p)};
    for (std::size_t i = 0; i < walls.size(); ++i)
      if (inside(p, walls[i]) && edge_distance(p, walls[i]) > tol)
        return {false, "inside obstacle " + std::to_string(i) + " at " + describe(p)};
  }
  return {};
}

SampledDistance sampled_wall_distance(const Vec2& a, const Vec2& b, const Polygon& boundary,
                                      const std::vector<Polygon>& walls, double step) {
  SampledDistance out{std::numeric_limits<double>::infinity(), 0.0};
  for (const Vec2& p : samples(a, b, step, &out.step)) {
    out.min = std::min(out.min, edge_distance(p, boundary));
    for (const Polygon& w : walls) out.min = std::min(out.min, edge_distance(p, w));
  }
  return out;
}

void check_plan(const VelocityPlan& plan, const PlanCheck& check, double horizon,
                const char* mode) {
  require(plan.status != PlanStatus::unreachable, "a non-empty path reported unreachable", mode);
  check_shape(plan, check, mode);
  if (plan.status != PlanStatus::safe) return;
  require(plan.arrive <= horizon * (1.0 + 1e-12), "a safe plan arrives after the horizon", mode);
  check_separation(plan, check, mode);
}

}  // namespace sitesim::fuzz
