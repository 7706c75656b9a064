#pragma once
// The arrival sequence of the side-by-side M/M/1 (docs/performance.md, "The
// engine beside its peers"): rho = 0.75 (mean interarrival 4/3 s, mean
// service 1 s), drawn before the clock starts so that every program times
// the simulation alone. SplitMix64 and u -> -mean * log(u) are written out
// here and in simpy_mm1.py, so the C++ programs and the Python one see the
// same doubles (both call the C library's log).

#include <cmath>
#include <cstdint>
#include <vector>

namespace sitesim_bench {

inline constexpr std::uint64_t kMM1Seed = 20240601;
inline constexpr double kMeanInterarrival = 4.0 / 3.0;
inline constexpr double kMeanService = 1.0;

struct MM1Stream {
  std::vector<double> interarrival;  ///< before customer i (the first from t = 0)
  std::vector<double> service;

  explicit MM1Stream(std::size_t customers, std::uint64_t seed = kMM1Seed) {
    interarrival.reserve(customers);
    service.reserve(customers);
    std::uint64_t state = seed;
    auto next = [&state] {
      std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      return z ^ (z >> 31);
    };
    // u in (0, 1): the 53 high bits, offset by half a step.
    auto exponential = [&next](double mean) {
      const double u = (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53;
      return -mean * std::log(u);
    };
    for (std::size_t i = 0; i < customers; ++i) {
      interarrival.push_back(exponential(kMeanInterarrival));
      service.push_back(exponential(kMeanService));
    }
  }
};

}  // namespace sitesim_bench
