// Clock, run_until semantics and error propagation of Simulation.

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <vector>

#include "sitesim/engine/simulation.h"

namespace sitesim::engine {
namespace {

TEST(Simulation, RunUntilExecutesEventsAtOrBeforeTheLimitAndAdvancesTheClock) {
  Simulation sim;
  std::vector<double> times;
  for (double t : {1.0, 2.0, 3.0}) sim.schedule(t, [&sim, &times] { times.push_back(sim.now()); });
  sim.run_until(2.0);
  EXPECT_EQ(times, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(sim.now(), 2.0);
  sim.run_until(2.5);
  EXPECT_EQ(sim.now(), 2.5);
  EXPECT_EQ(sim.pending(), 1u);
  sim.run();
  EXPECT_EQ(times.back(), 3.0);
  EXPECT_EQ(sim.now(), 3.0);
  EXPECT_EQ(sim.executed(), 3u);
}

TEST(Simulation, DelaysAreRelativeToTheTimeOfScheduling) {
  Simulation sim;
  double seen = -1.0;
  sim.schedule(2.0, [&] { sim.schedule(3.0, [&] { seen = sim.now(); }); });
  sim.run();
  EXPECT_EQ(seen, 5.0);
}

TEST(Simulation, StepRunsOneEventAtATime) {
  Simulation sim;
  int runs = 0;
  sim.schedule(1.0, [&runs] { ++runs; });
  sim.schedule(2.0, [&runs] { ++runs; });
  EXPECT_TRUE(sim.step());
  EXPECT_EQ(runs, 1);
  EXPECT_TRUE(sim.step());
  EXPECT_FALSE(sim.step());
}

TEST(Simulation, ExceptionFromACallbackPropagatesAndTheRestCanStillRun) {
  Simulation sim;
  int after = 0;
  sim.schedule(1.0, [] { throw std::runtime_error("boom"); });
  sim.schedule(2.0, [&after] { ++after; });
  EXPECT_THROW(sim.run(), std::runtime_error);
  EXPECT_EQ(sim.now(), 1.0);
  EXPECT_EQ(sim.pending(), 1u);
  sim.run();
  EXPECT_EQ(after, 1);
}

TEST(Simulation, ExceptionMessageIsPreserved) {
  Simulation sim;
  sim.schedule(0.0, [] { throw std::invalid_argument("bad loader id"); });
  try {
    sim.run_until(10.0);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "bad loader id");
  }
}

TEST(Simulation, DestroyingWithPendingCallbacksDestroysTheirCaptures) {
  auto token = std::make_shared<int>(1);
  {
    Simulation sim;
    sim.schedule(5.0, [token] { (void)token; });
    EXPECT_EQ(token.use_count(), 2);
  }
  EXPECT_EQ(token.use_count(), 1);
}

}  // namespace
}  // namespace sitesim::engine
