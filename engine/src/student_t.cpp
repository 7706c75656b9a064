#include <array>

#include "sitesim/engine/statistics.h"

namespace sitesim::engine {

namespace {
// t_{0.975, df} for df = 1..30 (standard tables, 6 significant digits).
constexpr std::array<double, 30> kTable{
    12.7062, 4.30265, 3.18245, 2.77645, 2.57058, 2.44691, 2.36462, 2.30600, 2.26216, 2.22814,
    2.20099, 2.17881, 2.16037, 2.14479, 2.13145, 2.11991, 2.10982, 2.10092, 2.09302, 2.08596,
    2.07961, 2.07387, 2.06866, 2.06390, 2.05954, 2.05553, 2.05183, 2.04841, 2.04523, 2.04227};
// Anchors beyond the table: (df, t).
struct Anchor {
  double df;
  double t;
};
constexpr std::array<Anchor, 5> kAnchors{
    {{30, 2.04227}, {40, 2.02108}, {60, 2.00030}, {120, 1.97993}, {1e300, 1.95996}}};
}  // namespace

double student_t_975(std::uint64_t df) noexcept {
  if (df == 0) return std::numeric_limits<double>::infinity();
  if (df <= kTable.size()) return kTable[df - 1];
  // t is very nearly linear in 1/df between the anchors.
  const double x = 1.0 / static_cast<double>(df);
  for (std::size_t i = 1; i < kAnchors.size(); ++i) {
    const Anchor& hi = kAnchors[i - 1];
    const Anchor& lo = kAnchors[i];
    if (static_cast<double>(df) <= lo.df) {
      const double x_hi = 1.0 / hi.df;
      const double x_lo = 1.0 / lo.df;
      return lo.t + (hi.t - lo.t) * (x - x_lo) / (x_hi - x_lo);
    }
  }
  return kAnchors.back().t;
}

}  // namespace sitesim::engine
