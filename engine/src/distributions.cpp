// Distributions of RandomStream, written out so that the same stream gives
// the same numbers with every standard library (only the engine's raw output
// and std::log / std::exp / std::sqrt are relied upon).

#include <cmath>

#include "sitesim/engine/assert.h"
#include "sitesim/engine/random.h"

namespace sitesim::engine {

namespace {
constexpr double kTwoPow53Inv = 1.0 / 9007199254740992.0;  // 2^-53
}  // namespace

double RandomStream::uniform01() noexcept {
  return static_cast<double>(engine_() >> 11) * kTwoPow53Inv;
}

double RandomStream::open01() noexcept {
  // Midpoints of the 2^53 cells: never 0, never 1, so log() is finite.
  return (static_cast<double>(engine_() >> 11) + 0.5) * kTwoPow53Inv;
}

double RandomStream::uniform(double a, double b) noexcept {
  SITESIM_ENGINE_ASSERT(a <= b, "uniform: need min <= max");
  return a + (b - a) * uniform01();
}

double RandomStream::exponential(double mean) noexcept {
  SITESIM_ENGINE_ASSERT(mean >= 0.0, "exponential: need mean >= 0");
  return -mean * std::log(open01());
}

double RandomStream::triangular(double min, double mode, double max) noexcept {
  SITESIM_ENGINE_ASSERT(min <= mode && mode <= max, "triangular: need min <= mode <= max");
  const double range = max - min;
  if (range <= 0.0) return min;
  const double u = uniform01();
  if (u * range < mode - min) return min + std::sqrt(u * range * (mode - min));
  return max - std::sqrt((1.0 - u) * range * (max - mode));
}

double RandomStream::standard_normal() noexcept {
  for (;;) {
    const double u = 2.0 * uniform01() - 1.0;
    const double v = 2.0 * uniform01() - 1.0;
    const double s = u * u + v * v;
    if (s > 0.0 && s < 1.0) return u * std::sqrt(-2.0 * std::log(s) / s);
  }
}

double RandomStream::gaussian(double mean, double sd) noexcept {
  SITESIM_ENGINE_ASSERT(sd >= 0.0, "normal: need sd >= 0");
  return mean + sd * standard_normal();
}

double RandomStream::normal_tail(double lower) noexcept {
  // Robert (1995): propose z = lower + Exp(rate alpha), accept with
  // probability exp(-(z - alpha)^2 / 2); alpha optimal for `lower`. Exact for
  // any lower bound, efficient for lower >= 0.
  const double alpha = 0.5 * (lower + std::sqrt(lower * lower + 4.0));
  for (;;) {
    const double z = lower - std::log(open01()) / alpha;
    const double d = z - alpha;
    if (uniform01() <= std::exp(-0.5 * d * d)) return z;
  }
}

double RandomStream::normal(double mean, double sd) noexcept {
  SITESIM_ENGINE_ASSERT(sd >= 0.0, "normal: need sd >= 0");
  if (sd == 0.0) return mean > 0.0 ? mean : 0.0;
  const double lower = -mean / sd;  // truncation point in standard units
  if (lower <= 0.0) {
    for (int attempt = 0; attempt < 64; ++attempt) {
      const double z = standard_normal();
      if (z >= lower) return mean + sd * z;
    }
  }
  const double value = mean + sd * normal_tail(lower);
  return value > 0.0 ? value : 0.0;  // rounding at the bound
}

double RandomStream::lognormal(double mean, double sd) noexcept {
  SITESIM_ENGINE_ASSERT(mean > 0.0 && sd >= 0.0, "lognormal: need mean > 0, sd >= 0");
  if (sd == 0.0) return mean;
  const double sigma2 = std::log(1.0 + (sd * sd) / (mean * mean));
  const double mu = std::log(mean) - 0.5 * sigma2;
  return std::exp(mu + std::sqrt(sigma2) * standard_normal());
}

double RandomStream::gamma(double shape) noexcept {
  SITESIM_ENGINE_ASSERT(shape > 0.0, "gamma: need shape > 0");
  if (shape < 1.0) {
    // Marsaglia and Tsang's boost: Gamma(k) = Gamma(k + 1) * U^(1/k).
    const double g = gamma(shape + 1.0);
    return g * std::exp(std::log(open01()) / shape);
  }
  const double d = shape - 1.0 / 3.0;
  const double c = 1.0 / std::sqrt(9.0 * d);
  for (;;) {
    double x = 0.0;
    double v = 0.0;
    do {
      x = standard_normal();
      v = 1.0 + c * x;
    } while (v <= 0.0);
    v = v * v * v;
    const double u = open01();
    const double x2 = x * x;
    if (u < 1.0 - 0.0331 * x2 * x2) return d * v;
    if (std::log(u) < 0.5 * x2 + d * (1.0 - v + std::log(v))) return d * v;
  }
}

double RandomStream::beta(double a, double b) noexcept {
  const double x = gamma(a);
  const double y = gamma(b);
  return x / (x + y);
}

double RandomStream::pert(double min, double mode, double max) noexcept {
  SITESIM_ENGINE_ASSERT(min <= mode && mode <= max, "pert: need min <= mode <= max");
  const double range = max - min;
  if (range <= 0.0) return min;
  const double a = 1.0 + 4.0 * (mode - min) / range;
  const double b = 1.0 + 4.0 * (max - mode) / range;
  return min + range * beta(a, b);
}

}  // namespace sitesim::engine
