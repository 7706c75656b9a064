// Random streams: hash oracles, golden first draws (portability), moments and
// CDFs against closed forms, stream independence.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "sitesim/engine/random.h"
#include "sitesim/engine/statistics.h"

namespace sitesim::engine {
namespace {

TEST(Random, HashesMatchTheirPublishedReferenceValues) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
  // First output of the SplitMix64 generator seeded with 0.
  EXPECT_EQ(splitmix64(0), 0xe220a8397b1dcdafULL);
}

TEST(Random, Mt19937_64IsTheStandardsGenerator) {
  // [rand.predef]: the 10000th output of a default-constructed mt19937_64.
  std::mt19937_64 gen;
  gen.discard(9999);
  EXPECT_EQ(gen(), 9981545732273789042ULL);
}

TEST(Random, SameSeedReplicationAndNameGiveTheSameStream) {
  RandomStream a = make_stream(42, 3, "loader");
  RandomStream b = make_stream(42, 3, "loader");
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next_u64(), b.next_u64());
}

TEST(Random, StreamsDifferBySeedReplicationAndName) {
  const std::uint64_t base = make_stream(42, 3, "loader").next_u64();
  EXPECT_NE(make_stream(43, 3, "loader").next_u64(), base);
  EXPECT_NE(make_stream(42, 4, "loader").next_u64(), base);
  EXPECT_NE(make_stream(42, 3, "loader2").next_u64(), base);
  EXPECT_NE(stream_key(1, 2, "x"), stream_key(2, 1, "x"))
      << "seed and replication must not commute";
}

TEST(Random, StreamsWithDifferentNamesAreUncorrelated) {
  const std::vector<std::string> names{"arrivals", "service", "truck-1", "truck-2"};
  const int n = 100000;
  for (std::size_t i = 0; i < names.size(); ++i) {
    for (std::size_t j = i + 1; j < names.size(); ++j) {
      RandomStream a = make_stream(1, 0, names[i]);
      RandomStream b = make_stream(1, 0, names[j]);
      double sxy = 0.0;
      for (int k = 0; k < n; ++k) sxy += (a.uniform01() - 0.5) * (b.uniform01() - 0.5);
      const double r = sxy / n * 12.0;  // correlation; var(U) = 1/12
      EXPECT_LT(std::abs(r), 4.0 / std::sqrt(n)) << names[i] << " vs " << names[j];
    }
  }
}

// Golden values: the first draws of fixed streams. They may change only with
// a deliberate change of the stream derivation or of an algorithm; a change
// on another platform or standard library is a portability bug. Values that
// pass through std::log/exp/sqrt are compared to 4 ulp (EXPECT_DOUBLE_EQ).
TEST(Random, FirstDrawsMatchGoldenValues) {
  RandomStream s = make_stream(2024, 0, "golden");
  EXPECT_EQ(s.next_u64(), 8422287395515367831ULL);
  EXPECT_EQ(s.uniform01(), 0.51707657584046773);  // pure arithmetic: bit-exact
  EXPECT_DOUBLE_EQ(s.exponential(10.0), 20.529859840285319);
  EXPECT_DOUBLE_EQ(s.triangular(1.0, 2.0, 5.0), 2.6252913576632846);
  EXPECT_DOUBLE_EQ(s.normal(10.0, 3.0), 19.3471753558267);
  EXPECT_DOUBLE_EQ(s.lognormal(10.0, 3.0), 15.621493014982907);
  EXPECT_DOUBLE_EQ(s.pert(1.0, 2.0, 5.0), 2.0177104465133811);
}

double phi(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi); }
double Phi(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }
// Upper tail 1 - Phi(z), without cancellation for large z.
double upper_tail(double z) { return 0.5 * std::erfc(z / std::numbers::sqrt2); }

struct Moments {
  double mean;
  double variance;
};

Tally sample(const std::function<double(RandomStream&)>& draw, int n, const char* name) {
  RandomStream s = make_stream(5, 0, name);
  Tally t;
  for (int i = 0; i < n; ++i) t.add(draw(s));
  return t;
}

void expect_moments(const char* name, const std::function<double(RandomStream&)>& draw, Moments m) {
  const int n = 200000;
  const Tally t = sample(draw, n, name);
  const double se = std::sqrt(m.variance / n);
  EXPECT_NEAR(t.mean(), m.mean, 4.0 * se) << name << " mean";
  EXPECT_NEAR(t.variance(), m.variance, 0.03 * m.variance) << name << " variance";
}

TEST(Random, DistributionMomentsMatchClosedForms) {
  expect_moments("uniform", [](RandomStream& s) { return s.uniform(2.0, 5.0); }, {3.5, 9.0 / 12.0});
  expect_moments("exponential", [](RandomStream& s) { return s.exponential(4.0); }, {4.0, 16.0});
  // Triangular: mean (a+b+c)/3, variance (a^2+b^2+c^2-ab-ac-bc)/18.
  expect_moments("triangular", [](RandomStream& s) { return s.triangular(1.0, 2.0, 6.0); },
                 {3.0, (1.0 + 4.0 + 36.0 - 2.0 - 6.0 - 12.0) / 18.0});
  expect_moments("gaussian", [](RandomStream& s) { return s.gaussian(-1.0, 2.0); }, {-1.0, 4.0});
  expect_moments("lognormal", [](RandomStream& s) { return s.lognormal(10.0, 4.0); }, {10.0, 16.0});
  expect_moments("gamma-small", [](RandomStream& s) { return s.gamma(0.5); }, {0.5, 0.5});
  expect_moments("gamma", [](RandomStream& s) { return s.gamma(3.7); }, {3.7, 3.7});
  // PERT(1, 2, 7): alpha = 1 + 4/6, beta = 1 + 20/6, alpha + beta = 6.
  const double a = 1.0 + 4.0 / 6.0;
  const double b = 1.0 + 20.0 / 6.0;
  expect_moments("pert", [](RandomStream& s) { return s.pert(1.0, 2.0, 7.0); },
                 {(1.0 + 8.0 + 7.0) / 6.0, a * b / (36.0 * 7.0) * 36.0});
}

// Mean and variance of N(mean, sd) conditioned on >= 0.
Moments truncated_normal_moments(double mean, double sd) {
  const double alpha = -mean / sd;
  const double lambda = phi(alpha) / upper_tail(alpha);
  return {mean + sd * lambda, sd * sd * (1.0 + alpha * lambda - lambda * lambda)};
}

TEST(Random, TruncatedNormalMomentsMatchClosedFormsInBothRegimes) {
  // Resampling regime (mean > 0) and tail regime (mean < 0, Robert's sampler).
  for (const auto& [mean, sd] :
       {std::pair{10.0, 5.0}, std::pair{1.0, 2.0}, std::pair{-2.0, 1.0}, std::pair{-30.0, 3.0}}) {
    expect_moments(
        "normal", [mean, sd](RandomStream& s) { return s.normal(mean, sd); },
        truncated_normal_moments(mean, sd));
  }
}

TEST(Random, TruncatedNormalIsNeverNegative) {
  RandomStream s = make_stream(9, 0, "neg");
  for (int i = 0; i < 100000; ++i) ASSERT_GE(s.normal(-1.0, 3.0), 0.0);
}

// Kolmogorov-Smirnov distance between n draws and a CDF.
double ks_distance(const std::function<double(RandomStream&)>& draw,
                   const std::function<double(double)>& cdf, int n, const char* name) {
  RandomStream s = make_stream(11, 0, name);
  std::vector<double> x(static_cast<std::size_t>(n));
  for (double& v : x) v = draw(s);
  std::sort(x.begin(), x.end());
  double d = 0.0;
  for (int i = 0; i < n; ++i) {
    const double f = cdf(x[static_cast<std::size_t>(i)]);
    d = std::max({d, f - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - f});
  }
  return d;
}

TEST(Random, DistributionsPassKolmogorovSmirnovAgainstTheirCdf) {
  const int n = 20000;
  const double critical = 1.63 / std::sqrt(n);  // 1% level
  EXPECT_LT(ks_distance([](RandomStream& s) { return s.exponential(3.0); },
                        [](double x) { return 1.0 - std::exp(-x / 3.0); }, n, "ks-exp"),
            critical);
  EXPECT_LT(ks_distance([](RandomStream& s) { return s.triangular(0.0, 1.0, 4.0); },
                        [](double x) {
                          return x <= 1.0 ? x * x / 4.0 : 1.0 - (4.0 - x) * (4.0 - x) / 12.0;
                        },
                        n, "ks-tri"),
            critical);
  const double sigma = std::sqrt(std::log(1.0 + 0.25));
  const double mu = std::log(8.0) - 0.5 * sigma * sigma;
  EXPECT_LT(ks_distance([](RandomStream& s) { return s.lognormal(8.0, 4.0); },
                        [=](double x) { return Phi((std::log(x) - mu) / sigma); }, n, "ks-logn"),
            critical);
  EXPECT_LT(ks_distance([](RandomStream& s) { return s.normal(-1.0, 2.0); },
                        [](double x) {
                          const double p0 = Phi(0.5);
                          return (Phi((x + 1.0) / 2.0) - p0) / (1.0 - p0);
                        },
                        n, "ks-tnorm"),
            critical);
}

TEST(Random, DegenerateParametersReturnTheSinglePossibleValue) {
  RandomStream s = make_stream(1, 1, "degenerate");
  EXPECT_EQ(s.uniform(3.0, 3.0), 3.0);
  EXPECT_EQ(s.triangular(2.0, 2.0, 2.0), 2.0);
  EXPECT_EQ(s.pert(4.0, 4.0, 4.0), 4.0);
  EXPECT_EQ(s.normal(5.0, 0.0), 5.0);
  EXPECT_EQ(s.normal(-5.0, 0.0), 0.0);
  EXPECT_EQ(s.lognormal(6.0, 0.0), 6.0);
  EXPECT_EQ(s.exponential(0.0), 0.0);
}

TEST(Random, Uniform01StaysInTheHalfOpenInterval) {
  RandomStream s = make_stream(3, 0, "u01");
  for (int i = 0; i < 100000; ++i) {
    const double u = s.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

}  // namespace
}  // namespace sitesim::engine
