#pragma once
// Output statistics: counters, tallies of observations, time-weighted
// averages of piecewise-constant values, and per-replication summaries.

#include <cstdint>
#include <limits>
#include <span>

namespace sitesim::engine {

/// A monotone event counter.
class Counter {
 public:
  /// Adds n (default 1).
  void add(std::uint64_t n = 1) noexcept { value_ += n; }
  /// The count so far.
  std::uint64_t value() const noexcept { return value_; }
  /// Sets the count to 0.
  void reset() noexcept { value_ = 0; }

 private:
  std::uint64_t value_ = 0;
};

/// Two-sided 0.975 quantile of Student's t with `df` >= 1 degrees of freedom
/// (exact table to df = 30, then interpolated in 1/df; 1.959964 as df -> inf).
double student_t_975(std::uint64_t df) noexcept;

/// Running statistics of observations x_1..x_n (Welford's update, so the
/// variance does not cancel catastrophically for large means).
class Tally {
 public:
  /// Records one observation.
  void add(double x) noexcept {  // inline: a resource grant adds one
    ++n_;
    const double delta = x - mean_;
    mean_ += delta / static_cast<double>(n_);
    m2_ += delta * (x - mean_);
    if (x < min_) min_ = x;
    if (x > max_) max_ = x;
  }
  /// Number of observations.
  std::uint64_t count() const noexcept { return n_; }
  /// Sample mean; 0 when empty.
  double mean() const noexcept { return mean_; }
  /// Unbiased sample variance (n - 1 denominator); 0 when n < 2.
  double variance() const noexcept;
  /// Sample standard deviation.
  double sd() const noexcept;
  /// Half-width of the 95% confidence interval of the mean,
  /// t_{0.975, n-1} * sd / sqrt(n); +inf when n < 2.
  double ci95_halfwidth() const noexcept;
  /// Smallest observation; +inf when empty.
  double min() const noexcept { return min_; }
  /// Largest observation; -inf when empty.
  double max() const noexcept { return max_; }
  /// Forgets all observations.
  void reset() noexcept { *this = Tally{}; }

 private:
  std::uint64_t n_ = 0;
  double mean_ = 0.0;
  double m2_ = 0.0;
  double min_ = std::numeric_limits<double>::infinity();
  double max_ = -std::numeric_limits<double>::infinity();
};

/// Time-average of a piecewise-constant value v(t) (queue length, busy units,
/// stock level) from a start time t0: (1 / (t - t0)) * integral of v.
class TimeWeighted {
 public:
  /// Starts at time t0 (seconds) with value v0.
  explicit TimeWeighted(double t0 = 0.0, double v0 = 0.0) noexcept
      : start_(t0), last_(t0), value_(v0) {}
  /// The value changes to v at time t >= the previous update's time.
  void update(double t, double v) noexcept {
    area_ += value_ * (t - last_);
    last_ = t;
    value_ = v;
  }
  /// Current value.
  double value() const noexcept { return value_; }
  /// Integral of v from t0 to t (t >= last update time).
  double integral(double t) const noexcept { return area_ + value_ * (t - last_); }
  /// Time-average over [t0, t]; the current value when t == t0.
  double mean(double t) const noexcept;
  /// Restarts the averaging window at time t, keeping the current value
  /// (discards a warm-up period).
  void reset(double t) noexcept;

 private:
  double start_;
  double last_;
  double value_;
  double area_ = 0.0;
};

/// Mean, sd and 95% CI of per-replication values (one value per replication,
/// treated as i.i.d.).
struct Summary {
  std::uint64_t n = 0;          ///< number of values
  double mean = 0.0;            ///< sample mean
  double sd = 0.0;              ///< sample sd (n - 1 denominator)
  double ci95_halfwidth = 0.0;  ///< Student-t half-width; +inf when n < 2
  /// Lower end of the 95% CI.
  double lower() const noexcept { return mean - ci95_halfwidth; }
  /// Upper end of the 95% CI.
  double upper() const noexcept { return mean + ci95_halfwidth; }
};

/// Summarises per-replication values.
Summary summarise(std::span<const double> values) noexcept;

}  // namespace sitesim::engine
