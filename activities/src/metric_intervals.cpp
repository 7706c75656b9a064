#include "sitesim/activities/metric_intervals.h"
#include "sitesim/activities/metric_catalogue.h"

#include <boost/math/distributions/chi_squared.hpp>

#include <algorithm>
#include <cmath>

namespace sitesim::activities {
namespace {

constexpr double kZ975 = 1.959963984540054;  // standard normal 97.5% quantile

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

double chi2_quantile(double p, double dof) {
  return boost::math::quantile(boost::math::chi_squared_distribution<double>(dof), p);
}

}  // namespace

IntervalMethod interval_method(const std::string& metric) {
  // The catalogue says how each figure aggregates; a name it does not know
  // (a figure of an older sweep record) is read by its form.
  if (const MetricRef ref = find_metric(metric); ref.figure) return ref.figure->interval;
  if (ends_with(metric, ".utilization")) return IntervalMethod::t_unit;
  return IntervalMethod::t_positive;
}

std::string method_name(IntervalMethod m) {
  switch (m) {
    case IntervalMethod::poisson:
      return "poisson-exact";
    case IntervalMethod::wilson:
      return "wilson";
    case IntervalMethod::t_unit:
      return "t-clipped-0-1";
    case IntervalMethod::t_positive:
      return "t-clipped-0";
  }
  return "t-clipped-0";
}

std::string method_note(IntervalMethod m) {
  switch (m) {
    case IntervalMethod::poisson:
      return "count of events: exact Poisson (Garwood) interval of the mean count, widened to the "
             "Student-t "
             "interval (clipped at 0) when the replications vary more than a Poisson count";
    case IntervalMethod::wilson:
      return "share of replications: Wilson score interval";
    case IntervalMethod::t_unit:
      return "fraction: Student-t interval of the mean, clipped to [0, 1]";
    case IntervalMethod::t_positive:
      return "non-negative figure: Student-t interval of the mean, clipped at 0";
  }
  return "";
}

std::pair<double, double> poisson_mean_interval(double total, std::uint64_t n) {
  const double s = std::max(0.0, std::round(total)), twice_n = 2.0 * static_cast<double>(n);
  const double lo = s > 0.0 ? chi2_quantile(0.025, 2.0 * s) / twice_n : 0.0;
  return {lo, chi2_quantile(0.975, 2.0 * s + 2.0) / twice_n};
}

std::pair<double, double> wilson_interval(double successes, std::uint64_t n) {
  const double nn = static_cast<double>(n), p = std::clamp(successes / nn, 0.0, 1.0),
               z2 = kZ975 * kZ975;
  const double centre = (p + z2 / (2.0 * nn)) / (1.0 + z2 / nn);
  const double half =
      kZ975 / (1.0 + z2 / nn) * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn));
  // At p = 0 (or 1) the bound is 0 (or 1) exactly; rounding must not lift it past p.
  return {p == 0.0 ? 0.0 : std::clamp(centre - half, 0.0, p),
          p == 1.0 ? 1.0 : std::clamp(centre + half, p, 1.0)};
}

Stat summarise_metric(const std::string& metric, const std::vector<double>& values) {
  Stat s = summarise_present(values);
  if (s.n < 2) return s;
  const IntervalMethod m = interval_method(metric);
  const double n = static_cast<double>(s.n);
  const std::pair<double, double> t{std::max(0.0, s.lo),
                                    m == IntervalMethod::t_unit ? std::min(1.0, s.hi) : s.hi};
  std::pair<double, double> r = t;
  if (m == IntervalMethod::poisson) {
    const auto p = poisson_mean_interval(s.mean * n, s.n);
    r = {std::min(p.first, t.first), std::max(p.second, t.second)};
  } else if (m == IntervalMethod::wilson) {
    r = wilson_interval(s.mean * n, s.n);
  }
  s.lo = r.first;
  s.hi = r.second;
  return s;
}

}  // namespace sitesim::activities
