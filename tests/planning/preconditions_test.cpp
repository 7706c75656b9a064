// The planning entry points stop on a caller's bug (sitesim/planning/assert.h)
// instead of planning on it: each violated precondition aborts with the
// entry point's name, and the valid calls next to them go through.
#include "sitesim/planning/forbidden_region.h"
#include "sitesim/planning/path_search.h"
#include "sitesim/planning/roadmap.h"
#include "sitesim/planning/safety.h"
#include "sitesim/planning/velocity_plan.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sitesim::planning {
namespace {

const WorkerPath kPath({Vec2(0, 0), Vec2(10, 0)});
const Polygon kSite{Vec2(0, 0), Vec2(40, 0), Vec2(40, 30), Vec2(0, 30)};

TEST(PlanningPreconditionsDeathTest, PlanVelocityNeedsAPositiveSpeedAndRadius) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(plan_velocity(kPath, {}, 0.5, 0.0, 0.0), "plan_velocity: worker speed");
  EXPECT_DEATH(plan_velocity(kPath, {}, -1.0, 1.0, 0.0), "plan_velocity: worker radius");
  EXPECT_DEATH(plan_velocity(kPath, {}, 0.5, 1.0, NAN), "plan_velocity: departure");
  EXPECT_DEATH(plan_velocity(kPath, {}, 0.5, 1.0, 0.0, {.safety_buffer = -0.1}),
               "plan_velocity: safety buffer");
  EXPECT_EQ(plan_velocity(kPath, {}, 0.5, 1.0, 0.0).arrive, 10.0);
}

TEST(PlanningPreconditionsDeathTest, ForbiddenRegionsNeedASpeedAndAHorizonAfterDeparture) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(forbidden_regions(kPath, {}, {.worker_speed = 0.0}),
               "forbidden_regions: worker speed");
  EXPECT_DEATH(forbidden_regions(kPath, {}, {.depart = 10.0, .horizon = 5.0}),
               "forbidden_regions: need a finite");
  EXPECT_TRUE(forbidden_regions(kPath, {}, {.depart = 10.0, .horizon = 50.0}).empty());
}

TEST(PlanningPreconditionsDeathTest, BuildRoadmapNeedsASpacingAndABoundary) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(build_roadmap(kSite, {}, {.sample_spacing = 0.0}), "build_roadmap: sample spacing");
  EXPECT_DEATH(build_roadmap({Vec2(0, 0), Vec2(1, 0)}, {}), "build_roadmap: the boundary");
}

TEST(PlanningPreconditionsDeathTest, SafetyAndPathSearchCheckTheirArguments) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(naive_trajectory(kPath, 0.0, 0.0), "naive_trajectory: speed");
  EXPECT_DEATH(evaluate_conflicts(naive_trajectory(kPath, 1.0, 0.0), -0.5, {}, 0.0),
               "evaluate_conflicts");
  EXPECT_DEATH(evaluate_safety(naive_trajectory(kPath, 1.0, 0.0), 0.5, {}, -1.0),
               "evaluate_safety");
  const Roadmap r = build_roadmap(kSite, {});
  EXPECT_DEATH(k_shortest_paths(r, {Vec2(1, 1), Vec2(39, 29)}, 0), "k_shortest_paths: k");
}

}  // namespace
}  // namespace sitesim::planning
