// Port of SimPy 4's "Process Communication" documentation example
// (deterministic variant): a producer and two competing consumers share a
// Store of capacity 2; fitters take parts from a FilterStore.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "sitesim/engine/store.h"
#include "simpy_support.h"

namespace sitesim::examples {
namespace {

using engine::FilterStore;
using engine::Process;
using engine::Simulation;
using engine::Store;
using Message = std::pair<std::string, double>;  // text, time sent

constexpr int kMessages = 8;
const std::vector<std::string> kParts = {"bolt0", "bolt1", "nut2", "washer3", "nut4", "bolt5"};

Process producer(Simulation& sim, const Log& log, Store<Message>& pipe) {
  for (int i = 0; i < kMessages; ++i) {
    co_await sim.timeout(2);
    const std::string text = "msg" + std::to_string(i);
    log("producer", "sends " + text);
    co_await pipe.put(Message{text, sim.now()});
    log("producer", text + " stored");
  }
}

Process consumer(Simulation& sim, const Log& log, std::string name, double consume_time,
                 Store<Message>& pipe) {
  for (;;) {
    const Message m = std::any_cast<Message>(co_await pipe.get());
    const std::string late = m.second < sim.now() ? " late" : "";
    log(name, "received " + m.first + " sent at " + Log::fixed(m.second) + late);
    co_await sim.timeout(consume_time);
  }
}

Process supplier(Simulation& sim, const Log& log, FilterStore<std::string>& parts) {
  co_await sim.timeout(1.5);
  for (const std::string& part : kParts) {
    co_await sim.timeout(3);
    log("supplier", "puts " + part);
    co_await parts.put(part);
  }
}

Process fitter(Simulation& sim, const Log& log, std::string name, std::string kind,
               FilterStore<std::string>& parts) {
  for (;;) {
    // The get is made before the co_await: GCC 12 mishandles a lambda
    // temporary inside a co_await expression.
    const engine::Event get =
        parts.get([kind](const std::string& p) { return p.rfind(kind, 0) == 0; });
    const auto part = std::any_cast<std::string>(co_await get);
    log(name, "takes " + part);
    co_await sim.timeout(4);
  }
}

}  // namespace

void process_communication(std::ostream& out) {
  Simulation sim;
  const Log log{sim, out};
  Store<Message> pipe(sim, 2);
  sim.start(producer(sim, log, pipe));
  sim.start(consumer(sim, log, "consumer0", 7, pipe));
  sim.start(consumer(sim, log, "consumer1", 9, pipe));
  FilterStore<std::string> parts(sim);
  sim.start(supplier(sim, log, parts));
  sim.start(fitter(sim, log, "nutfitter", "nut", parts));
  sim.start(fitter(sim, log, "boltfitter", "bolt", parts));
  sim.run();
}

}  // namespace sitesim::examples
