// Event order and cancellation against a brute-force oracle: a stable sort of
// the scheduled events by (time, priority), i.e. insertion order breaks ties.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <vector>

#include "sitesim/engine/simulation.h"

namespace sitesim::engine {
namespace {

struct Planned {
  double time;
  int priority;
  int id;
};

// Times from a small grid so that ties in time and priority are frequent.
std::vector<Planned> random_plan(std::mt19937_64& gen, int n) {
  std::uniform_int_distribution<int> time(0, 20);
  std::uniform_int_distribution<int> prio(-1, 1);
  std::vector<Planned> plan;
  for (int i = 0; i < n; ++i) plan.push_back({0.5 * time(gen), prio(gen), i});
  return plan;
}

std::vector<int> oracle_order(std::vector<Planned> plan) {
  std::stable_sort(plan.begin(), plan.end(), [](const Planned& a, const Planned& b) {
    return a.time != b.time ? a.time < b.time : a.priority < b.priority;
  });
  std::vector<int> ids;
  for (const Planned& p : plan) ids.push_back(p.id);
  return ids;
}

TEST(EventQueue, OrdersByTimeThenPriorityThenInsertionOnRandomPlans) {
  std::mt19937_64 gen(1234);
  for (int trial = 0; trial < 50; ++trial) {
    const std::vector<Planned> plan = random_plan(gen, 1 + trial * 20);
    Simulation sim;
    std::vector<int> order;
    for (const Planned& p : plan) {
      sim.schedule_at(
          p.time, [&order, id = p.id] { order.push_back(id); }, p.priority);
    }
    sim.run();
    ASSERT_EQ(order, oracle_order(plan)) << "trial " << trial;
  }
}

TEST(EventQueue, BreaksTimeTiesByInsertionOrder) {
  Simulation sim;
  std::vector<int> order;
  for (int i = 0; i < 5; ++i) sim.schedule(1.0, [&order, i] { order.push_back(i); });
  sim.run();
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3, 4}));
}

TEST(EventQueue, LowerPriorityValueRunsFirstAtEqualTime) {
  Simulation sim;
  std::vector<int> order;
  sim.schedule(
      1.0, [&order] { order.push_back(0); }, 5);
  sim.schedule(
      1.0, [&order] { order.push_back(1); }, -3);
  sim.schedule(
      0.5, [&order] { order.push_back(2); }, 100);
  sim.run();
  EXPECT_EQ(order, (std::vector<int>{2, 1, 0}));
}

TEST(EventQueue, CancelledEventsNeverRunAndOthersKeepTheirOrder) {
  std::mt19937_64 gen(99);
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<Planned> plan = random_plan(gen, 200 + 300 * trial);
    Simulation sim;
    std::vector<int> order;
    std::vector<EventId> ids;
    for (const Planned& p : plan) {
      ids.push_back(sim.schedule_at(
          p.time, [&order, id = p.id] { order.push_back(id); }, p.priority));
    }
    // Cancel about 80%: large trials exceed the compaction threshold.
    std::vector<Planned> kept;
    for (const Planned& p : plan) {
      if (gen() % 5 != 0) {
        ASSERT_TRUE(sim.cancel(ids[static_cast<std::size_t>(p.id)]));
        ASSERT_FALSE(sim.cancel(ids[static_cast<std::size_t>(p.id)])) << "second cancel must fail";
      } else {
        kept.push_back(p);
      }
    }
    EXPECT_EQ(sim.pending(), kept.size());
    sim.run();
    ASSERT_EQ(order, oracle_order(kept)) << "trial " << trial;
  }
}

TEST(EventQueue, CancelAfterRunOrOfInvalidIdReturnsFalse) {
  Simulation sim;
  int runs = 0;
  const EventId id = sim.schedule(1.0, [&runs] { ++runs; });
  sim.run();
  EXPECT_EQ(runs, 1);
  EXPECT_FALSE(sim.cancel(id));
  EXPECT_FALSE(sim.cancel(EventId{}));
}

TEST(EventQueue, AStaleIdDoesNotCancelTheEventThatReusedItsSlot) {
  Simulation sim;
  int runs = 0;
  const EventId first = sim.schedule(1.0, [] {});
  ASSERT_TRUE(sim.cancel(first));
  sim.run();  // drops the cancelled entry, which frees its slot
  const EventId second = sim.schedule(1.0, [&runs] { ++runs; });
  EXPECT_EQ(second.slot, first.slot);  // the slot was reused
  EXPECT_FALSE(sim.cancel(first));
  sim.run();
  EXPECT_EQ(runs, 1);
}

TEST(EventQueue, AnEventCanCancelALaterOne) {
  Simulation sim;
  bool later_ran = false;
  const EventId later = sim.schedule(2.0, [&later_ran] { later_ran = true; });
  sim.schedule(1.0, [&sim, later] { EXPECT_TRUE(sim.cancel(later)); });
  sim.run();
  EXPECT_FALSE(later_ran);
  EXPECT_DOUBLE_EQ(sim.now(), 1.0);
}

TEST(EventQueue, LargeCallbacksAreStoredOnTheHeapAndStillRun) {
  Simulation sim;
  std::array<double, 32> big{};
  big[31] = 7.0;
  double seen = 0.0;
  sim.schedule(1.0, [big, &seen] { seen = big[31]; });
  sim.run();
  EXPECT_EQ(seen, 7.0);
}

}  // namespace
}  // namespace sitesim::engine
