// Port of SimPy 4's "Bank Renege" documentation example (deterministic
// variant): customers wait for one counter at most their patience,
// `req | timeout` (an any_of), and renege when the timeout wins.

#include <string>
#include <vector>

#include "sitesim/engine/priority_resource.h"
#include "simpy_support.h"

namespace sitesim::examples {
namespace {

using engine::ConditionValue;
using engine::PriorityResource;
using engine::Process;
using engine::Simulation;

struct Customer {
  double arrival, patience, service;
};
const std::vector<Customer> kCustomers = {{0, 5, 7},     {1, 3, 2},       {2, 6, 3},
                                          {4, 6, 1},     {5, 10, 4},      {11, 3, 2},
                                          {12, 10, 2.5}, {16.5, 1, 1.25}, {20, 2, 1}};

Process customer(Simulation& sim, const Log& log, std::string name, PriorityResource& counter,
                 Customer c) {
  const double arrive = sim.now();
  log(name, "arrives");
  PriorityResource::Request req = counter.request();  // the `with` block
  const std::any results = co_await (req.event() | engine::timeout_event(sim, c.patience));
  const double wait = sim.now() - arrive;
  if (std::any_cast<const ConditionValue&>(results).contains(req)) {
    log(name, "served after waiting " + Log::fixed(wait));
    co_await sim.timeout(c.service);
    log(name, "leaves");
  } else {
    log(name, "reneged after " + Log::fixed(wait));
  }
}

Process source(Simulation& sim, const Log& log, PriorityResource& counter) {
  for (std::size_t i = 0; i < kCustomers.size(); ++i) {
    co_await sim.timeout(kCustomers[i].arrival - sim.now());
    const std::string name = "customer" + std::to_string(i);
    sim.start(customer(sim, log, name, counter, kCustomers[i]));
  }
}

}  // namespace

void bank_renege(std::ostream& out) {
  Simulation sim;
  const Log log{sim, out};
  PriorityResource counter(sim, 1);
  sim.start(source(sim, log, counter));
  sim.run();
}

}  // namespace sitesim::examples
