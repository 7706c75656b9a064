// Events with values and callbacks, conditions (any_of / all_of), process
// return values, failures: SimPy 4's semantics.

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "sitesim/engine/event.h"
#include "sitesim/engine/simulation.h"

namespace sitesim::engine {
namespace {

std::vector<std::string> strings(const std::any& condition_value) {
  std::vector<std::string> out;
  for (const std::any& v : std::any_cast<const ConditionValue&>(condition_value).values()) {
    out.push_back(std::any_cast<std::string>(v));
  }
  return out;
}

std::any s(const char* text) { return std::string(text); }

Process await_into(Event e, std::any& out, double& at, Simulation& sim) {
  out = co_await e;
  at = sim.now();
}

TEST(Event, SucceedGivesItsValueToTheAwaiterAfterEarlierCallbacks) {
  Simulation sim;
  Event e(sim);
  std::vector<std::string> order;
  e.on_processed([&](const Event& ev) {
    order.push_back("callback " + std::any_cast<std::string>(ev.value()));
  });
  std::any got;
  double at = -1;
  sim.start(await_into(e, got, at, sim));
  sim.schedule_at(3.0, [&] {
    e.succeed(s("v"));
    order.push_back("succeeded");  // processing comes later, as an event
  });
  sim.run();
  EXPECT_EQ(std::any_cast<std::string>(got), "v");
  EXPECT_EQ(at, 3.0);
  EXPECT_EQ(order, (std::vector<std::string>{"succeeded", "callback v"}));
  EXPECT_TRUE(e.processed());
}

Process catcher(Event e, std::string& caught) {
  try {
    co_await e;
  } catch (const std::runtime_error& err) {
    caught = err.what();
  }
}

TEST(Event, FailThrowsIntoTheAwaiterAndAnUnhandledFailureLeavesRun) {
  Simulation sim;
  Event handled(sim);
  std::string caught;
  sim.start(catcher(handled, caught));
  sim.schedule_at(1.0, [&] { handled.fail(std::make_exception_ptr(std::runtime_error("bad"))); });
  sim.run();
  EXPECT_EQ(caught, "bad");

  Event unhandled(sim);
  unhandled.fail(std::make_exception_ptr(std::runtime_error("nobody")));
  EXPECT_THROW(sim.run(), std::runtime_error);
}

TEST(Event, TimeoutEventCarriesItsValue) {
  Simulation sim;
  std::any got;
  double at = -1;
  sim.start(await_into(timeout_event(sim, 2.5, s("t")), got, at, sim));
  sim.run();
  EXPECT_EQ(std::any_cast<std::string>(got), "t");
  EXPECT_EQ(at, 2.5);
}

TEST(Condition, AnyOfAndAllOfResolveAtTheFirstAndLastMember) {
  Simulation sim;
  std::any any_value, all_value;
  double any_at = -1, all_at = -1;
  sim.start(
      await_into(any_of(sim, {timeout_event(sim, 3, s("slow")), timeout_event(sim, 1, s("fast"))}),
                 any_value, any_at, sim));
  sim.start(
      await_into(all_of(sim, {timeout_event(sim, 3, s("slow")), timeout_event(sim, 1, s("fast"))}),
                 all_value, all_at, sim));
  sim.run();
  EXPECT_EQ(any_at, 1.0);
  EXPECT_EQ(strings(any_value), (std::vector<std::string>{"fast"}));
  EXPECT_EQ(all_at, 3.0);
  // Listed in the order given to the condition, not the order they happened.
  EXPECT_EQ(strings(all_value), (std::vector<std::string>{"slow", "fast"}));
}

TEST(Condition, EmptyConditionsSucceedAtOnceAndNestedOnesFlatten) {
  Simulation sim;
  std::any empty, nested;
  double empty_at = -1, nested_at = -1;
  sim.schedule_at(2.0, [&] {
    sim.start(await_into(all_of(sim, {}), empty, empty_at, sim));
    const Event a = timeout_event(sim, 2, s("a"));
    const Event b = timeout_event(sim, 1, s("b"));
    const Event c = timeout_event(sim, 3, s("c"));
    sim.start(await_into((a | b) & c, nested, nested_at, sim));
  });
  sim.run();
  EXPECT_EQ(empty_at, 2.0);
  EXPECT_TRUE(std::any_cast<const ConditionValue&>(empty).events().empty());
  EXPECT_EQ(nested_at, 5.0);
  EXPECT_EQ(strings(nested), (std::vector<std::string>{"a", "b", "c"}));
}

TEST(Condition, AFailedMemberFailsTheCondition) {
  Simulation sim;
  Event bad(sim);
  std::string caught;
  sim.start(catcher(bad | timeout_event(sim, 10), caught));
  sim.schedule_at(1.0, [&] { bad.fail(std::make_exception_ptr(std::runtime_error("member"))); });
  sim.run();
  EXPECT_EQ(caught, "member");
}

ValueProcess<int> worker(Simulation& sim, int n) {
  co_await sim.timeout(static_cast<double>(n));
  co_return n * 10;
}

Process boss(Simulation& sim, std::vector<int>& got) {
  const Event a = sim.completion(sim.start(worker(sim, 2)));
  const Event b = sim.completion(sim.start(worker(sim, 1)));
  got.push_back(std::any_cast<int>(co_await a));
  got.push_back(std::any_cast<int>(co_await b));  // already processed: at once
  got.push_back(static_cast<int>(sim.now()));
}

TEST(ProcessValue, TheCompletionEventCarriesTheReturnedValue) {
  Simulation sim;
  std::vector<int> got;
  sim.start(boss(sim, got));
  sim.run();
  EXPECT_EQ(got, (std::vector<int>{20, 10, 2}));
}

ValueProcess<int> thrower(Simulation& sim) {
  co_await sim.timeout(1);
  throw std::runtime_error("worker failed");
}

TEST(ProcessValue, AFailedProcessFailsItsCompletionEvent) {
  Simulation sim;
  std::string caught;
  sim.start(catcher(sim.completion(sim.start(thrower(sim))), caught));
  EXPECT_THROW(sim.run(), std::runtime_error);  // the failure itself leaves run()
  sim.run();
  EXPECT_EQ(caught, "worker failed");
}

TEST(Simulation, RunBeforeStopsAheadOfEventsDueAtTheLimit) {
  Simulation sim;
  std::vector<double> ran;
  sim.schedule_at(5.0, [&] { ran.push_back(5.0); });
  sim.schedule_at(4.0, [&] { ran.push_back(4.0); });
  sim.run_before(5.0);
  EXPECT_EQ(ran, (std::vector<double>{4.0}));
  EXPECT_EQ(sim.now(), 5.0);
  sim.run();
  EXPECT_EQ(ran, (std::vector<double>{4.0, 5.0}));
}

}  // namespace
}  // namespace sitesim::engine
