// Port of SimPy 4's "Machine Shop" documentation example (deterministic
// variant): failures interrupt a machine's work; the repairman is a
// preemptive resource whose "other jobs" (priority 2) are bumped by repairs
// (priority 1) and resumed with the time left.

#include <array>
#include <string>
#include <vector>

#include "sitesim/engine/priority_resource.h"
#include "simpy_support.h"

namespace sitesim::examples {
namespace {

using engine::Interrupt;
using engine::Preempted;
using engine::PriorityResource;
using engine::Process;
using engine::ProcessId;
using engine::Simulation;

constexpr double kRepairTime = 3;
constexpr double kJobDuration = 10;
const std::array<std::vector<double>, 2> kFailureGaps = {{{8, 9, 11}, {13, 6, 19}}};

struct Machine {
  std::string name;
  Lcg rng;
  int parts_made = 0;
  bool broken = false;
  ProcessId process;
};

Process working(Simulation& sim, const Log& log, Machine& m, PriorityResource& repairman) {
  for (;;) {
    double done_in = 1.75 + 0.5 * static_cast<double>(m.rng.next() % 8);
    while (done_in != 0) {
      const double start = sim.now();
      bool interrupted = false;
      try {
        co_await sim.timeout(done_in);
        done_in = 0;
      } catch (const Interrupt&) {
        interrupted = true;  // C++ cannot co_await inside a handler
      }
      if (!interrupted) continue;
      m.broken = true;
      done_in -= sim.now() - start;
      log(m.name, "broken, " + Log::fixed(done_in) + " left");
      {
        PriorityResource::Request req = repairman.request(1);
        co_await req;
        log(m.name, "repair starts");
        co_await sim.timeout(kRepairTime);
      }
      m.broken = false;
      log(m.name, "repaired");
    }
    ++m.parts_made;
    log(m.name, "part " + std::to_string(m.parts_made) + " done");
  }
}

Process break_machine(Simulation& sim, Machine& m, const std::vector<double>& gaps) {
  for (std::size_t i = 0;; i = (i + 1) % gaps.size()) {
    co_await sim.timeout(gaps[i]);
    if (!m.broken) sim.interrupt(m.process);
  }
}

Process other_jobs(Simulation& sim, const Log& log, PriorityResource& repairman) {
  for (;;) {
    double done_in = kJobDuration;
    while (done_in != 0) {
      PriorityResource::Request req = repairman.request(2);
      co_await req;
      log("repairman", "other job, " + Log::fixed(done_in) + " left");
      const double start = sim.now();
      bool preempted = false;
      double since = 0;
      try {
        co_await sim.timeout(done_in);
        done_in = 0;
      } catch (const Interrupt& interrupt) {
        preempted = true;
        since = std::any_cast<const Preempted&>(interrupt.cause()).usage_since;
      }
      if (preempted) {
        done_in -= sim.now() - start;
        log("repairman", "preempted, had it since " + Log::fixed(since));
      }
    }
    log("repairman", "other job done");
  }
}

}  // namespace

void machine_shop(std::ostream& out) {
  Simulation sim;
  const Log log{sim, out};
  PriorityResource repairman(sim, 1, /*preemptive=*/true);
  std::array<Machine, 2> machines;
  for (std::size_t i = 0; i < machines.size(); ++i) {
    Machine& m = machines[i];
    m.name = "machine" + std::to_string(i);
    m.rng = Lcg{i + 1};
    m.process = sim.start(working(sim, log, m, repairman));
    sim.start(break_machine(sim, m, kFailureGaps[i]));
  }
  sim.start(other_jobs(sim, log, repairman));
  sim.run_before(40);
}

}  // namespace sitesim::examples
