// The side-by-side M/M/1 (docs/performance.md) written against simcpp20's
// API: a source process starts one customer process per arrival; a customer
// requests the server, holds it for its service time and releases it.
// Not built by sitesim's CMake: it needs a simcpp20 checkout (bench/peers/README.md).
// Prints the CPU seconds of each of 5 runs, the minimum and customers/s, and
// the end time as a check that every program simulated the same thing.

#include <algorithm>
#include <cstdio>
#include <ctime>

#include "fschuetz04/simcpp20.hpp"
#include "mm1_stream.h"

namespace {

simcpp20::process<> customer(simcpp20::simulation<>& sim, simcpp20::resource<>& server,
                             double service) {
  co_await server.request();
  co_await sim.timeout(service);
  server.release();
}

simcpp20::process<> source(simcpp20::simulation<>& sim, simcpp20::resource<>& server,
                           const sitesim_bench::MM1Stream& s) {
  for (std::size_t i = 0; i < s.interarrival.size(); ++i) {
    co_await sim.timeout(s.interarrival[i]);
    customer(sim, server, s.service[i]);
  }
}

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

int main() {
  constexpr std::size_t kCustomers = 1000000;
  const sitesim_bench::MM1Stream stream(kCustomers);
  double best = 1e300;
  for (int run = 0; run < 5; ++run) {
    const double t0 = cpu_seconds();
    double end = 0.0;
    {
      simcpp20::simulation<> sim;
      simcpp20::resource<> server(sim, 1);
      source(sim, server, stream);
      sim.run();
      end = sim.now();
    }
    const double cpu = cpu_seconds() - t0;
    best = std::min(best, cpu);
    std::printf("simcpp20 run %d: %.4f s CPU, end time %.17g\n", run + 1, cpu, end);
  }
  std::printf("simcpp20 min of 5: %.4f s CPU, %.0f customers/s\n", best,
              static_cast<double>(kCustomers) / best);
}
