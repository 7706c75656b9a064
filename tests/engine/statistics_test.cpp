// Tally, TimeWeighted, summarise and the t table against direct computations.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "sitesim/engine/statistics.h"

namespace sitesim::engine {
namespace {

TEST(Statistics, TallyMatchesATwoPassComputationOnRandomData) {
  std::mt19937_64 gen(17);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> x;
    Tally t;
    const double offset = 1e6 * trial;  // large means must not cancel
    for (int i = 0; i < 10 + 50 * trial; ++i) {
      x.push_back(offset + u(gen));
      t.add(x.back());
    }
    double mean = 0.0;
    for (double v : x) mean += v;
    mean /= static_cast<double>(x.size());
    double ss = 0.0;
    for (double v : x) ss += (v - mean) * (v - mean);
    const double var = ss / static_cast<double>(x.size() - 1);
    EXPECT_NEAR(t.mean(), mean, 1e-9 * (1.0 + std::abs(mean)));
    EXPECT_NEAR(t.variance(), var, 1e-6 * var);
    EXPECT_EQ(t.min(), *std::min_element(x.begin(), x.end()));
    EXPECT_EQ(t.max(), *std::max_element(x.begin(), x.end()));
  }
}

TEST(Statistics, CiHalfWidthUsesStudentT) {
  Tally t;
  for (double v : {1.0, 2.0, 3.0, 4.0}) t.add(v);
  // sd = sqrt(5/3), n = 4, t_{0.975,3} = 3.18245.
  EXPECT_NEAR(t.ci95_halfwidth(), 3.18245 * std::sqrt(5.0 / 3.0) / 2.0, 1e-9);
  Tally one;
  one.add(3.0);
  EXPECT_TRUE(std::isinf(one.ci95_halfwidth()));
}

TEST(Statistics, StudentTQuantileIsMonotoneAndTendsToTheNormal) {
  EXPECT_NEAR(student_t_975(1), 12.7062, 1e-4);
  EXPECT_NEAR(student_t_975(10), 2.22814, 1e-5);
  EXPECT_NEAR(student_t_975(60), 2.00030, 1e-5);
  EXPECT_NEAR(student_t_975(50), 2.00856, 2e-4);   // interpolated; table value 2.00856
  EXPECT_NEAR(student_t_975(200), 1.97190, 2e-4);  // interpolated; table value 1.97190
  EXPECT_NEAR(student_t_975(1000000), 1.95996, 1e-4);
  for (std::uint64_t df = 1; df < 500; ++df) ASSERT_GE(student_t_975(df), student_t_975(df + 1));
}

TEST(Statistics, TimeWeightedAverageOfAStepFunction) {
  TimeWeighted w(0.0, 1.0);  // 1 on [0,2), 3 on [2,5), 0 on [5,10]
  w.update(2.0, 3.0);
  w.update(5.0, 0.0);
  EXPECT_NEAR(w.integral(10.0), 2.0 + 9.0, 1e-12);
  EXPECT_NEAR(w.mean(10.0), 1.1, 1e-12);
  w.reset(5.0);
  EXPECT_NEAR(w.mean(10.0), 0.0, 1e-12);
  EXPECT_EQ(TimeWeighted(3.0, 7.0).mean(3.0), 7.0);
}

TEST(Statistics, SummariseGivesMeanSdAndInterval) {
  const std::vector<double> v{10.0, 12.0, 14.0};
  const Summary s = summarise(v);
  EXPECT_EQ(s.n, 3u);
  EXPECT_NEAR(s.mean, 12.0, 1e-12);
  EXPECT_NEAR(s.sd, 2.0, 1e-12);
  EXPECT_NEAR(s.ci95_halfwidth, 4.30265 * 2.0 / std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(s.upper() - s.lower(), 2.0 * s.ci95_halfwidth, 1e-12);
}

TEST(Statistics, CounterCountsAndResets) {
  Counter c;
  c.add();
  c.add(4);
  EXPECT_EQ(c.value(), 5u);
  c.reset();
  EXPECT_EQ(c.value(), 0u);
}

}  // namespace
}  // namespace sitesim::engine
