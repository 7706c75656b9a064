#pragma once
// Shared helpers of the ports of SimPy 4's documentation examples: the trace
// line format ("%.6f actor what"), the examples' LCG, value formatting.

#include <any>
#include <cstdint>
#include <cstdio>
#include <ostream>
#include <string>

#include "sitesim/engine/event.h"
#include "sitesim/engine/simulation.h"

namespace sitesim::examples {

/// Writes `<now %.6f> <actor> <what>` lines.
struct Log {
  engine::Simulation& sim;
  std::ostream& out;
  void operator()(const std::string& actor, const std::string& what) const {
    out << fixed(sim.now()) << ' ' << actor << ' ' << what << '\n';
  }
  static std::string fixed(double x) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6f", x);
    return buf;
  }
};

/// x = (1103515245 x + 12345) mod 2^31; yields x >> 16 (the examples' LCG).
struct Lcg {
  std::uint64_t x;
  std::uint64_t next() {
    x = (1103515245u * x + 12345u) % (std::uint64_t{1} << 31);
    return x >> 16;
  }
};

/// Python's str() of the values the examples use (int, string).
inline std::string str(const std::any& v) {
  if (const int* i = std::any_cast<int>(&v)) return std::to_string(*i);
  if (const std::string* s = std::any_cast<std::string>(&v)) return *s;
  if (!v.has_value()) return "None";
  return "?";
}

/// A condition's values joined by commas (SimPy's `value.values()`).
inline std::string show(const std::any& condition_value) {
  std::string out;
  for (const std::any& v : std::any_cast<const engine::ConditionValue&>(condition_value).values()) {
    if (!out.empty()) out += ',';
    out += str(v);
  }
  return out;
}

/// The six ports; each writes its trace to `out`.
void bank_renege(std::ostream& out);
void machine_shop(std::ostream& out);
void carwash(std::ostream& out);
void gas_station(std::ostream& out);
void process_communication(std::ostream& out);
void conditions(std::ostream& out);

}  // namespace sitesim::examples
