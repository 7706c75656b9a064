// Throughput of the discrete-event kernel (targets: >= 20 M events/s
// raw at queue size 10^4; >= 5 M events/s for a process-based M/M/1 model).
// Raw throughput uses the classic "hold" model: the queue is pre-filled with
// N events and every executed event schedules one more, so the size stays N.

#include <benchmark/benchmark.h>

#include <array>
#include <cstdint>

#include "sitesim/engine/priority_resource.h"
#include "sitesim/engine/random.h"
#include "sitesim/engine/resource.h"
#include "sitesim/engine/simulation.h"

namespace {

using sitesim::engine::EventQueue;
using sitesim::engine::PoppedEvent;
using sitesim::engine::PriorityResource;
using sitesim::engine::Process;
using sitesim::engine::RandomStream;
using sitesim::engine::Resource;
using sitesim::engine::Simulation;

// Pre-drawn exponential increments, so the RNG's cost is not measured.
struct Increments {
  std::array<double, 4096> values{};
  std::uint32_t next = 0;
  explicit Increments(double mean) {
    RandomStream rng = sitesim::engine::make_stream(1, 0, "bench");
    for (double& v : values) v = rng.exponential(mean);
  }
  double operator()() noexcept { return values[next++ & (values.size() - 1)]; }
};

// The queue alone: push and pop of timed events with a trivial callback.
void BM_EventQueueHold(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  EventQueue queue;
  Increments inc(static_cast<double>(n));
  for (std::size_t i = 0; i < n; ++i)
    queue.push(
        inc(), 0, [] {}, nullptr);
  PoppedEvent ev;
  for (auto _ : state) {
    queue.pop_until(1e300, ev);
    queue.callback(ev.slot)();
    queue.release(ev.slot);
    queue.push(
        ev.time + inc(), 0, [] {}, nullptr);
  }
  state.counters["events/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EventQueueHold)->RangeMultiplier(10)->Range(1000, 1000000);

// Through Simulation: every event is a callback that schedules its successor.
struct Rescheduler {
  Simulation* sim;
  Increments* inc;
  void operator()() const { sim->schedule((*inc)(), Rescheduler{sim, inc}); }
};

void BM_SimulationHold(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Simulation sim;
  Increments inc(static_cast<double>(n));
  for (std::size_t i = 0; i < n; ++i) sim.schedule(inc(), Rescheduler{&sim, &inc});
  for (auto _ : state) sim.step();
  state.counters["events/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SimulationHold)->RangeMultiplier(10)->Range(1000, 1000000);

// Process-based M/M/1 (rho = 0.9), written as SimPy users write it: a source
// process starts one customer process per arrival; a customer requests the
// server, holds it for an exponential time and releases it.
Process customer(Simulation& sim, Resource& server, double service) {
  co_await server.request();
  co_await sim.timeout(service);
  server.release();
}

Process source(Simulation& sim, Resource& server, RandomStream& rng) {
  for (;;) {
    co_await sim.timeout(rng.exponential(1.0 / 0.9));
    sim.start(customer(sim, server, rng.exponential(1.0)));
  }
}

// One run of an M/M/1 model, 100 s of simulated time per iteration;
// `customers` is the number served, from the server and the time simulated.
template <class Server, class Source, class Customers>
void run_mm1(benchmark::State& state, Source make_source, Customers customers) {
  Simulation sim;
  Server server(sim, 1);
  RandomStream rng = sitesim::engine::make_stream(7, 0, "mm1");
  sim.start(make_source(sim, server, rng));
  const std::uint64_t before = sim.executed();
  double t = 0.0;
  for (auto _ : state) {
    t += 100.0;
    sim.run_until(t);
  }
  const auto events = static_cast<double>(sim.executed() - before);
  state.counters["events/s"] = benchmark::Counter(events, benchmark::Counter::kIsRate);
  state.counters["customers/s"] =
      benchmark::Counter(customers(server, t), benchmark::Counter::kIsRate);
  state.SetItemsProcessed(static_cast<std::int64_t>(events));
}

void BM_ProcessMM1(benchmark::State& state) {
  run_mm1<Resource>(state, source, [](const Resource& server, double) {
    return static_cast<double>(server.grants());
  });
}
BENCHMARK(BM_ProcessMM1);

// The same M/M/1 with the SimPy-ordered, event-based resource: each request
// and release is an event of its own, as in SimPy (docs/engine.md).
Process event_customer(Simulation& sim, PriorityResource& server, double service) {
  PriorityResource::Request req = server.request();
  co_await req;
  co_await sim.timeout(service);
}

Process event_source(Simulation& sim, PriorityResource& server, RandomStream& rng) {
  for (;;) {
    co_await sim.timeout(rng.exponential(1.0 / 0.9));
    sim.start(event_customer(sim, server, rng.exponential(1.0)));
  }
}

void BM_EventMM1(benchmark::State& state) {
  // PriorityResource counts no grants: the expected number served (rate 0.9).
  run_mm1<PriorityResource>(state, event_source,
                            [](const PriorityResource&, double t) { return t * 0.9; });
}
BENCHMARK(BM_EventMM1);

}  // namespace

BENCHMARK_MAIN();
