// The 95% intervals of count, fraction and time figures against closed forms
// (chi-square table values for the exact Poisson interval, the Wilson formula
// worked by hand) and the rule that no interval leaves its figure's range.
#include "sitesim/activities/metric_intervals.h"

#include <gtest/gtest.h>

#include <random>

namespace sitesim::activities {
namespace {

TEST(MetricIntervals, MethodsByMetricName) {
  EXPECT_EQ(interval_method("conflicts.naive"), IntervalMethod::poisson);
  EXPECT_EQ(interval_method("conflicts.residual"), IntervalMethod::poisson);
  EXPECT_EQ(interval_method("trips.unreachable"), IntervalMethod::poisson);
  EXPECT_EQ(interval_method("finished_fraction"), IntervalMethod::wilson);
  EXPECT_EQ(interval_method("fleets.trucks.utilization"), IntervalMethod::t_unit);
  EXPECT_EQ(interval_method("resources.loader.utilization"), IntervalMethod::t_unit);
  EXPECT_EQ(interval_method("makespan"), IntervalMethod::t_positive);
  EXPECT_EQ(interval_method("conflicts.exposure"), IntervalMethod::t_positive);
}

TEST(MetricIntervals, PoissonZeroEventsIsTheRuleOfThreeAndAHalf) {
  // S = 0: lower 0, upper chi2(0.975; 2) / 2n = -ln(0.025) / n = 3.68888 / n.
  const auto [lo, hi] = poisson_mean_interval(0.0, 5);
  EXPECT_EQ(lo, 0.0);
  EXPECT_NEAR(hi, -std::log(0.025) / 5.0, 1e-12);
}

TEST(MetricIntervals, PoissonEightEventsMatchesTheChiSquareTable) {
  // S = 8: chi2(0.025; 16) = 6.908, chi2(0.975; 18) = 31.526 (table values, 3 decimals).
  const auto [lo, hi] = poisson_mean_interval(8.0, 4);
  EXPECT_NEAR(lo, 6.908 / 8.0, 1e-3 / 8.0);
  EXPECT_NEAR(hi, 31.526 / 8.0, 1e-3 / 8.0);
}

TEST(MetricIntervals, CountsThatVaryLikePoissonGetTheExactInterval) {
  // Every replication saw 2 conflicts: no spread, so the t-interval is [2, 2]
  // and the exact interval of S = 8 over n = 4 is the answer.
  const Stat s = summarise_metric("conflicts.naive", {2, 2, 2, 2});
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_NEAR(s.lo, 6.908 / 8.0, 1e-3 / 8.0);
  EXPECT_NEAR(s.hi, 31.526 / 8.0, 1e-3 / 8.0);
}

TEST(MetricIntervals, OverdispersedCountsAreWidenedToTheClippedTInterval) {
  // {0, 0, 0, 12}: mean 3, sd 6, t(0.975; 3) = 3.182446, half 9.547; the t
  // upper end 12.547 is above the Poisson one (S = 12: chi2(0.975; 26)/8 = 5.2412).
  // (1e-4: the engine's t quantile is good to about 5 digits.)
  const Stat s = summarise_metric("conflicts.naive", {0, 0, 0, 12});
  EXPECT_EQ(s.lo, 0.0);
  EXPECT_NEAR(s.hi, 3.0 + 3.182446 * 6.0 / 2.0, 1e-4);
}

TEST(MetricIntervals, WilsonByHand) {
  // k = 3 of n = 10, z = 1.959964: centre (0.3 + z^2/20) / (1 + z^2/10) = 0.355452,
  // half z / (1 + z^2/10) sqrt(0.021 + z^2/400) = 0.247773.
  const auto [lo, hi] = wilson_interval(3.0, 10);
  EXPECT_NEAR(lo, 0.107791, 1e-6);
  EXPECT_NEAR(hi, 0.603222, 1e-6);
  const auto [lo0, hi0] = wilson_interval(0.0, 10);
  EXPECT_EQ(lo0, 0.0);
  EXPECT_NEAR(hi0, 0.277533, 1e-6);
  const Stat s = summarise_metric("finished_fraction", {1, 1, 1, 1, 1, 1, 1, 1, 1, 1});
  EXPECT_DOUBLE_EQ(s.hi, 1.0);
  EXPECT_NEAR(s.lo, 1.0 - hi0, 1e-12);
}

TEST(MetricIntervals, TimesAreClippedAtZeroAndFractionsAtOne) {
  // {0, 0, 0, 10}: mean 2.5, sd 5, half 3.182446 * 5 / 2 = 7.956: lo -5.456 -> 0.
  const Stat e = summarise_metric("conflicts.exposure", {0, 0, 0, 10});
  EXPECT_EQ(e.lo, 0.0);
  EXPECT_NEAR(e.hi, 2.5 + 3.182446 * 2.5, 1e-4);
  const Stat u = summarise_metric("fleets.trucks.utilization", {1.0, 1.0, 0.2});
  EXPECT_LE(u.hi, 1.0);
  EXPECT_DOUBLE_EQ(u.hi, 1.0);
}

TEST(MetricIntervals, OneReplicationHasNoSpread) {
  const Stat s = summarise_metric("conflicts.naive", {3});
  EXPECT_EQ(s.lo, 3.0);
  EXPECT_EQ(s.hi, 3.0);
}

TEST(MetricIntervals, NoNonNegativeFigureGetsAnIntervalBelowZero) {
  // Skewed samples with many zeros (the shape of conflict counts and exposure)
  // are where a plain t-interval goes negative: every method must not.
  std::mt19937_64 rng(7);
  std::bernoulli_distribution zero(0.7);
  std::exponential_distribution<double> size(0.2);
  for (const std::string metric : {"conflicts.naive", "conflicts.exposure", "trips.mean_wait",
                                   "makespan", "finished_fraction", "fleets.trucks.utilization"}) {
    for (int trial = 0; trial < 200; ++trial) {
      std::vector<double> xs(2 + trial % 9);
      for (double& x : xs) {
        x = zero(rng) ? 0.0 : std::floor(size(rng));
        if (metric == "finished_fraction") x = x > 0 ? 1.0 : 0.0;
        if (metric == "fleets.trucks.utilization") x = std::min(1.0, x / 10.0);
      }
      const Stat s = summarise_metric(metric, xs);
      EXPECT_GE(s.lo, 0.0) << metric;
      EXPECT_LE(s.lo, s.mean) << metric;
      EXPECT_GE(s.hi, s.mean) << metric;
      if (metric == "finished_fraction" || metric == "fleets.trucks.utilization") {
        EXPECT_LE(s.hi, 1.0) << metric;
      }
    }
  }
}

}  // namespace
}  // namespace sitesim::activities
