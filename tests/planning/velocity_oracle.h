#pragma once
// Shared oracles of the velocity-planner tests: random instances, a fine-grid
// (s, t) reachability search (conservative and optimistic) and a sampled
// clearance check of a plan.
#include "sitesim/planning/velocity_plan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace sitesim::planning::oracle {

struct Instance {
  WorkerPath path;
  std::vector<MovingBody> bodies;
  double rw, v, depart, buffer;
};

/// The worker's side of a random instance, no bodies yet: a path of 1-3
/// random segments in [0, 20]^2, radius 0.3..0.8, speed 1..2, departure 0..5,
/// buffer 0..0.5.
inline Instance random_worker(std::mt19937& rng) {
  std::uniform_real_distribution<double> xy(0.0, 20.0), u(0.0, 1.0);
  std::uniform_int_distribution<int> nseg(1, 3);
  std::vector<Vec2> pts;
  for (int k = 0; k <= nseg(rng); ++k) pts.emplace_back(xy(rng), xy(rng));
  return {WorkerPath(pts), {}, 0.3 + 0.5 * u(rng), 1.0 + u(rng), 5.0 * u(rng), 0.5 * u(rng)};
}

/// A body's random scripted route: 2-3 points in [0, 20]^2 at a speed in
/// [speed_lo, speed_hi], back and forth (or, with `any_pattern`, a loop half
/// the time), starting at 0..10 s and dwelling 0..2 s at the ends 30% of the time.
inline RouteMotion random_route(std::mt19937& rng, double speed_lo, double speed_hi,
                                bool any_pattern = false) {
  std::uniform_real_distribution<double> xy(0.0, 20.0), sp(speed_lo, speed_hi), u(0.0, 1.0);
  std::uniform_int_distribution<int> nroute(2, 3);
  RouteMotion m;
  for (int k = nroute(rng); k > 0; --k) m.route.emplace_back(xy(rng), xy(rng));
  m.speed = sp(rng);
  m.pattern = !any_pattern || u(rng) < 0.5 ? MotionPattern::back_and_forth : MotionPattern::loop;
  m.start = 10.0 * u(rng);
  m.dwell = u(rng) < 0.3 ? 2.0 * u(rng) : 0.0;
  return m;
}

inline Instance random_instance(std::mt19937& rng) {
  std::uniform_real_distribution<double> rad(0.5, 2.0);
  std::uniform_int_distribution<int> nbody(2, 4);
  Instance in = random_worker(rng);
  const int n = nbody(rng);
  for (int b = 0; b < n; ++b) {
    const RouteMotion m = random_route(rng, 0.5, 2.5);
    in.bodies.push_back({"b" + std::to_string(b), rad(rng), route_trajectory(m, 400.0)});
  }
  return in;
}

inline double max_body_speed(const std::vector<MovingBody>& bodies) {
  double vmax = 0.0;
  for (const auto& b : bodies) {
    for (std::size_t k = 0; k + 1 < b.trajectory.knots.size(); ++k) {
      const auto& a = b.trajectory.knots[k];
      const auto& c = b.trajectory.knots[k + 1];
      if (c.t > a.t) vmax = std::max(vmax, (c.p - a.p).norm() / (c.t - a.t));
    }
  }
  return vmax;
}

/// Earliest arrival on the grid s_i = i v dt, t_k = depart + k dt with MOVE
/// (i, k) -> (i+1, k+1) and STOP (i, k) -> (i, k+1), a cell being free when
/// free(worker position, t) holds; the last cell is the path's end (ceil:
/// conservative) or short of it (floor: optimistic). nullopt when the goal is
/// not reached by `until`. Each grid time's cells are asked in order of s.
template <class Free>
std::optional<double> grid_search(const Instance& in, double dt, bool conservative, double until,
                                  Free&& free) {
  const double ds = in.v * dt, L = in.path.length();
  const auto N = static_cast<std::size_t>(conservative ? std::ceil(L / ds) : std::floor(L / ds));
  std::vector<Vec2> pos(N + 1);
  for (std::size_t i = 0; i <= N; ++i) pos[i] = in.path.position(std::min(double(i) * ds, L));
  std::vector<char> cur(N + 1, 0), nxt(N + 1, 0);
  cur[0] = free(pos[0], in.depart);
  if (cur[0] && N == 0) return in.depart;
  const auto K = static_cast<std::size_t>(std::ceil((until - in.depart) / dt));
  for (std::size_t k = 1; k <= K; ++k) {
    const double t = in.depart + double(k) * dt;
    bool any = false;
    for (std::size_t i = 0; i <= N; ++i) {
      nxt[i] = (cur[i] || (i > 0 && cur[i - 1])) && free(pos[i], t);
      any = any || nxt[i];
    }
    if (nxt[N]) return t;
    if (!any) return std::nullopt;
    std::swap(cur, nxt);
  }
  return std::nullopt;
}

/// grid_search for disks: a cell is free when every body is at least
/// R + margin away (margin > 0: conservative, < 0: optimistic).
inline std::optional<double> grid_arrival(const Instance& in, double dt, double margin,
                                          bool conservative, double until) {
  std::vector<double> R;
  for (const auto& b : in.bodies) R.push_back(in.rw + b.radius + in.buffer + margin);
  std::vector<Vec2> at(in.bodies.size());
  double placed = NAN;  // the bodies are placed once per grid time
  return grid_search(in, dt, conservative, until, [&](const Vec2& p, double t) {
    if (!(t == placed)) {
      for (std::size_t b = 0; b < in.bodies.size(); ++b)
        at[b] = in.bodies[b].trajectory.position(t);
      placed = t;
    }
    for (std::size_t b = 0; b < in.bodies.size(); ++b)
      if ((p - at[b]).squaredNorm() < R[b] * R[b]) return false;
    return true;
  });
}

/// What the exact-plan oracles ask of a plan `e` between the grids'
/// arrivals (conservative `cons`, optimistic `opt`): a safe plan keeps
/// clearance() >= -1e-6 and, arriving by `until`, is never earlier than the
/// optimistic grid allows (one step dt: every STOP/MOVE plan maps onto it);
/// a plan that is not safe is unavoidable; where the conservative grid
/// arrives (a collision-free plan), the plan is safe and no later. `tally`
/// counts the safe plans and those of them that wait.
struct PlanTally {
  int safe = 0, waited = 0;
};
template <class Clearance>
void expect_between_grids(const VelocityPlan& e, const std::optional<double>& cons,
                          const std::optional<double>& opt, double until, double dt,
                          Clearance&& clearance, const std::string& what, PlanTally& tally) {
  if (e.status == PlanStatus::safe) {
    ++tally.safe;
    tally.waited += e.wait > 0.0;
    EXPECT_GE(clearance(), -1e-6) << what;
    if (e.arrive <= until) {
      ASSERT_TRUE(opt) << what;
      EXPECT_LE(*opt, e.arrive + dt + 1e-9) << what;
    }
  } else {
    EXPECT_EQ(e.status, PlanStatus::unavoidable);
  }
  if (cons) {
    ASSERT_EQ(e.status, PlanStatus::safe) << what;
    EXPECT_LE(e.arrive, *cons + 1e-6) << what;
  }
}

/// Smallest separation minus threshold over the plan, sampled every 0.01 s.
inline double sampled_clearance(const Instance& in, const VelocityPlan& p) {
  const Trajectory tr = plan_trajectory(in.path, p);
  double worst = INFINITY;
  for (double t = p.depart; t <= p.arrive; t += 0.01) {
    for (const auto& b : in.bodies) {
      const double d = (tr.position(t) - b.trajectory.position(t)).norm();
      worst = std::min(worst, d - (in.rw + b.radius + in.buffer));
    }
  }
  return worst;
}

/// Least exposure on the same grid (MOVE or STOP per step of dt; a step costs
/// dt per body within R of the worker at the step's end), reaching the end of
/// the path by `until`: a near-optimum (to the grid's resolution) of the time
/// in conflict over all STOP/MOVE plans, against which the fallback heuristic
/// is measured.
inline double grid_min_exposure(const Instance& in, double dt, double until) {
  const double ds = in.v * dt, L = in.path.length();
  const auto N = static_cast<std::size_t>(std::ceil(L / ds));
  std::vector<Vec2> pos(N + 1);
  for (std::size_t i = 0; i <= N; ++i) pos[i] = in.path.position(std::min(double(i) * ds, L));
  const auto K = static_cast<std::size_t>(std::ceil((until - in.depart) / dt));
  constexpr double kNone = 1e300;
  std::vector<double> cur(N + 1, kNone), nxt(N + 1);
  auto inside = [&](std::size_t i, double t) {
    int c = 0;
    for (const auto& b : in.bodies) {
      const double R = in.rw + b.radius + in.buffer;
      c += (pos[i] - b.trajectory.position(t)).squaredNorm() < R * R;
    }
    return c;
  };
  cur[0] = 0.0;
  double best = kNone;
  for (std::size_t k = 1; k <= K; ++k) {
    const double t = in.depart + double(k) * dt;
    for (std::size_t i = 0; i <= N; ++i) {
      const double from = std::min(cur[i], i > 0 ? cur[i - 1] : kNone);
      nxt[i] = from >= kNone ? kNone : from + dt * inside(i, t);
    }
    best = std::min(best, nxt[N]);
    std::swap(cur, nxt);
  }
  return best;
}

}  // namespace sitesim::planning::oracle
