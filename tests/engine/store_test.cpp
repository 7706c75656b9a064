// Store, FilterStore and Container (SimPy's), and the priority / preemptive
// resource with reneging.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sitesim/engine/priority_resource.h"
#include "sitesim/engine/store.h"

namespace sitesim::engine {
namespace {

std::string at(Simulation& sim, const std::string& what) {
  return std::to_string(static_cast<int>(sim.now())) + " " + what;
}

Process putter(Simulation& sim, Store<int>& store, std::vector<int> items,
               std::vector<std::string>& log) {
  for (int x : items) {
    co_await store.put(x);
    log.push_back(at(sim, "put " + std::to_string(x)));
  }
}

Process taker(Simulation& sim, Store<int>& store, double start, int n,
              std::vector<std::string>& log, std::string name) {
  co_await sim.timeout(start);
  for (int i = 0; i < n; ++i) {
    const int x = std::any_cast<int>(co_await store.get());
    log.push_back(at(sim, name + " got " + std::to_string(x)));
    co_await sim.timeout(1);
  }
}

TEST(Store, PutBlocksWhenFullAndItemsComeOutInOrder) {
  Simulation sim;
  Store<int> store(sim, 2);
  std::vector<std::string> log;
  sim.start(putter(sim, store, {1, 2, 3}, log));
  sim.start(taker(sim, store, 5, 3, log, "t"));
  sim.run();
  EXPECT_EQ(log, (std::vector<std::string>{"0 put 1", "0 put 2", "5 t got 1", "5 put 3",
                                           "6 t got 2", "7 t got 3"}));
}

Process filter_taker(Simulation& sim, FilterStore<std::string>& store, char first,
                     std::vector<std::string>& log) {
  const Event get = store.get([first](const std::string& s) { return s[0] == first; });
  const auto item = std::any_cast<std::string>(co_await get);
  log.push_back(at(sim, item));
}

TEST(FilterStore, EachGetterTakesTheFirstItemItAccepts) {
  Simulation sim;
  FilterStore<std::string> store(sim);
  std::vector<std::string> log;
  sim.start(filter_taker(sim, store, 'n', log));  // asks first, waits for a nut
  sim.start(filter_taker(sim, store, 'b', log));
  sim.schedule_at(1, [&] { (void)store.put("bolt"); });
  sim.schedule_at(2, [&] { (void)store.put("washer"); });
  sim.schedule_at(3, [&] { (void)store.put("nut"); });
  sim.run();
  EXPECT_EQ(log, (std::vector<std::string>{"1 bolt", "3 nut"}));
  EXPECT_EQ(store.size(), 1u);  // the washer nobody wanted
}

Process container_getter(Simulation& sim, Container& c, double amount,
                         std::vector<std::string>& log, std::string name) {
  co_await c.get(amount);
  log.push_back(at(sim, name));
}

TEST(Container, AGetAtTheHeadBlocksSmallerOnesBehindIt) {
  Simulation sim;
  Container tank(sim, 100, 20);
  std::vector<std::string> log;
  sim.start(container_getter(sim, tank, 30, log, "big"));
  sim.start(container_getter(sim, tank, 10, log, "small"));
  sim.schedule_at(4, [&] { (void)tank.put(25); });
  sim.run();
  EXPECT_EQ(log, (std::vector<std::string>{"4 big", "4 small"}));
  EXPECT_EQ(tank.level(), 5.0);
}

Process holder(Simulation& sim, PriorityResource& r, int priority, double start, double work,
               std::vector<std::string>& log, std::string name, bool preempt = true) {
  co_await sim.timeout(start);
  PriorityResource::Request req = r.request(priority, preempt);
  co_await req;
  log.push_back(at(sim, name + " granted"));
  bool bumped = false;
  double since = -1;
  try {
    co_await sim.timeout(work);
  } catch (const Interrupt& i) {
    bumped = true;
    const auto& p = std::any_cast<const Preempted&>(i.cause());
    since = p.usage_since;
    EXPECT_EQ(p.resource, &r);
  }
  log.push_back(at(
      sim,
      name + (bumped ? " preempted, since " + std::to_string(static_cast<int>(since)) : " done")));
}

TEST(PriorityResource, ServesTheLowestPriorityValueFirst) {
  Simulation sim;
  PriorityResource r(sim, 1);
  std::vector<std::string> log;
  sim.start(holder(sim, r, 5, 0, 10, log, "first"));
  sim.start(holder(sim, r, 3, 1, 1, log, "low"));
  sim.start(holder(sim, r, 1, 2, 1, log, "urgent"));
  sim.run();
  EXPECT_EQ(log, (std::vector<std::string>{"0 first granted", "10 first done", "10 urgent granted",
                                           "11 urgent done", "11 low granted", "12 low done"}));
}

TEST(PriorityResource, APreemptiveOneInterruptsTheWorseHolder) {
  Simulation sim;
  PriorityResource r(sim, 1, /*preemptive=*/true);
  std::vector<std::string> log;
  sim.start(holder(sim, r, 5, 0, 10, log, "routine"));
  sim.start(holder(sim, r, 5, 1, 1, log, "equal"));             // same priority: waits
  sim.start(holder(sim, r, 1, 3, 2, log, "nopreempt", false));  // may not preempt
  sim.start(holder(sim, r, 0, 4, 2, log, "emergency"));
  sim.run();
  EXPECT_EQ(log, (std::vector<std::string>{"0 routine granted", "4 routine preempted, since 0",
                                           "4 emergency granted", "6 emergency done",
                                           "6 nopreempt granted", "8 nopreempt done",
                                           "8 equal granted", "9 equal done"}));
}

Process impatient(Simulation& sim, PriorityResource& r, double patience,
                  std::vector<std::string>& log) {
  PriorityResource::Request req = r.request();
  const std::any v = co_await (req.event() | timeout_event(sim, patience));
  log.push_back(
      at(sim, std::any_cast<const ConditionValue&>(v).contains(req) ? "served" : "reneged"));
}

TEST(PriorityResource, ARenegingRequestLeavesTheQueue) {
  Simulation sim;
  PriorityResource r(sim, 1);
  std::vector<std::string> log;
  sim.start(holder(sim, r, 0, 0, 10, log, "h"));
  sim.schedule_at(1, [&] { sim.start(impatient(sim, r, 3, log)); });
  sim.run_before(2);
  EXPECT_EQ(r.put_queue_length(), 1u);
  sim.run_before(5);
  EXPECT_EQ(r.put_queue_length(), 0u);
  sim.run();
  EXPECT_EQ(log, (std::vector<std::string>{"0 h granted", "4 reneged", "10 h done"}));
  EXPECT_EQ(r.count(), 0);
}

}  // namespace
}  // namespace sitesim::engine
