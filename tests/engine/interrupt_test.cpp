// Process interrupts (SimPy's process.interrupt(cause)): the wait the
// process is suspended on is withdrawn cleanly whatever it is, and the
// Interrupt carries the cause.

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "sitesim/engine/level.h"
#include "sitesim/engine/resource.h"
#include "sitesim/engine/signal.h"
#include "sitesim/engine/simulation.h"

namespace sitesim::engine {
namespace {

// Sleeps `first`; on an interrupt records (time, cause) and sleeps `then`.
Process sleeper(Simulation& sim, double first, double then, std::vector<std::string>& log) {
  bool interrupted = false;
  try {
    co_await sim.timeout(first);
  } catch (const Interrupt& i) {
    interrupted = true;
    log.push_back(std::to_string(sim.now()) + " interrupted " +
                  std::any_cast<std::string>(i.cause()));
  }
  if (interrupted) co_await sim.timeout(then);
  log.push_back(std::to_string(sim.now()) + " done");
}

void interrupt_at(Simulation& sim, double t, ProcessId id, std::string cause) {
  sim.schedule_at(t, [&sim, id, cause] { sim.interrupt(id, cause); });
}

TEST(Interrupt, ThrowsTheCauseAtTheInterruptTimeAndCancelsTheTimer) {
  Simulation sim;
  std::vector<std::string> log;
  const ProcessId p = sim.start(sleeper(sim, 10.0, 1.0, log));
  interrupt_at(sim, 4.0, p, "breakdown");
  sim.run();
  // The cancelled 10 s timer must not resume the process again at t = 10.
  EXPECT_EQ(log, (std::vector<std::string>{"4.000000 interrupted breakdown", "5.000000 done"}));
  EXPECT_EQ(sim.now(), 5.0);
  EXPECT_EQ(sim.pending(), 0u);
}

Process signal_then_end(Simulation& sim, Signal& s, std::vector<std::string>& log) {
  co_await s.wait();
  log.push_back(std::to_string(sim.now()) + " woken");
}

TEST(Interrupt, OfAProcessThatEndsFirstIsIgnoredWhenDelivered) {
  Simulation sim;
  Signal s(sim);
  std::vector<std::string> log;
  const ProcessId p = sim.start(signal_then_end(sim, s, log));
  // Issued while the process is alive, after its wake-up: it ends first.
  sim.schedule_at(1.0, [&] {
    s.fire();
    sim.interrupt(p, std::string("late"));
  });
  sim.run();
  EXPECT_EQ(log, (std::vector<std::string>{"1.000000 woken"}));
  EXPECT_FALSE(sim.is_alive(p));
}

TEST(Interrupt, IssuedRightAfterStartReachesTheFirstWait) {
  Simulation sim;
  std::vector<std::string> log;
  const ProcessId p = sim.start(sleeper(sim, 1.0, 2.0, log));
  sim.interrupt(p, std::string("now"));  // the start event runs first, as in SimPy
  sim.run();
  EXPECT_EQ(log, (std::vector<std::string>{"0.000000 interrupted now", "2.000000 done"}));
}

Process requester(Simulation& sim, Resource& r, double hold, std::vector<std::string>& log,
                  std::string name) {
  bool interrupted = false;
  try {
    co_await r.request();
  } catch (const Interrupt&) {
    interrupted = true;
  }
  if (interrupted) {
    log.push_back(std::to_string(sim.now()) + " " + name + " gave up");
    co_return;
  }
  log.push_back(std::to_string(sim.now()) + " " + name + " granted");
  co_await sim.timeout(hold);
  r.release();
}

TEST(Interrupt, WithdrawsAQueuedRequest) {
  Simulation sim;
  Resource r(sim, 1);
  std::vector<std::string> log;
  sim.start(requester(sim, r, 10.0, log, "a"));
  const ProcessId b = sim.start(requester(sim, r, 1.0, log, "b"));
  sim.start(requester(sim, r, 1.0, log, "c"));
  interrupt_at(sim, 3.0, b, "");
  sim.run_until(3.0);
  EXPECT_EQ(r.queue_length(), 1u);  // only c waits now
  sim.run();
  EXPECT_EQ(log, (std::vector<std::string>{"0.000000 a granted", "3.000000 b gave up",
                                           "10.000000 c granted"}));
  EXPECT_EQ(r.in_use(), 0);
}

TEST(Interrupt, ReturnsAUnitGrantedButNotYetTaken) {
  Simulation sim;
  Resource r(sim, 1);
  std::vector<std::string> log;
  sim.start(requester(sim, r, 100.0, log, "a"));
  const ProcessId b = sim.start(requester(sim, r, 1.0, log, "b"));
  sim.start(requester(sim, r, 1.0, log, "c"));
  // At t = 2 a's unit is released early and passes to b, and b is
  // interrupted before it resumes: the unit must go on to c, not be lost.
  // (The run stops at t = 2, before a's own release.)
  sim.schedule_at(2.0, [&] {
    sim.interrupt(b);
    r.release();
  });
  sim.run_until(2.0);
  EXPECT_EQ(log, (std::vector<std::string>{"0.000000 a granted", "2.000000 b gave up",
                                           "2.000000 c granted"}));
  EXPECT_EQ(r.in_use(), 1);
  EXPECT_EQ(r.queue_length(), 0u);
}

Process getter(Simulation& sim, Level& level, double amount, std::vector<std::string>& log,
               std::string name) {
  bool interrupted = false;
  try {
    co_await level.get(amount);
  } catch (const Interrupt&) {
    interrupted = true;
  }
  log.push_back(std::to_string(sim.now()) + " " + name + (interrupted ? " gave up" : " got"));
}

TEST(Interrupt, WithdrawsALevelGetAndServesTheGetsItBlocked) {
  Simulation sim;
  Level level(sim, 5.0);
  std::vector<std::string> log;
  const ProcessId big = sim.start(getter(sim, level, 10.0, log, "big"));
  sim.start(getter(sim, level, 4.0, log, "small"));  // blocked behind big (FIFO)
  interrupt_at(sim, 1.0, big, "");
  sim.run();
  EXPECT_EQ(log, (std::vector<std::string>{"1.000000 big gave up", "1.000000 small got"}));
  EXPECT_EQ(level.amount(), 1.0);
}

Process signal_waiter(Simulation& sim, Signal& s, std::vector<std::string>& log) {
  try {
    co_await s.wait();
    log.push_back(std::to_string(sim.now()) + " fired");
  } catch (const Interrupt&) {
    log.push_back(std::to_string(sim.now()) + " interrupted");
  }
}

TEST(Interrupt, WithdrawsASignalWait) {
  Simulation sim;
  Signal s(sim);
  std::vector<std::string> log;
  const ProcessId p = sim.start(signal_waiter(sim, s, log));
  interrupt_at(sim, 1.0, p, "");
  sim.schedule_at(2.0, [&] { s.fire(); });
  sim.run();
  EXPECT_EQ(log, (std::vector<std::string>{"1.000000 interrupted"}));
  EXPECT_EQ(s.waiting(), 0u);
}

Process child(Simulation& sim, double d) { co_await sim.timeout(d); }

Process joiner(Simulation& sim, ProcessId kid, std::vector<std::string>& log) {
  try {
    co_await sim.join(kid);
    log.push_back(std::to_string(sim.now()) + " joined");
  } catch (const Interrupt&) {
    log.push_back(std::to_string(sim.now()) + " interrupted");
  }
  co_await sim.timeout(10.0);
  log.push_back(std::to_string(sim.now()) + " end");
}

TEST(Interrupt, WithdrawsAJoin) {
  Simulation sim;
  std::vector<std::string> log;
  const ProcessId kid = sim.start(child(sim, 5.0));
  const ProcessId j = sim.start(joiner(sim, kid, log));
  interrupt_at(sim, 1.0, j, "");
  sim.run();
  // The child's end at t = 5 must not resume the joiner a second time.
  EXPECT_EQ(log, (std::vector<std::string>{"1.000000 interrupted", "11.000000 end"}));
}

Process event_waiter(Simulation& sim, Event e, std::vector<std::string>& log) {
  try {
    co_await e;
    log.push_back(std::to_string(sim.now()) + " event");
  } catch (const Interrupt&) {
    log.push_back(std::to_string(sim.now()) + " interrupted");
  }
}

TEST(Interrupt, RemovesTheResumeCallbackOfAnEventWait) {
  Simulation sim;
  std::vector<std::string> log;
  Event e(sim);
  const ProcessId p = sim.start(event_waiter(sim, e, log));
  interrupt_at(sim, 1.0, p, "");
  sim.schedule_at(2.0, [&] { e.succeed(); });
  sim.run();
  EXPECT_EQ(log, (std::vector<std::string>{"1.000000 interrupted"}));
}

}  // namespace
}  // namespace sitesim::engine
