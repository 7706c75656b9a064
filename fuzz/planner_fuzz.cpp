// libFuzzer target: the fuzz input decodes to a small site (square boundary,
// a few rectangles and triangles), a worker trip and a few scripted moving
// bodies; the planner builds the roadmap, finds the path and plans the
// STOP/MOVE velocity profile in both modes (docs/fuzzing.md). Everything the
// planner returns is re-checked here by independent means (own interpolation
// and distances, fine time sampling), never by the planner's own helpers.
#include "fuzz_checks.h"

#include "sitesim/planning/moving_body.h"
#include "sitesim/planning/path_search.h"
#include "sitesim/planning/roadmap.h"
#include "sitesim/planning/velocity_plan.h"

#include <fuzzer/FuzzedDataProvider.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace {

using namespace sitesim::planning;
using sitesim::fuzz::require;

struct Scene {
  Polygon boundary;
  std::vector<Polygon> obstacles;
  RoadmapOptions roadmap;
  Vec2 start{0.0, 0.0}, goal{0.0, 0.0};
  double worker_radius = 0.5, worker_speed = 1.0, depart = 0.0;
  PlanOptions plan;
  std::vector<MovingBody> bodies;
};

Vec2 point_in(FuzzedDataProvider& in, double w) {
  const double x = in.ConsumeFloatingPointInRange(0.0, w);
  return {x, in.ConsumeFloatingPointInRange(0.0, w)};
}

// A rectangle or a triangle inside the square [0, w]^2 (skipped when degenerate:
// build_roadmap's contract is simple polygons, which the loader guarantees).
void add_obstacle(FuzzedDataProvider& in, double w, std::vector<Polygon>& out) {
  Polygon p;
  if (in.ConsumeBool()) {
    const Vec2 a = point_in(in, w), b = point_in(in, w);
    const Vec2 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
    p = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
  } else {
    p = {point_in(in, w), point_in(in, w), point_in(in, w)};
  }
  if (!simple_polygon_defect(p) && std::abs(signed_area(p)) > 1e-3 * w) out.push_back(p);
}

// A scripted body as the scenario's equipment: a route of 2-4 points at a
// bounded speed, total route length at least 1 (shorter periodic routes are a
// scale limit of the loader, not a planning question).
void add_body(FuzzedDataProvider& in, double w, double horizon, std::vector<MovingBody>& out) {
  RouteMotion m;
  const int n = in.ConsumeIntegralInRange(2, 4);
  for (int i = 0; i < n; ++i) m.route.push_back(point_in(in, w));
  double length = 0.0;
  for (int i = 1; i < n; ++i) length += (m.route[i] - m.route[i - 1]).norm();
  if (length < 1.0) return;
  m.speed = in.ConsumeFloatingPointInRange(0.1, 8.0);
  m.pattern = static_cast<MotionPattern>(in.ConsumeIntegralInRange(0, 2));
  m.start = in.ConsumeFloatingPointInRange(0.0, 60.0);
  if (in.ConsumeBool()) m.until = m.start + in.ConsumeFloatingPointInRange(0.1, 200.0);
  m.dwell = in.ConsumeBool() ? in.ConsumeFloatingPointInRange(0.0, 20.0) : 0.0;
  MovingBody b;
  b.id = "body" + std::to_string(out.size());
  b.radius = in.ConsumeFloatingPointInRange(0.2, 5.0);
  b.trajectory = route_trajectory(m, horizon);
  out.push_back(std::move(b));
}

Scene decode(FuzzedDataProvider& in) {
  Scene s;
  const double w = in.ConsumeFloatingPointInRange(10.0, 200.0);
  s.boundary = {{0.0, 0.0}, {w, 0.0}, {w, w}, {0.0, w}};
  // At most ~1000 boundary samples: the roadmap's cost, not its correctness.
  s.roadmap.sample_spacing = in.ConsumeFloatingPointInRange(w / 250.0, w / 5.0);
  s.roadmap.convexify = in.ConsumeBool();
  const int obstacles = in.ConsumeIntegralInRange(0, 4);
  for (int i = 0; i < obstacles; ++i) add_obstacle(in, w, s.obstacles);
  s.start = point_in(in, w);
  s.goal = point_in(in, w);
  s.worker_radius = in.ConsumeFloatingPointInRange(0.2, 2.0);
  s.worker_speed = in.ConsumeFloatingPointInRange(0.3, 3.0);
  s.depart = in.ConsumeFloatingPointInRange(0.0, 100.0);
  s.plan.safety_buffer = in.ConsumeFloatingPointInRange(0.0, 2.0);
  const double body_horizon = 400.0;
  if (in.ConsumeBool()) s.plan.horizon = s.depart + in.ConsumeFloatingPointInRange(1.0, 300.0);
  const int bodies = in.ConsumeIntegralInRange(0, 3);
  for (int i = 0; i < bodies; ++i) add_body(in, w, body_horizon, s.bodies);
  return s;
}

// PLANNER_FUZZ_PRINT=1 prints the decoded scene (to triage a finding).
void print(const Scene& s) {
  if (!std::getenv("PLANNER_FUZZ_PRINT")) return;
  auto poly = [](const Polygon& p) {
    std::string o = "[";
    for (const Vec2& v : p) o += sitesim::fuzz::describe(v) + " ";
    return o + "]";
  };
  std::fprintf(stderr, "boundary %s spacing %.17g convexify %d\n", poly(s.boundary).c_str(),
               s.roadmap.sample_spacing, int(s.roadmap.convexify));
  for (const Polygon& o : s.obstacles) std::fprintf(stderr, "obstacle %s\n", poly(o).c_str());
  std::fprintf(stderr,
               "worker %s -> %s radius %.17g speed %.17g depart %.17g buffer %.17g horizon %.17g\n",
               sitesim::fuzz::describe(s.start).c_str(), sitesim::fuzz::describe(s.goal).c_str(),
               s.worker_radius, s.worker_speed, s.depart, s.plan.safety_buffer, s.plan.horizon);
  for (const MovingBody& b : s.bodies) {
    std::fprintf(stderr, "body %s radius %.17g knots", b.id.c_str(), b.radius);
    for (const Knot& k : b.trajectory.knots)
      std::fprintf(stderr, " %.17g:%s", k.t, sitesim::fuzz::describe(k.p).c_str());
    std::fprintf(stderr, "\n");
  }
}

// Every roadmap edge lies in free space; its length and clearance agree with
// sampled distances to the walls.
void check_roadmap(const Roadmap& rm, const Scene& s, const std::vector<Polygon>& walls) {
  const auto& v = rm.vertices();
  for (const RoadmapEdge& e : rm.edges()) {
    require(e.a != e.b && e.a >= 0 && e.b >= 0 && e.a < int(v.size()) && e.b < int(v.size()),
            "edge ends");
    const Vec2 a = v[e.a], b = v[e.b];
    require(sitesim::fuzz::finite(a) && sitesim::fuzz::finite(b), "vertex not finite");
    require(std::abs(e.length - (b - a).norm()) <= 1e-9 * (1.0 + e.length) && e.length > 0.0,
            "edge length");
    const auto free =
        sitesim::fuzz::segment_free(a, b, s.boundary, walls, s.roadmap.sample_spacing / 2.0);
    require(free.ok, "roadmap edge leaves free space", free.detail);
    const auto d = sitesim::fuzz::sampled_wall_distance(a, b, s.boundary, walls,
                                                        s.roadmap.sample_spacing / 2.0);
    const double tol = 1e-7 * (1.0 + s.boundary[1].x());
    const std::string what = "edge " + sitesim::fuzz::describe(a) + "-" +
                             sitesim::fuzz::describe(b) + " clearance " +
                             std::to_string(e.clearance) + ", sampled " + std::to_string(d.min);
    require(e.clearance >= 0.0 && e.clearance <= d.min + tol,
            "edge clearance above a sampled distance", what);
    require(e.clearance >= d.min - d.step / 2.0 - tol, "edge clearance below the sampled distances",
            what);
  }
}

// A found path joins start to goal through free space with its stated length.
void check_path(const PathResult& p, const Scene& s, const std::vector<Polygon>& walls) {
  if (p.status != PathStatus::found) {
    require(p.points.empty(), "a path without status found has points");
    return;
  }
  require(p.points.size() >= 2 || (p.points.size() == 1 && s.start == s.goal), "path too short");
  require(p.points.front() == s.start && p.points.back() == s.goal, "path ends");
  double length = 0.0;
  for (std::size_t i = 1; i < p.points.size(); ++i) {
    const auto free = sitesim::fuzz::segment_free(p.points[i - 1], p.points[i], s.boundary, walls,
                                                  s.roadmap.sample_spacing / 8.0);
    require(free.ok, "path leaves free space", free.detail);
    length += (p.points[i] - p.points[i - 1]).norm();
  }
  require(std::abs(length - p.length) <= 1e-9 * (1.0 + length), "path length");
}

void check_plans(const Scene& s, const std::vector<Vec2>& points) {
  const WorkerPath path(points);
  const sitesim::fuzz::PlanCheck check{points,         s.bodies, s.worker_radius,
                                       s.worker_speed, s.depart, s.plan.safety_buffer};
  PlanOptions exact = s.plan, paper = s.plan;
  exact.mode = PlanMode::exact;
  paper.mode = PlanMode::paper;
  const VelocityPlan e =
      plan_velocity(path, s.bodies, s.worker_radius, s.worker_speed, s.depart, exact);
  const VelocityPlan p =
      plan_velocity(path, s.bodies, s.worker_radius, s.worker_speed, s.depart, paper);
  sitesim::fuzz::check_plan(e, check, s.plan.horizon, "exact");
  sitesim::fuzz::check_plan(p, check, s.plan.horizon, "paper");
  // The exact planner is optimal among STOP/MOVE plans that avoid the exact
  // regions; the paper's plan is one of those (it avoids their bounding boxes).
  if (p.status == PlanStatus::safe) {
    require(e.status == PlanStatus::safe, "paper plan safe but exact plan not");
    require(e.arrive <= p.arrive + 1e-6 * (1.0 + p.arrive),
            "exact plan arrives after the paper plan");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const Scene s = decode(in);
  print(s);
  const Roadmap rm = build_roadmap(s.boundary, s.obstacles, s.roadmap);
  const std::vector<Polygon>& walls = rm.obstacles();  // convex hulls when convexify
  check_roadmap(rm, s, walls);
  PathQuery q;
  q.start = s.start;
  q.goal = s.goal;
  q.min_clearance = s.worker_radius;
  const PathResult found = shortest_path(rm, q);
  check_path(found, s, walls);
  if (found.status == PathStatus::found) {
    check_plans(s, found.points);
  } else {
    // No roadmap path: plan a straight walk instead, so the velocity planner
    // is exercised on every input (it does not need free space).
    check_plans(s, {s.start, s.goal});
  }
  return 0;
}
