// Coroutine processes: timeouts, start order, join, failures, teardown.

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sitesim/engine/resource.h"
#include "sitesim/engine/signal.h"
#include "sitesim/engine/simulation.h"

namespace sitesim::engine {
namespace {

Process sleeper(Simulation& sim, std::vector<double> delays, std::vector<double>& woke) {
  for (double d : delays) {
    co_await sim.timeout(d);
    woke.push_back(sim.now());
  }
}

TEST(Process, TimeoutsAdvanceTheClockByTheirDelay) {
  Simulation sim;
  std::vector<double> woke;
  sim.start(sleeper(sim, {1.5, 0.0, 2.5}, woke));
  sim.run();
  EXPECT_EQ(woke, (std::vector<double>{1.5, 1.5, 4.0}));
  EXPECT_EQ(sim.live_processes(), 0u);
}

Process tagger(Simulation& sim, int tag, std::vector<int>& out) {
  out.push_back(tag);
  co_await sim.timeout(1.0);
  out.push_back(10 + tag);
}

TEST(Process, ProcessesStartedAtTheSameTimeRunInStartOrder) {
  Simulation sim;
  std::vector<int> out;
  for (int i = 0; i < 4; ++i) sim.start(tagger(sim, i, out));
  EXPECT_TRUE(out.empty()) << "a process must not run before the event loop";
  sim.run();
  EXPECT_EQ(out, (std::vector<int>{0, 1, 2, 3, 10, 11, 12, 13}));
}

Process child(Simulation& sim, double d) { co_await sim.timeout(d); }

Process parent(Simulation& sim, double child_delay, double& joined_at) {
  const ProcessId kid = sim.start(child(sim, child_delay));
  co_await sim.join(kid);
  joined_at = sim.now();
  co_await sim.join(kid);  // already finished: completes at once
  EXPECT_EQ(sim.now(), joined_at);
}

TEST(Process, JoinResumesWhenTheOtherProcessFinishes) {
  Simulation sim;
  double joined_at = -1.0;
  sim.start(parent(sim, 7.0, joined_at));
  sim.run();
  EXPECT_EQ(joined_at, 7.0);
}

TEST(Process, IsAliveIsFalseAfterTheProcessEnds) {
  Simulation sim;
  const ProcessId id = sim.start(child(sim, 1.0));
  EXPECT_TRUE(sim.is_alive(id));
  sim.run();
  EXPECT_FALSE(sim.is_alive(id));
  EXPECT_FALSE(sim.is_alive(ProcessId{}));
}

Process failing(Simulation& sim) {
  co_await sim.timeout(3.0);
  throw std::runtime_error("truck broke down");
}

TEST(Process, ExceptionInsideAProcessPropagatesOutOfRun) {
  Simulation sim;
  sim.start(failing(sim));
  try {
    sim.run();
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "truck broke down");
  }
  EXPECT_EQ(sim.now(), 3.0);
  EXPECT_EQ(sim.live_processes(), 0u);
}

TEST(Process, ExceptionInsideAProcessPropagatesOutOfRunUntil) {
  Simulation sim;
  sim.start(failing(sim));
  EXPECT_THROW(sim.run_until(100.0), std::runtime_error);
}

struct DestructionCounter {
  int* count;
  ~DestructionCounter() { ++*count; }
};

Process stuck(Resource& r, Signal& never, int& destroyed) {
  DestructionCounter c{&destroyed};
  Holding hold = co_await r.acquire();
  co_await never.wait();
}

TEST(Process, UnfinishedProcessesAreDestroyedWithTheSimulation) {
  int destroyed = 0;
  {
    Simulation sim;
    Resource r(sim, 1);
    Signal never(sim);
    for (int i = 0; i < 3; ++i) sim.start(stuck(r, never, destroyed));
    sim.run();
    EXPECT_EQ(sim.live_processes(), 3u);
    EXPECT_EQ(r.queue_length(), 2u);
    EXPECT_EQ(destroyed, 0);
  }
  EXPECT_EQ(destroyed, 3);
}

TEST(Process, ResourcesMayBeDestroyedBeforeTheSimulation) {
  int destroyed = 0;
  auto sim = std::make_unique<Simulation>();
  {
    Resource r(*sim, 1);
    Signal never(*sim);
    sim->start(stuck(r, never, destroyed));
    sim->run();
    EXPECT_EQ(r.in_use(), 1);
  }
  // `r` is gone; the frame's Holding must not touch it at teardown (ASan
  // reports a use-after-scope if it does), and the frame's locals must die.
  sim.reset();
  EXPECT_EQ(destroyed, 1);
}

TEST(Process, AProcessNeverStartedIsDestroyedByItsOwner) {
  int destroyed = 0;
  {
    Simulation sim;
    Resource r(sim, 1);
    Signal never(sim);
    Process p = stuck(r, never, destroyed);
  }
  EXPECT_EQ(destroyed, 0);  // body never ran: the local was never constructed
}

Process counter(Simulation& sim, int& steps) {
  for (;;) {
    co_await sim.timeout(1.0);
    ++steps;
  }
}

TEST(Process, ManyShortProcessesReuseTheirSlots) {
  Simulation sim;
  std::vector<double> woke;
  for (int round = 0; round < 100; ++round) {
    for (int i = 0; i < 10; ++i) sim.start(sleeper(sim, {1.0}, woke));
    sim.run();
  }
  EXPECT_EQ(woke.size(), 1000u);
  EXPECT_EQ(sim.live_processes(), 0u);
  int steps = 0;
  sim.start(counter(sim, steps), "counter");
  sim.run_until(sim.now() + 10.0);
  EXPECT_EQ(steps, 10);
}

}  // namespace
}  // namespace sitesim::engine
