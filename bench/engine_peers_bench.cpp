// sitesim's side of the M/M/1 measured beside its peers (docs/performance.md,
// "The engine beside its peers"): the same model as bench/peers/simcpp20_mm1.cpp
// and bench/peers/simpy_mm1.py, on the same pre-drawn arrival sequence
// (bench/peers/mm1_stream.h): rho = 0.75, a source process starts one
// customer process per arrival, a customer requests the server, holds it for
// its service time and releases it. One iteration simulates all customers;
// five repetitions, the minimum CPU time is the figure compared.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "peers/mm1_stream.h"
#include "sitesim/engine/priority_resource.h"
#include "sitesim/engine/resource.h"
#include "sitesim/engine/simulation.h"

namespace {

using sitesim::engine::PriorityResource;
using sitesim::engine::Process;
using sitesim::engine::Resource;
using sitesim::engine::Simulation;
using sitesim_bench::MM1Stream;

constexpr std::size_t kCustomers = 1000000;

const MM1Stream& stream() {
  static const MM1Stream s(kCustomers);
  return s;
}

// The fast primitives (sitesim's default ordering).
Process customer(Simulation& sim, Resource& server, double service) {
  co_await server.request();
  co_await sim.timeout(service);
  server.release();
}

Process source(Simulation& sim, Resource& server, const MM1Stream& s) {
  for (std::size_t i = 0; i < s.interarrival.size(); ++i) {
    co_await sim.timeout(s.interarrival[i]);
    sim.start(customer(sim, server, s.service[i]));
  }
}

// The SimPy-ordered, event-based resource (each request and release an event
// of its own, as in SimPy).
Process event_customer(Simulation& sim, PriorityResource& server, double service) {
  PriorityResource::Request req = server.request();
  co_await req;
  co_await sim.timeout(service);
}

Process event_source(Simulation& sim, PriorityResource& server, const MM1Stream& s) {
  for (std::size_t i = 0; i < s.interarrival.size(); ++i) {
    co_await sim.timeout(s.interarrival[i]);
    sim.start(event_customer(sim, server, s.service[i]));
  }
}

template <class Server, class Source>
void run_mm1(benchmark::State& state, Source make_source) {
  const MM1Stream& s = stream();
  double end = 0.0;
  for (auto _ : state) {
    Simulation sim;
    Server server(sim, 1);
    sim.start(make_source(sim, server, s));
    sim.run();
    end = sim.now();
  }
  state.counters["customers/s"] = benchmark::Counter(static_cast<double>(kCustomers),
                                                     benchmark::Counter::kIsIterationInvariantRate);
  // The peers print the same end time: the check that all ran one model.
  state.counters["end_time"] = end;
}

void BM_PeerMM1(benchmark::State& state) { run_mm1<Resource>(state, source); }
void BM_PeerMM1Event(benchmark::State& state) { run_mm1<PriorityResource>(state, event_source); }

double min_of(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

BENCHMARK(BM_PeerMM1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(5)
    ->ComputeStatistics("min", min_of);
BENCHMARK(BM_PeerMM1Event)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(5)
    ->ComputeStatistics("min", min_of);

}  // namespace

BENCHMARK_MAIN();
