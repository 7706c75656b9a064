// Port of the conditions example modelled on SimPy 4's documentation:
// all_of / any_of (& and |) over timeouts, plain events and processes, event
// values and callbacks, process return values, a nested condition.

#include <string>

#include "simpy_support.h"

namespace sitesim::examples {
namespace {

using engine::all_of;
using engine::any_of;
using engine::Event;
using engine::Simulation;
using engine::timeout_event;
using engine::ValueProcess;
using Value = std::any;

ValueProcess<Value> child(Simulation& sim, const Log& log, std::string name, double delay,
                          Value result) {
  log(name, "starts, works " + Log::fixed(delay));
  co_await sim.timeout(delay);
  log(name, "returns " + str(result));
  co_return result;
}

engine::Process signaller(Simulation& sim, const Log& log, Event event, Value value) {
  co_await sim.timeout(1);
  log("signaller", "succeeds event with " + str(value));
  event.succeed(value);
}

Value text(const char* s) { return std::string(s); }

void log_on(const Log& log, Event e, std::string what) {
  e.on_processed([&log, what](const Event&) { log("callback", what); });
}

ValueProcess<Value> main_process(Simulation& sim, const Log& log) {
  Value res = co_await (timeout_event(sim, 1, text("a")) & timeout_event(sim, 2, text("b")));
  log("main", "all_of timeouts -> " + show(res));
  // (The member list is built first: GCC 12 cannot keep an initializer
  // list alive across a co_await in the same expression.)
  const Event slow_or_fast =
      any_of(sim, {timeout_event(sim, 3, text("slow")), timeout_event(sim, 1, text("fast"))});
  res = co_await slow_or_fast;
  log("main", "any_of timeouts -> " + show(res));
  res = co_await (timeout_event(sim, 1, text("x")) | timeout_event(sim, 1, text("y")));
  log("main", "any_of simultaneous -> " + show(res));
  const Value result = co_await sim.completion(sim.start(child(sim, log, "child0", 1.5, 42)));
  log("main", "child0 returned " + str(result));
  const Event p1 = sim.completion(sim.start(child(sim, log, "child1", 2, text("one"))));
  const Event p2 = sim.completion(sim.start(child(sim, log, "child2", 1, text("two"))));
  res = co_await (p1 | p2);
  log("main", "any_of processes -> " + show(res));
  const Event both = all_of(sim, {p1, p2});
  res = co_await both;
  log("main", "all_of processes -> " + show(res));
  Event ev(sim);
  ev.on_processed([&log](const Event& e) { log("callback", "ev has " + str(e.value())); });
  sim.start(signaller(sim, log, ev, text("go")));
  Value value = co_await ev;  // the callback above runs before main resumes
  log("main", "ev gave " + str(value));
  log_on(log, timeout_event(sim, 0), "timeout(0)");
  value = co_await ev;  // already processed: resumes before the timeout(0)
  log("main", "ev again gave " + str(value));
  res = co_await (ev | timeout_event(sim, 5, text("never")));
  log("main", "any_of with processed ev -> " + show(res));
  {
    const Event a = timeout_event(sim, 1, text("a"));
    Event b(sim);
    const Event res_ev = a | b;
    a.state()->callbacks.push_back(
        {[b](const Event&) mutable { b.succeed(text("b")); }, {}, nullptr});
    log_on(log, b, "b processed");
    res = co_await res_ev;
    log("main", "any_of a|b -> " + show(res));  // b triggered, not processed
  }
  {
    const Event a = timeout_event(sim, 2, text("a"));
    const Event b = timeout_event(sim, 1, text("b"));
    const Event c = timeout_event(sim, 3, text("c"));
    res = co_await ((a | b) & c);
    log("main", "nested (a|b)&c -> " + show(res));
  }
  log_on(log, timeout_event(sim, 0), "timeout(0)");
  co_await sim.completion(sim.start(child(sim, log, "child3", 0, text("zero"))));  // starts first
  co_return text("done");
}

}  // namespace

void conditions(std::ostream& out) {
  Simulation sim;
  const Log log{sim, out};
  Event done = sim.completion(sim.start(main_process(sim, log)));
  done.on_processed([&sim](const Event&) { sim.stop(); });  // SimPy's run(until=process)
  sim.run();
  log("env", "run returned " + str(done.value()));
}

}  // namespace sitesim::examples
