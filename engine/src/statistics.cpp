#include "sitesim/engine/statistics.h"

#include <cmath>

namespace sitesim::engine {

double Tally::variance() const noexcept { return n_ < 2 ? 0.0 : m2_ / static_cast<double>(n_ - 1); }

double Tally::sd() const noexcept { return std::sqrt(variance()); }

double Tally::ci95_halfwidth() const noexcept {
  if (n_ < 2) return std::numeric_limits<double>::infinity();
  return student_t_975(n_ - 1) * sd() / std::sqrt(static_cast<double>(n_));
}

double TimeWeighted::mean(double t) const noexcept {
  const double span = t - start_;
  return span > 0.0 ? integral(t) / span : value_;
}

void TimeWeighted::reset(double t) noexcept {
  start_ = t;
  last_ = t;
  area_ = 0.0;
}

Summary summarise(std::span<const double> values) noexcept {
  Tally tally;
  for (double v : values) tally.add(v);
  return Summary{tally.count(), tally.mean(), tally.sd(), tally.ci95_halfwidth()};
}

}  // namespace sitesim::engine
