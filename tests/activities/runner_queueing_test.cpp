// Fleet cycles against queueing theory (docs/runner.md): one loader
// and N trucks is a finite-source queue; with fixed times the production is
// min(N / cycle, 1 / load).
#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace sitesim::activities {
namespace {

// A straight haul road of `distance` units at speed 10, dumping for `dump` s.
Scenario haul_scenario(int trucks, const std::string& load, double distance, double dump,
                       int cycles, int reps) {
  std::ostringstream y;
  y << "sitesim: 1\nsite:\n  boundary: [[0, 0], [" << distance + 20 << ", 0], [" << distance + 20
    << ", 100], [0, 100]]\n  points: {pit: [10, 50], dump: [" << distance + 10 << ", 50]}\n"
    << "resources: {loader: {capacity: 1}}\nfleets:\n  - id: trucks\n    count: " << trucks
    << "\n    radius: 2\n    speed: 10\n    start_at: pit\n    cycle:\n      - {use: loader, "
       "duration: "
    << load << "}\n      - {travel: [pit, dump]}\n      - {delay: " << dump
    << "}\n      - {travel: [dump, pit]}\n"
    << "activities:\n  - {id: haul, work: {fleet: trucks, cycles: " << cycles << "}}\n"
    << "run: {seed: 3, replications: " << reps << ", horizon: 1000d}\n";
  LoadResult r = load_scenario_text(y.str(), "haul.yaml");
  EXPECT_TRUE(r.scenario) << (r.diagnostics.empty() ? "" : r.diagnostics[0].to_string());
  return *r.scenario;
}

// Finite-source M/M/1//N with loading rate mu and return rate lambda
// (the return time may have any distribution with mean 1/lambda):
// P0 = [sum_{n=0..N} N!/(N-n)! (lambda/mu)^n]^-1, U = 1 - P0.
double finite_source_utilisation(int n_trucks, double lambda, double mu) {
  double sum = 0.0, term = 1.0;
  for (int n = 0; n <= n_trucks; ++n) {
    sum += term;
    term *= static_cast<double>(n_trucks - n) * lambda / mu;
  }
  return 1.0 - 1.0 / sum;
}

struct Case {
  int trucks;
  double load_mean;
  double distance;
  double dump;
};

class FiniteSource : public ::testing::TestWithParam<Case> {};

TEST_P(FiniteSource, ProductionAndLoaderUtilisationMatchTheFormula) {
  const Case c = GetParam();
  const int cycles = 5000, reps = 12;
  const Scenario sc =
      haul_scenario(c.trucks, "{exponential: {mean: " + std::to_string(c.load_mean) + "}}",
                    c.distance, c.dump, cycles, reps);
  const RunResult r = run_scenario(sc, {});
  const double ret = 2.0 * c.distance / 10.0 + c.dump;  // deterministic return time, s
  const double u = finite_source_utilisation(c.trucks, 1.0 / ret, 1.0 / c.load_mean);
  const double production = u / c.load_mean;  // loads per second
  std::vector<double> prod, util;
  for (const auto& rep : r.replications) {
    prod.push_back(static_cast<double>(cycles) / rep.makespan);
    util.push_back(rep.resources.at(0).utilization);
  }
  auto mean_se = [](const std::vector<double>& v) {
    double m = 0.0, s = 0.0;
    for (double x : v) m += x;
    m /= static_cast<double>(v.size());
    for (double x : v) s += (x - m) * (x - m);
    return std::pair{
        m, std::sqrt(s / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()))};
  };
  const auto [pm, pse] = mean_se(prod);
  const auto [um, use] = mean_se(util);
  // 3 standard errors plus 0.5% for the start-up transient (all trucks queue at t = 0).
  EXPECT_NEAR(pm, production, 3 * pse + 0.005 * production) << "trucks " << c.trucks;
  EXPECT_NEAR(um, u, 3 * use + 0.005 * u) << "trucks " << c.trucks;
  // The estimate must be sharp enough for the check to mean something (a 3%
  // error in the model must fail it).
  EXPECT_LT(3 * pse + 0.005 * production, 0.025 * production);
}

INSTANTIATE_TEST_SUITE_P(Fleets, FiniteSource,
                         ::testing::Values(Case{1, 120, 300, 60}, Case{3, 120, 300, 60},
                                           Case{5, 60, 500, 30}, Case{8, 120, 200, 40}));

TEST(DeterministicFleet, ProductionIsTheSmallerOfTruckAndLoaderRates) {
  const double load = 60.0, distance = 300.0, dump = 30.0;
  const double cycle = load + 2.0 * distance / 10.0 + dump;  // 150 s
  const int cycles = 400;
  for (int trucks = 1; trucks <= 5; ++trucks) {
    const Scenario sc = haul_scenario(trucks, "60", distance, dump, cycles, 1);
    const RunResult r = run_scenario(sc, {});
    const double expected = std::min(trucks / cycle, 1.0 / load);
    const double got = cycles / r.replications[0].makespan;
    // The first cycle of each truck starts staggered behind the loader: at most one cycle of transient.
    EXPECT_NEAR(got, expected, expected * cycle * expected / cycles * trucks + 1e-9)
        << trucks << " trucks";
    EXPECT_EQ(r.replications[0].fleets[0].cycles, cycles);
  }
}

TEST(DeterministicFleet, MakespanOfOneTruckIsCyclesTimesCycleTime) {
  // Hand calculation: one truck, no queueing: C cycles of (60 + 30 + 2 * 30) s.
  const Scenario sc = haul_scenario(1, "60", 300, 30, 10, 1);
  EXPECT_DOUBLE_EQ(run_scenario(sc, {}).replications[0].makespan, 10 * 150.0);
}

}  // namespace
}  // namespace sitesim::activities
