// Port of SimPy 4's "Gas Station Refueling" documentation example
// (deterministic variant): two pumps draw from a container; a control
// process calls a tank truck (a sub-process) when the level is low.

#include <string>
#include <utility>
#include <vector>

#include "sitesim/engine/priority_resource.h"
#include "sitesim/engine/store.h"
#include "simpy_support.h"

namespace sitesim::examples {
namespace {

using engine::Container;
using engine::PriorityResource;
using engine::Process;
using engine::Simulation;

constexpr double kStationSize = 100;
constexpr double kThreshold = 35;
constexpr double kRefuelingSpeed = 2;
constexpr double kTruckTime = 30;
const std::vector<std::pair<double, double>> kCars = {{2, 40},  {6, 36},  {25, 30}, {27, 10},
                                                      {45, 30}, {50, 45}, {58, 12}, {66, 20}};

Process car(Simulation& sim, const Log& log, std::string name, PriorityResource& pumps,
            Container& tank, double liters) {
  log(name, "arrives");
  PriorityResource::Request req = pumps.request();
  co_await req;
  log(name,
      "at pump, needs " + Log::fixed(liters) + " L, tank has " + Log::fixed(tank.level()) + " L");
  co_await tank.get(liters);
  log(name, "got " + Log::fixed(liters) + " L");
  co_await sim.timeout(liters / kRefuelingSpeed);
  log(name, "leaves");
}

Process truck(Simulation& sim, const Log& log, Container& tank) {
  co_await sim.timeout(kTruckTime);
  const double amount = tank.capacity() - tank.level();
  log("truck", "arrives, refilling " + Log::fixed(amount) + " L");
  co_await tank.put(amount);
  log("truck", "done, tank has " + Log::fixed(tank.level()) + " L");
}

Process control(Simulation& sim, const Log& log, Container& tank) {
  for (;;) {
    if (tank.level() < kThreshold) {
      log("control", "level " + Log::fixed(tank.level()) + " L, calling tank truck");
      co_await sim.completion(sim.start(truck(sim, log, tank)));
    }
    co_await sim.timeout(10);
  }
}

Process source(Simulation& sim, const Log& log, PriorityResource& pumps, Container& tank) {
  for (std::size_t i = 0; i < kCars.size(); ++i) {
    co_await sim.timeout(kCars[i].first - sim.now());
    sim.start(car(sim, log, "car" + std::to_string(i), pumps, tank, kCars[i].second));
  }
}

}  // namespace

void gas_station(std::ostream& out) {
  Simulation sim;
  const Log log{sim, out};
  PriorityResource pumps(sim, 2);
  Container tank(sim, kStationSize, kStationSize);
  sim.start(control(sim, log, tank));
  sim.start(source(sim, log, pumps, tank));
  sim.run_before(150);
}

}  // namespace sitesim::examples
