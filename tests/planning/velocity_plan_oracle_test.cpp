// Randomised oracles for the exact planner: a brute-force overlap check of
// every safe plan and a fine-grid (s, t) reachability search on each instance.
#include "sitesim/planning/velocity_plan.h"

#include "velocity_oracle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace sitesim::planning {
namespace {

using namespace oracle;

TEST(VelocityPlanOracle, ExactPlansAreSafeAndAsEarlyAsTheGridAllows) {
  std::mt19937 rng(2024);
  const double dt = 0.1;
  int safe = 0, waited = 0, unavoidable = 0, paper_unsafe_exact_safe = 0, later_than_grid = 0;
  for (int i = 0; i < 500; ++i) {
    const Instance in = random_instance(rng);
    const VelocityPlan e =
        plan_velocity(in.path, in.bodies, in.rw, in.v, in.depart, {PlanMode::exact, in.buffer});
    const VelocityPlan p =
        plan_velocity(in.path, in.bodies, in.rw, in.v, in.depart, {PlanMode::paper, in.buffer});
    const double until = in.depart + in.path.length() / in.v + 40.0;
    const double vrel = in.v + max_body_speed(in.bodies);
    const auto cons = grid_arrival(in, dt, vrel * dt / 2 + 1e-6, true, until);
    const auto opt = grid_arrival(in, dt, -(in.v * dt + 1e-6), false, until + dt);
    if (e.status == PlanStatus::safe) {
      ++safe;
      waited += e.wait > 0.0;
      EXPECT_GE(sampled_clearance(in, e), -1e-6) << "instance " << i;
      // Every STOP/MOVE plan maps onto the optimistic grid: it cannot be earlier.
      if (e.arrive <= until) {
        ASSERT_TRUE(opt) << "instance " << i;
        EXPECT_LE(*opt, e.arrive + dt + 1e-9) << "instance " << i;
      }
      if (p.status != PlanStatus::safe) ++paper_unsafe_exact_safe;
      if (p.status == PlanStatus::safe) {
        EXPECT_LE(e.arrive, p.arrive + 1e-6) << "instance " << i;
      }
    } else {
      ++unavoidable;
      EXPECT_EQ(e.status, PlanStatus::unavoidable);
    }
    // Every conservative grid path is a continuous collision-free plan, so the
    // exact planner finds one at least as early (and never says unavoidable).
    if (cons) {
      ASSERT_EQ(e.status, PlanStatus::safe) << "instance " << i;
      EXPECT_LE(e.arrive, *cons + 1e-6) << "instance " << i;
      later_than_grid += e.arrive > *cons + 1e-6;
    }
    if (p.status == PlanStatus::safe) {
      EXPECT_GE(sampled_clearance(in, p), -1e-6);
    }
  }
  EXPECT_EQ(later_than_grid, 0);  // instance 472 included (37.3 s with the old level search)
  EXPECT_GT(safe, 200);
  EXPECT_GT(waited, 50);
  EXPECT_GT(unavoidable, 5);
  EXPECT_GT(paper_unsafe_exact_safe,
            5);  // the greedy procedure misses plans the exact search finds
}

}  // namespace
}  // namespace sitesim::planning
