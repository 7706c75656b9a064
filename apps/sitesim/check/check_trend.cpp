#include "check_trend.h"
#include "number_format.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace sitesim::cli {
namespace {

std::string show(double v) { return format_significant(v, 6); }

// A swept value as a number (YAML text such as "4" or "2.5"); nullopt otherwise.
std::optional<double> as_number(const std::string& text) {
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
    return std::nullopt;
  return v;
}

std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&v](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    for (std::size_t k = i; k <= j; ++k)
      r[order[k]] = 0.5 * static_cast<double>(i + j) + 1.0;  // mean rank of a tie
    i = j + 1;
  }
  return r;
}

std::string describe(const activities::SweepTrend& t) {
  std::string s = t.increasing ? "increasing" : "decreasing";
  if (t.spearman)
    s += ", rho " + std::string(t.increasing ? ">= " : "<= ") +
         show(t.increasing ? *t.spearman : -*t.spearman);
  else
    s += " each step";
  if (t.over_lo) s += " on [" + show(*t.over_lo) + ", " + show(*t.over_hi) + "]";
  return s;
}

struct Series {
  std::vector<double> x, y;
  std::vector<std::string> labels;
};

// The trend's points in order of the swept value; `why` set when there are none to judge.
Series series_of(const activities::SweepTrend& t, const SweepTable& table, std::string& why) {
  Series s;
  if (table.keys.size() != 1) {
    why = "a sweep expectation needs exactly one swept key";
    return s;
  }
  std::vector<std::pair<double, std::size_t>> points;
  for (std::size_t v = 0; v < table.rows.size(); ++v) {
    const auto x = as_number(table.rows[v].values[0]);
    if (!x) {
      why = "the swept value '" + table.rows[v].values[0] + "' of " + table.keys[0] +
            " is not a number";
      return s;
    }
    if ((t.over_lo && *x < *t.over_lo) || (t.over_hi && *x > *t.over_hi)) continue;
    if (!table.rows[v].stats.count(t.metric)) {
      why = "metric '" + t.metric + "' does not exist in variant " + table.keys[0] + " = " +
            table.rows[v].values[0] + " (sweep.csv has no value for it there)";
      return s;
    }
    points.emplace_back(*x, v);
  }
  std::sort(points.begin(), points.end());
  for (const auto& [x, v] : points) {
    s.x.push_back(x);
    s.y.push_back(table.rows[v].stats.at(t.metric).mean);
    s.labels.push_back(table.rows[v].values[0]);
  }
  if (s.x.size() < 2)
    why = "fewer than two variants of " + table.keys[0] + " lie in the trend's range";
  return s;
}

}  // namespace

double spearman(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2) return 0.0;
  const std::vector<double> rx = ranks(x), ry = ranks(y);
  const double n = static_cast<double>(x.size()), mean = (n + 1.0) / 2.0;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < rx.size(); ++i) {
    sxy += (rx[i] - mean) * (ry[i] - mean);
    sxx += (rx[i] - mean) * (rx[i] - mean);
    syy += (ry[i] - mean) * (ry[i] - mean);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0.0;
}

CheckOutcome evaluate_trend(const activities::SweepTrend& t, const SweepTable& table) {
  // "sweep makespan steps [1, 5]" / "... rho": trends on one metric stay apart in the table and JUnit.
  std::string name = "sweep " + t.metric + (t.spearman ? " rho" : " steps");
  if (t.over_lo) name += " [" + show(*t.over_lo) + ", " + show(*t.over_hi) + "]";
  CheckOutcome out{name, describe(t), std::nullopt, false, ""};
  std::string why;
  const Series s = series_of(t, table, why);
  if (!why.empty()) {
    out.message = "sweep " + t.metric + ": " + why;
    return out;
  }
  const double rho = spearman(s.x, s.y);
  out.got = rho;
  if (t.spearman) {
    out.pass = t.increasing ? rho >= *t.spearman : -rho >= *t.spearman;
    if (!out.pass)
      out.message = "sweep " + t.metric + ": expected " + out.expected + " over " + table.keys[0] +
                    ", got Spearman rho " + show(rho);
    return out;
  }
  for (std::size_t i = 0; i + 1 < s.y.size(); ++i) {
    const bool ok = t.increasing ? s.y[i + 1] > s.y[i] : s.y[i + 1] < s.y[i];
    if (ok) continue;
    out.message = "sweep " + t.metric + ": expected " + out.expected + " over " + table.keys[0] +
                  ", but from " + s.labels[i] + " to " + s.labels[i + 1] + " its mean goes from " +
                  show(s.y[i]) + " to " + show(s.y[i + 1]);
    return out;
  }
  out.pass = true;
  return out;
}

}  // namespace sitesim::cli
