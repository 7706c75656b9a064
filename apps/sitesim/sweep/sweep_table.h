#pragma once
// The sweep's results per variant, computed from the per-run records only,
// so that a single-machine sweep and a merge of shards write the same bytes.

#include "sweep_record.h"

#include "sitesim/activities/results.h"

#include <map>
#include <string>
#include <vector>

namespace sitesim::cli {

/// One variant: its swept values and each metric summarised over its replications.
struct VariantRow {
  std::vector<std::string> values;  ///< in axis order
  std::map<std::string, activities::Stat>
      stats;  ///< mean, sd, 95% CI (lo = hi = mean with one replication)
  std::size_t replications = 0;
};

/// All variants of a sweep, in variant order.
struct SweepTable {
  std::vector<std::string> keys;  ///< the swept keys
  std::vector<std::string>
      metrics;  ///< column order: makespan, conflicts, trips, fleets, resources, activities
  std::vector<VariantRow> rows;
};

/// Summarises complete, validated records (every run index once, sorted by
/// index) with the same statistics as `sitesim run` (engine::summarise).
SweepTable aggregate(const std::vector<std::string>& keys, const std::vector<RunRecord>& records);

/// sweep.csv: header `KEY...,M,M_ci95_lo,M_ci95_hi,...`, one row per variant;
/// numbers in shortest round-trip form, a metric a variant lacks is an empty cell.
std::string sweep_csv(const SweepTable& table);

/// intervals.csv, sweep.csv's companion: `metric,method,note`, one row per
/// metric in sweep.csv's column order, naming how its 95% interval was computed.
std::string intervals_csv(const SweepTable& table);

/// The console table: swept values, makespan with its CI, exposure, waiting, conflicts.
std::string sweep_console(const SweepTable& table);

}  // namespace sitesim::cli
