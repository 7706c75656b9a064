#include "sweep_reading.h"
#include "number_format.h"

#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

namespace sitesim::cli {
namespace {

std::string fixed(double v, int decimals) { return format_fixed(v, decimals); }

std::optional<double> mean_of(const VariantRow& row, const std::string& metric) {
  const auto it = row.stats.find(metric);
  if (it == row.stats.end()) return std::nullopt;
  return it->second.mean;
}

// The fleet's id for fleets.ID.count ("trucks"), "" for any other key.
std::string fleet_of(const std::string& key) {
  const std::string prefix = "fleets.", suffix = ".count";
  if (key.size() > prefix.size() + suffix.size() && key.rfind(prefix, 0) == 0 &&
      key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0)
    return key.substr(prefix.size(), key.size() - prefix.size() - suffix.size());
  return "";
}

// "5 trucks" or "KEY = 5".
std::string value_words(const std::string& key, const std::string& v) {
  const std::string fleet = fleet_of(key);
  return fleet.empty() ? key + " = " + v : v + " " + fleet;
}

// "rises 5.1-fold (7.4 s to 37.7 s)", "falls by 40% (...)", "stays at 0".
std::string change(double from, double to, const std::string& unit, int decimals) {
  const std::string span =
      "(" + fixed(from, decimals) + unit + " to " + fixed(to, decimals) + unit + ")";
  if (std::abs(to - from) <= 1e-9 * std::max(1.0, std::abs(from)))
    return "stays at " + fixed(from, decimals) + unit;
  if (to > from)
    return from > 0.0 && to / from >= 1.5 ? "rises " + fixed(to / from, 1) + "-fold " + span
                                          : "rises " + span;
  return "falls by " + fixed(100.0 * (1.0 - to / from), 0) + "% " + span;
}

// The first variant after which no later step shortens the job by 10% or more.
std::string diminishing(const SweepTable& t, const std::vector<const VariantRow*>& rows) {
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    bool small = true;
    for (std::size_t j = i; j + 1 < rows.size(); ++j)
      small = small && *mean_of(*rows[j + 1], "makespan") > 0.9 * *mean_of(*rows[j], "makespan");
    if (small && i > 0)
      return "; beyond " + value_words(t.keys[0], rows[i]->values[0]) +
             " each further step shortens the job by less than 10%";
  }
  return "";
}

}  // namespace

std::string sweep_reading(const SweepTable& t) {
  if (t.keys.size() != 1) return "";
  std::vector<const VariantRow*> rows;
  for (const VariantRow& r : t.rows)
    if (mean_of(r, "makespan")) rows.push_back(&r);
  if (rows.size() < 2) return "";
  const VariantRow& a = *rows.front();
  const VariantRow& b = *rows.back();
  const double ma = *mean_of(a, "makespan"), mb = *mean_of(b, "makespan");
  const std::string& key = t.keys[0];
  std::string s = "From " + (fleet_of(key).empty() ? key + " = " + a.values[0] : a.values[0]) +
                  " to " + value_words(key, b.values[0]) + " the job is ";
  s += mb <= ma ? fixed(100.0 * (1.0 - mb / ma), 0) + "% shorter"
                : fixed(100.0 * (mb / ma - 1.0), 0) + "% longer";
  s += " (" + fixed(ma / 3600.0, 2) + " h to " + fixed(mb / 3600.0, 2) + " h)";
  const struct {
    const char* metric;
    const char* words;
    const char* unit;
    int decimals;
  } safety[] = {{"conflicts.exposure", "exposure in conflict", " s", 1},
                {"conflicts.naive", "the count of naive conflicts", "", 1},
                {"trips.mean_wait", "the mean wait per trip", " s", 2}};
  std::string parts;
  for (const auto& m : safety) {
    const auto fa = mean_of(a, m.metric), fb = mean_of(b, m.metric);
    if (fa && fb)
      parts += (parts.empty() ? "" : ", ") + std::string(m.words) + " " +
               change(*fa, *fb, m.unit, m.decimals);
  }
  if (!parts.empty()) s += ", while " + parts;
  return s + diminishing(t, rows) + ".";
}

std::string interval_legend() {
  return "Points are means over the replications; bars are 95% intervals: exact Poisson for counts "
         "of conflicts, "
         "Student-t clipped at 0 for times and exposure (intervals.csv names the method of every "
         "figure).";
}

}  // namespace sitesim::cli
