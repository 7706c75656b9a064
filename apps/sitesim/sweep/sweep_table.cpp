#include "sweep_table.h"

#include "csv_table.h"
#include "number_format.h"
#include "sweep_reading.h"

#include "sitesim/activities/metric_catalogue.h"
#include "sitesim/activities/metric_intervals.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>

namespace sitesim::cli {
namespace {

// The catalogue's sweep order of groups (metric_catalogue.h); a name it does
// not know sorts last.
int group_rank(const std::string& metric) {
  const activities::MetricRef ref = activities::find_metric(metric);
  return ref.group ? ref.group->sweep_rank : std::numeric_limits<int>::max();
}

std::string fixed(double v, int precision) { return format_fixed(v, precision); }

}  // namespace

SweepTable aggregate(const std::vector<std::string>& keys, const std::vector<RunRecord>& records) {
  SweepTable t;
  t.keys = keys;
  std::set<std::string> names;
  std::vector<std::map<std::string, std::vector<double>>> values;
  for (const RunRecord& r : records) {
    if (r.variant >= t.rows.size()) {
      t.rows.resize(r.variant + 1);
      values.resize(r.variant + 1);
    }
    t.rows[r.variant].values = r.values;
    ++t.rows[r.variant].replications;
    for (const auto& [k, v] : r.metrics) {
      values[r.variant][k].push_back(v);
      names.insert(k);
    }
  }
  for (std::size_t v = 0; v < t.rows.size(); ++v)
    for (const auto& [k, xs] : values[v]) {
      // Over the replications where the figure exists (NaN: absent); none: no entry, empty cells.
      const activities::Stat s = activities::summarise_metric(k, xs);
      if (s.n == 0) continue;
      // Finite figures can still overflow in a sum; no interval may read inf.
      if (!std::isfinite(s.mean) || !std::isfinite(s.lo) || !std::isfinite(s.hi))
        throw std::runtime_error("metric '" + k + "' of variant " + std::to_string(v) +
                                 " overflows: its mean or 95% interval is not a finite number");
      t.rows[v].stats[k] = s;
    }
  t.metrics.assign(names.begin(), names.end());
  std::stable_sort(
      t.metrics.begin(), t.metrics.end(),
      [](const std::string& a, const std::string& b) { return group_rank(a) < group_rank(b); });
  return t;
}

std::string sweep_csv(const SweepTable& t) {
  std::vector<std::string> columns = t.keys;
  for (const auto& m : t.metrics) {
    columns.push_back(m);
    columns.push_back(m + "_ci95_lo");
    columns.push_back(m + "_ci95_hi");
  }
  const CsvTable table(std::move(columns));
  std::string out = table.header();
  for (const VariantRow& row : t.rows) {
    auto line = table.row(out);
    for (std::size_t k = 0; k < t.keys.size(); ++k)
      line.text(t.keys[k], k < row.values.size() ? row.values[k] : "");
    for (const auto& m : t.metrics) {
      const auto it = row.stats.find(m);
      if (it == row.stats.end()) {
        line.raw(m, "").raw(m + "_ci95_lo", "").raw(m + "_ci95_hi", "");
        continue;
      }
      line.number(m, it->second.mean)
          .number(m + "_ci95_lo", it->second.lo)
          .number(m + "_ci95_hi", it->second.hi);
    }
    line.end();
  }
  return out;
}

std::string intervals_csv(const SweepTable& t) {
  const CsvTable table({"metric", "method", "note"});
  std::string out = table.header();
  for (const auto& m : t.metrics) {
    const activities::IntervalMethod method = activities::interval_method(m);
    table.row(out)
        .text("metric", m)
        .raw("method", activities::method_name(method))
        .text("note", activities::method_note(method))
        .end();
  }
  return out;
}

std::string sweep_console(const SweepTable& t) {
  std::ostringstream out;
  for (const auto& k : t.keys)
    out << std::left << std::setw(std::max<int>(10, static_cast<int>(k.size()) + 2)) << k;
  const std::vector<std::pair<std::string, std::string>> cols{{"makespan", "makespan s [95% CI]"},
                                                              {"conflicts.exposure", "exposure s"},
                                                              {"trips.mean_wait", "mean wait s"},
                                                              {"conflicts.naive", "naive"},
                                                              {"conflicts.residual", "residual"}};
  out << std::right;
  for (std::size_t c = 0; c < cols.size(); ++c)
    out << std::setw(c == 0 ? 32 : 13) << cols[c].second;
  out << "\n";
  bool any_cut = false;
  for (const VariantRow& row : t.rows) {
    const auto done = row.stats.find("finished_fraction");
    const bool cut = done != row.stats.end() && done->second.mean < 1.0;
    any_cut = any_cut || cut;
    for (std::size_t i = 0; i < row.values.size(); ++i)
      out << std::left << std::setw(std::max<int>(10, static_cast<int>(t.keys[i].size()) + 2))
          << row.values[i];
    out << std::right;
    for (std::size_t c = 0; c < cols.size(); ++c) {
      const auto it = row.stats.find(cols[c].first);
      std::string cell = "-";
      if (it != row.stats.end()) {
        cell = fixed(it->second.mean, c == 0 ? 1 : 2);
        if (c == 0 && row.replications > 1)
          cell += " [" + fixed(it->second.lo, 1) + ", " + fixed(it->second.hi, 1) + "]";
      }
      if (c == 0 && cut) cell += " *";
      out << std::setw(c == 0 ? 32 : 13) << cell;
    }
    out << "\n";
  }
  if (any_cut)
    out << "* run.horizon cut some replications of this variant short: its makespan is over the "
           "finished ones "
           "(\"-\": none finished; sweep.csv finished_fraction)\n";
  if (const std::string reading = sweep_reading(t); !reading.empty()) out << reading << "\n";
  return out.str();
}

}  // namespace sitesim::cli
