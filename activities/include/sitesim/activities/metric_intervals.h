#pragma once
// 95% intervals of the run's figures that respect what each figure can be:
// a count of events never below 0, a fraction inside [0, 1], a time never
// below 0 (docs/cli.md "Intervals").

#include "sitesim/activities/results.h"

#include <cstdint>
#include <string>
#include <vector>

namespace sitesim::activities {

/// How a metric's 95% interval is computed.
enum class IntervalMethod {
  poisson,  ///< event count: exact Poisson (Garwood), widened to the clipped t-interval when wider
  wilson,   ///< share of replications (0 or 1 each): Wilson score interval
  t_unit,   ///< fraction in [0, 1]: Student-t, clipped to [0, 1]
  t_positive  ///< non-negative figure (times, other counts): Student-t, clipped at 0
};

/// The method for a dotted metric name (`conflicts.naive`, `finished_fraction`, ...).
IntervalMethod interval_method(const std::string& metric);

/// Short name written to intervals.csv: poisson-exact, wilson, t-clipped-0-1, t-clipped-0.
std::string method_name(IntervalMethod m);

/// One line saying how the method works (intervals.csv, the sweep chart).
std::string method_note(IntervalMethod m);

/// Exact (Garwood) 95% interval of a Poisson mean from `total` events seen
/// over `n` replications: [chi2(0.025; 2S) / 2n, chi2(0.975; 2S + 2) / 2n].
std::pair<double, double> poisson_mean_interval(double total, std::uint64_t n);

/// Wilson score 95% interval of a proportion: `successes` of `n`.
std::pair<double, double> wilson_interval(double successes, std::uint64_t n);

/// summarise_present with the metric's interval method: mean and sd as
/// before; with two or more values the interval of the method (with one,
/// lo = hi = mean: one replication shows no spread).
Stat summarise_metric(const std::string& metric, const std::vector<double>& values);

}  // namespace sitesim::activities
