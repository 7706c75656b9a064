// Queueing checks (docs/engine.md), each against its closed form within a
// confidence bound over independent seeded replications.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "sitesim/engine/random.h"
#include "sitesim/engine/resource.h"
#include "sitesim/engine/statistics.h"

namespace sitesim::engine {
namespace {

// ---- M/M/1: Lq = rho^2 / (1 - rho) ----------------------------------------

Process customer(Simulation& sim, Resource& server, double service) {
  co_await server.request();
  co_await sim.timeout(service);
  server.release();
}

Process poisson_source(Simulation& sim, Resource& server, RandomStream& rng, double arrival_mean,
                       double service_mean) {
  for (;;) {
    co_await sim.timeout(rng.exponential(arrival_mean));
    sim.start(customer(sim, server, rng.exponential(service_mean)));
  }
}

struct Mm1Result {
  double lq;
  double wq;
  double utilisation;
};

Mm1Result run_mm1(std::uint64_t replication, double rho, double warmup, double horizon) {
  Simulation sim;
  Resource server(sim, 1);
  RandomStream rng = make_stream(2024, replication, "mm1");
  sim.start(poisson_source(sim, server, rng, 1.0 / rho, 1.0));
  sim.run_until(warmup);
  server.reset_statistics();
  sim.run_until(warmup + horizon);
  return {server.mean_queue_length(), server.mean_wait(), server.utilisation()};
}

TEST(QueueingValidation, MM1MeanQueueLengthMatchesRhoSquaredOverOneMinusRho) {
  for (const double rho : {0.5, 0.8}) {
    std::vector<double> lq;
    std::vector<double> wq;
    std::vector<double> util;
    for (std::uint64_t rep = 0; rep < 20; ++rep) {
      const Mm1Result r = run_mm1(rep, rho, 1000.0, 20000.0);
      lq.push_back(r.lq);
      wq.push_back(r.wq);
      util.push_back(r.utilisation);
    }
    const double lq_exact = rho * rho / (1.0 - rho);
    const Summary s = summarise(lq);
    // The bound is informative only when the interval is narrow.
    ASSERT_LT(s.ci95_halfwidth, 0.1 * lq_exact) << "rho " << rho;
    EXPECT_NEAR(s.mean, lq_exact, 3.0 * s.ci95_halfwidth) << "rho " << rho;
    const Summary w = summarise(wq);
    EXPECT_NEAR(w.mean, lq_exact / rho, 3.0 * w.ci95_halfwidth) << "Little: Wq = Lq / lambda";
    const Summary u = summarise(util);
    EXPECT_NEAR(u.mean, rho, 3.0 * u.ci95_halfwidth);
  }
}

// ---- One loader, N trucks (finite source) ---------------------------------

Process truck(Simulation& sim, Resource& loader, RandomStream& rng, double load_mean,
              const std::function<double(RandomStream&)>& travel, Counter& loads) {
  for (;;) {
    co_await loader.request();
    co_await sim.timeout(rng.exponential(load_mean));
    loader.release();
    loads.add();
    co_await sim.timeout(travel(rng));
  }
}

struct FleetResult {
  double utilisation;
  double production;  // loads per second
};

FleetResult run_fleet(std::uint64_t replication, int trucks, double load_mean,
                      const std::function<double(RandomStream&)>& travel, double horizon) {
  Simulation sim;
  Resource loader(sim, 1);
  Counter loads;
  RandomStream rng = make_stream(7, replication, "fleet");
  for (int i = 0; i < trucks; ++i) sim.start(truck(sim, loader, rng, load_mean, travel, loads));
  const double warmup = 500.0;
  sim.run_until(warmup);
  loader.reset_statistics();
  loads.reset();
  sim.run_until(warmup + horizon);
  return {loader.utilisation(), static_cast<double>(loads.value()) / horizon};
}

// P0 = [sum_{n=0..N} N!/(N-n)! (lambda/mu)^n]^-1, U = 1 - P0.
double finite_source_utilisation(int trucks, double load_mean, double travel_mean) {
  const double ratio = load_mean / travel_mean;  // lambda / mu
  double term = 1.0;
  double sum = 1.0;
  for (int n = 1; n <= trucks; ++n) {
    term *= static_cast<double>(trucks - n + 1) * ratio;
    sum += term;
  }
  return 1.0 - 1.0 / sum;
}

void check_fleet(int trucks, const std::function<double(RandomStream&)>& travel,
                 double travel_mean) {
  const double load_mean = 2.0;
  std::vector<double> util;
  std::vector<double> prod;
  for (std::uint64_t rep = 0; rep < 16; ++rep) {
    const FleetResult r = run_fleet(rep, trucks, load_mean, travel, 20000.0);
    util.push_back(r.utilisation);
    prod.push_back(r.production);
  }
  const double u_exact = finite_source_utilisation(trucks, load_mean, travel_mean);
  const Summary u = summarise(util);
  const Summary p = summarise(prod);
  ASSERT_LT(u.ci95_halfwidth, 0.02);
  EXPECT_NEAR(u.mean, u_exact, 3.0 * u.ci95_halfwidth) << trucks << " trucks";
  EXPECT_NEAR(p.mean, u_exact / load_mean, 3.0 * p.ci95_halfwidth) << "production = mu U";
}

TEST(QueueingValidation, FiniteSourceLoaderUtilisationWithExponentialTravel) {
  for (const int n : {1, 3, 6}) {
    check_fleet(
        n, [](RandomStream& r) { return r.exponential(10.0); }, 10.0);
  }
}

TEST(QueueingValidation, FiniteSourceResultIsInsensitiveToTheTravelDistribution) {
  // The formula needs only the travel mean (exponential loading, any travel).
  for (const int n : {2, 5}) {
    check_fleet(
        n, [](RandomStream& r) { return r.uniform(4.0, 16.0); }, 10.0);
    check_fleet(
        n, [](RandomStream&) { return 10.0; }, 10.0);
  }
}

TEST(QueueingValidation, FiniteSourceFormulaDistinguishesFleetSizes) {
  // Guard against a vacuous oracle: the formula must move with N.
  EXPECT_NEAR(finite_source_utilisation(1, 2.0, 10.0), 2.0 / 12.0, 1e-12);
  EXPECT_GT(finite_source_utilisation(6, 2.0, 10.0), finite_source_utilisation(3, 2.0, 10.0) + 0.2);
}

// ---- Deterministic cycles: production = min(N / cycle, 1 / load) -----------

Process fixed_truck(Simulation& sim, Resource& loader, double load, double travel, Counter& loads) {
  for (;;) {
    co_await loader.request();
    co_await sim.timeout(load);
    loader.release();
    loads.add();
    co_await sim.timeout(travel);
  }
}

TEST(QueueingValidation, DeterministicCyclesGiveMinOfFleetRateAndLoaderRate) {
  const double load = 3.0;
  const double travel = 12.0;
  const double horizon = 15000.0;
  for (int n = 1; n <= 9; ++n) {
    Simulation sim;
    Resource loader(sim, 1);
    Counter loads;
    for (int i = 0; i < n; ++i) sim.start(fixed_truck(sim, loader, load, travel, loads));
    sim.run_until(300.0);
    loads.reset();
    sim.run_until(300.0 + horizon);
    const double expected = std::min(n / (load + travel), 1.0 / load);
    const double rate = static_cast<double>(loads.value()) / horizon;
    EXPECT_NEAR(rate, expected, (n + 1) / horizon) << n << " trucks";
  }
}

}  // namespace
}  // namespace sitesim::engine
