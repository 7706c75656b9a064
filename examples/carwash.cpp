// Port of SimPy 4's "Carwash" documentation example (deterministic variant):
// two machines, a wash that is a sub-process the car waits for, arrivals and
// dirt from the examples' LCG.

#include <string>

#include "sitesim/engine/priority_resource.h"
#include "simpy_support.h"

namespace sitesim::examples {
namespace {

using engine::PriorityResource;
using engine::Process;
using engine::Simulation;

constexpr int kMachines = 2;
constexpr double kWashTime = 5;
constexpr int kInterArrival = 7;
constexpr double kSimTime = 38;

struct Carwash {
  explicit Carwash(Simulation& sim) : machine(sim, kMachines) {}
  PriorityResource machine;
  Lcg dirt{42};
};

Process wash(Simulation& sim, const Log& log, Carwash& cw, std::string car) {
  co_await sim.timeout(kWashTime);
  const std::uint64_t pct = 50 + cw.dirt.next() % 50;
  log("carwash", "removed " + std::to_string(pct) + "% of " + car + "'s dirt");
}

Process car(Simulation& sim, const Log& log, std::string name, Carwash& cw) {
  log(name, "arrives");
  PriorityResource::Request request = cw.machine.request();
  co_await request;
  log(name, "enters");
  co_await sim.completion(sim.start(wash(sim, log, cw, name)));
  log(name, "leaves");
}

Process setup(Simulation& sim, const Log& log, Carwash& cw) {
  Lcg gaps{7};
  int i = 0;
  for (; i < 4; ++i) sim.start(car(sim, log, "car" + std::to_string(i), cw));
  --i;
  for (;;) {
    co_await sim.timeout(
        static_cast<double>(kInterArrival - 2 + static_cast<int>(gaps.next() % 5)));
    ++i;
    sim.start(car(sim, log, "car" + std::to_string(i), cw));
  }
}

}  // namespace

void carwash(std::ostream& out) {
  Simulation sim;
  const Log log{sim, out};
  Carwash cw(sim);
  sim.start(setup(sim, log, cw));
  sim.run_before(kSimTime);
}

}  // namespace sitesim::examples
