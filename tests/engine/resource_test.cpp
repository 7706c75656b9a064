// Resource service order and statistics on hand-worked cases.

#include <gtest/gtest.h>

#include <vector>

#include "sitesim/engine/resource.h"

namespace sitesim::engine {
namespace {

Process hold_for(Simulation& sim, Resource& r, double arrive, double hold, int priority, int tag,
                 std::vector<int>& served) {
  co_await sim.timeout(arrive);
  co_await r.request(priority);
  served.push_back(tag);
  co_await sim.timeout(hold);
  r.release();
}

std::vector<int> service_order(QueueDiscipline d) {
  Simulation sim;
  Resource r(sim, 1, d);
  std::vector<int> served;
  sim.start(hold_for(sim, r, 0.0, 10.0, 0, 0, served));
  sim.start(hold_for(sim, r, 1.0, 1.0, 5, 1, served));
  sim.start(hold_for(sim, r, 2.0, 1.0, 1, 2, served));
  sim.start(hold_for(sim, r, 3.0, 1.0, 3, 3, served));
  sim.start(hold_for(sim, r, 4.0, 1.0, 1, 4, served));
  sim.run();
  return served;
}

TEST(Resource, FifoServesInArrivalOrderIgnoringPriority) {
  EXPECT_EQ(service_order(QueueDiscipline::fifo), (std::vector<int>{0, 1, 2, 3, 4}));
}

TEST(Resource, PriorityServesLowestValueFirstAndFifoAmongEquals) {
  EXPECT_EQ(service_order(QueueDiscipline::priority), (std::vector<int>{0, 2, 4, 3, 1}));
}

TEST(Resource, CapacityTwoServesTwoAtOnce) {
  Simulation sim;
  Resource r(sim, 2);
  std::vector<int> served;
  for (int i = 0; i < 4; ++i) sim.start(hold_for(sim, r, 0.0, 5.0, 0, i, served));
  sim.run_until(1.0);
  EXPECT_EQ(r.in_use(), 2);
  EXPECT_EQ(r.queue_length(), 2u);
  sim.run();
  EXPECT_EQ(sim.now(), 10.0);  // two rounds of 5 s
}

TEST(Resource, StatisticsMatchAHandWorkedTimeline) {
  // Unit busy on [0, 6] (two customers of 3 s; the second arrives at 1 and
  // waits 2 s), idle on [6, 10]: utilisation 0.6, Lq = 2/10, mean wait 1.
  Simulation sim;
  Resource r(sim, 1);
  std::vector<int> served;
  sim.start(hold_for(sim, r, 0.0, 3.0, 0, 0, served));
  sim.start(hold_for(sim, r, 1.0, 3.0, 0, 1, served));
  sim.run_until(10.0);
  EXPECT_NEAR(r.utilisation(), 0.6, 1e-12);
  EXPECT_NEAR(r.mean_queue_length(), 0.2, 1e-12);
  EXPECT_NEAR(r.mean_wait(), 1.0, 1e-12);
  EXPECT_EQ(r.grants(), 2u);
  EXPECT_EQ(r.waits().max(), 2.0);
}

TEST(Resource, ResetStatisticsStartsANewWindow) {
  Simulation sim;
  Resource r(sim, 1);
  std::vector<int> served;
  sim.start(hold_for(sim, r, 0.0, 5.0, 0, 0, served));
  sim.run_until(5.0);
  r.reset_statistics();
  sim.run_until(10.0);
  EXPECT_NEAR(r.utilisation(), 0.0, 1e-12);
  EXPECT_EQ(r.grants(), 0u);
}

Process guarded(Simulation& sim, Resource& r, double hold, std::vector<double>& granted) {
  Holding h = co_await r.acquire();
  granted.push_back(sim.now());
  co_await sim.timeout(hold);
}  // h releases here

TEST(Resource, HoldingReleasesWhenTheProcessEnds) {
  Simulation sim;
  Resource r(sim, 1);
  std::vector<double> granted;
  for (int i = 0; i < 3; ++i) sim.start(guarded(sim, r, 2.0, granted));
  sim.run();
  EXPECT_EQ(granted, (std::vector<double>{0.0, 2.0, 4.0}));
  EXPECT_EQ(r.in_use(), 0);
}

}  // namespace
}  // namespace sitesim::engine
