#pragma once
// Portable random streams. Every stream is derived from (seed, replication,
// name) by a fixed hash, so adding a stream never shifts another's numbers,
// and every distribution is implemented here from std::mt19937_64's raw
// output (which the C++ standard specifies bit for bit) with std::log,
// std::exp and std::sqrt only: std:: distributions differ between standard
// libraries.

#include <cstdint>
#include <random>
#include <string_view>

namespace sitesim::engine {

/// FNV-1a 64-bit hash of `text` (offset basis 14695981039346656037, prime 1099511628211).
std::uint64_t fnv1a64(std::string_view text) noexcept;
/// SplitMix64 finaliser of x + golden gamma (Steele, Lea, Flood 2014): a
/// bijective 64-bit mixer.
std::uint64_t splitmix64(std::uint64_t x) noexcept;
/// The stream key mix(mix(mix(seed) ^ replication) ^ fnv1a64(name)).
std::uint64_t stream_key(std::uint64_t seed, std::uint64_t replication,
                         std::string_view name) noexcept;

/// A random stream: std::mt19937_64 seeded through std::seed_seq with eight
/// 32-bit words drawn from SplitMix64 of the stream key. Parameters are
/// checked with SITESIM_ENGINE_ASSERT (the loader validates user input).
class RandomStream {
 public:
  /// A stream from a 64-bit key (see stream_key()).
  explicit RandomStream(std::uint64_t key);

  /// The next raw 64-bit output of the generator.
  std::uint64_t next_u64() noexcept { return engine_(); }
  /// Uniform on [0, 1) with 53 random bits.
  double uniform01() noexcept;
  /// Uniform on [a, b), a <= b (returns a when a == b).
  double uniform(double a, double b) noexcept;
  /// Exponential with the given mean >= 0 (inverse CDF on an open-interval uniform).
  double exponential(double mean) noexcept;
  /// Triangular on [min, max] with mode in between (inverse CDF).
  double triangular(double min, double mode, double max) noexcept;
  /// Standard normal (Marsaglia's polar method; the second variate of each
  /// pair is discarded so every draw consumes the stream independently).
  double standard_normal() noexcept;
  /// Normal(mean, sd >= 0), not truncated.
  double gaussian(double mean, double sd) noexcept;
  /// Normal(mean, sd >= 0) conditioned on the value being >= 0 (a duration).
  /// Method: when P(X >= 0) >= 1/2 (mean >= 0), resample up to 64 times
  /// (failure probability <= 2^-64) and then fall back; otherwise, and as the
  /// fallback, Robert's (1995) exact exponential-rejection sampler for the
  /// tail z >= -mean/sd. Both are exact; sd == 0 gives max(mean, 0).
  double normal(double mean, double sd) noexcept;
  /// Lognormal with the given mean > 0 and sd >= 0 of the variable itself:
  /// sigma^2 = ln(1 + sd^2 / mean^2), mu = ln(mean) - sigma^2 / 2.
  double lognormal(double mean, double sd) noexcept;
  /// Gamma(shape > 0, scale 1) by Marsaglia and Tsang (2000); shape < 1 via
  /// Gamma(shape + 1) * U^(1/shape).
  double gamma(double shape) noexcept;
  /// Beta(a > 0, b > 0) as G_a / (G_a + G_b).
  double beta(double a, double b) noexcept;
  /// Beta-PERT on [min, max] with the given mode (lambda = 4):
  /// min + (max - min) * Beta(1 + 4 (mode - min)/(max - min), 1 + 4 (max - mode)/(max - min)).
  double pert(double min, double mode, double max) noexcept;

 private:
  double open01() noexcept;  // uniform on (0, 1)
  double normal_tail(double lower) noexcept;

  std::mt19937_64 engine_;
};

/// The stream named `name` of replication `replication` under `seed`.
RandomStream make_stream(std::uint64_t seed, std::uint64_t replication, std::string_view name);

}  // namespace sitesim::engine
