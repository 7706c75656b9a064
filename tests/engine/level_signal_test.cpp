// Level (quantity container) and Signal behaviour.

#include <gtest/gtest.h>

#include <vector>

#include "sitesim/engine/level.h"
#include "sitesim/engine/signal.h"

namespace sitesim::engine {
namespace {

Process getter(Simulation& sim, Level& l, double at, double x, int tag, std::vector<int>& log) {
  co_await sim.timeout(at);
  co_await l.get(x);
  log.push_back(tag);
}

Process putter(Simulation& sim, Level& l, double at, double x, int tag, std::vector<int>& log) {
  co_await sim.timeout(at);
  co_await l.put(x);
  log.push_back(tag);
}

TEST(Level, GetWaitsUntilEnoughHasBeenPut) {
  Simulation sim;
  Level soil(sim, 0.0);
  std::vector<int> log;
  sim.start(getter(sim, soil, 0.0, 8.0, 1, log));
  sim.start(putter(sim, soil, 1.0, 5.0, 2, log));
  sim.start(putter(sim, soil, 2.0, 5.0, 3, log));
  sim.run_until(1.5);
  EXPECT_EQ(log, (std::vector<int>{2}));
  sim.run();
  // The put at 2 completes at once; the getter it satisfied resumes after it.
  EXPECT_EQ(log, (std::vector<int>{2, 3, 1}));
  EXPECT_EQ(soil.amount(), 2.0);
}

TEST(Level, PutWaitsWhileTheContainerIsFull) {
  Simulation sim;
  Level hopper(sim, 9.0, 10.0);
  std::vector<int> log;
  sim.start(putter(sim, hopper, 0.0, 4.0, 1, log));
  sim.start(getter(sim, hopper, 3.0, 6.0, 2, log));
  sim.run();
  EXPECT_EQ(log, (std::vector<int>{2, 1}));
  EXPECT_EQ(hopper.amount(), 7.0);
}

TEST(Level, GettersAreServedStrictlyInArrivalOrder) {
  Simulation sim;
  Level l(sim, 0.0);
  std::vector<int> log;
  sim.start(getter(sim, l, 0.0, 10.0, 1, log));  // big request first
  sim.start(getter(sim, l, 1.0, 1.0, 2, log));   // would fit earlier, must wait
  sim.start(putter(sim, l, 2.0, 3.0, 3, log));
  sim.run_until(5.0);
  EXPECT_EQ(log, (std::vector<int>{3}));
  EXPECT_EQ(l.getters_waiting(), 2u);
  sim.start(putter(sim, l, 0.0, 8.0, 4, log));
  sim.run();
  EXPECT_EQ(log, (std::vector<int>{3, 4, 1, 2}));
  EXPECT_EQ(l.amount(), 0.0);
}

TEST(Level, MeanAmountIsTheTimeAverage) {
  Simulation sim;
  Level l(sim, 0.0);
  std::vector<int> log;
  sim.start(putter(sim, l, 2.0, 4.0, 1, log));  // 0 on [0,2], 4 on [2,10]
  sim.run_until(10.0);
  EXPECT_NEAR(l.mean_amount(), 3.2, 1e-12);
}

Process waiter(Simulation& sim, Signal& s, std::vector<double>& woke) {
  co_await s.wait();
  woke.push_back(sim.now());
}

TEST(Signal, FireWakesAllWaitersAndLatches) {
  Simulation sim;
  Signal done(sim);
  std::vector<double> woke;
  sim.start(waiter(sim, done, woke));
  sim.start(waiter(sim, done, woke));
  sim.schedule(4.0, [&done] { done.fire(); });
  sim.run();
  EXPECT_EQ(woke, (std::vector<double>{4.0, 4.0}));
  sim.start(waiter(sim, done, woke));  // after the fact: no wait
  sim.run();
  EXPECT_EQ(woke.back(), 4.0);
  EXPECT_EQ(woke.size(), 3u);
}

TEST(Signal, PulseWakesCurrentWaitersOnly) {
  Simulation sim;
  Signal tick(sim);
  std::vector<double> woke;
  sim.start(waiter(sim, tick, woke));
  sim.schedule(1.0, [&tick] { tick.pulse(); });
  sim.run();
  EXPECT_EQ(woke, (std::vector<double>{1.0}));
  EXPECT_FALSE(tick.fired());
  sim.start(waiter(sim, tick, woke));
  sim.run();
  EXPECT_EQ(tick.waiting(), 1u);  // still blocked: pulse did not latch
}

TEST(Signal, ResetUnlatches) {
  Simulation sim;
  Signal s(sim);
  s.fire();
  s.reset();
  std::vector<double> woke;
  sim.start(waiter(sim, s, woke));
  sim.run();
  EXPECT_TRUE(woke.empty());
  EXPECT_EQ(s.waiting(), 1u);
}

}  // namespace
}  // namespace sitesim::engine
