#pragma once
// What a sweep runs: the swept keys and their values, the variants (every
// combination), and the stable run index -> (variant, replication) mapping
// that shards and `merge` rely on (docs/sweeps.md).

#include "sitesim/activities/loader.h"

#include <cstddef>
#include <string>
#include <vector>

namespace sitesim::cli {

/// One `--set KEY=VALUES` of a sweep: VALUES is `a,b,c` or `lo..hi` (integers, lo <= hi).
struct SweepAxis {
  std::string spec;                 ///< the text as given, `fleets.trucks.count=1..4`
  std::string key;                  ///< dotted key path into the scenario
  std::vector<std::string> values;  ///< YAML text of each value, >= 1, in the given order
};

/// Parses `KEY=VALUES`; throws UsageError naming the spec on an empty key,
/// an empty value, an empty range (`5..3`) or a non-integer range bound.
SweepAxis parse_axis(const std::string& spec);

/// The swept axes and the replications of every variant. Variant v is the
/// combination whose last axis varies fastest (an odometer); run i is
/// replication i % R of variant i / R, so indices never depend on sharding.
struct SweepPlan {
  std::vector<SweepAxis> axes;  ///< keys unique
  int replications = 1;         ///< R >= 1
  /// Number of variants: the product of the axes' value counts.
  std::size_t variants() const;
  /// Number of runs: variants() * R.
  std::size_t runs() const { return variants() * static_cast<std::size_t>(replications); }
  /// The value of every axis in variant v (< variants()).
  std::vector<std::string> values_of(std::size_t variant) const;
  /// The `--set` overrides that make variant v from the base scenario.
  std::vector<activities::Override> overrides_of(std::size_t variant) const;
  /// The axes' keys in order.
  std::vector<std::string> keys() const;
  /// The axes' specs as given (part of the sweep's fingerprint).
  std::vector<std::string> specs() const;
};

/// Builds the plan; throws UsageError when a key is swept twice or the plan
/// has more than `max_runs` runs (a typo such as 1..100000000).
SweepPlan make_plan(const std::vector<std::string>& specs, int replications,
                    std::size_t max_runs = 1000000);

/// Run i's variant and replication.
struct RunId {
  std::size_t index = 0;
  std::size_t variant = 0;
  int replication = 0;
};
/// The variant and replication of run `index` (< plan.runs()).
RunId run_id(const SweepPlan& plan, std::size_t index);

/// Slice K of N (1 <= K <= N) of a sweep: the runs with index % N == K - 1,
/// round robin so that every shard gets a mix of cheap and costly variants.
struct Shard {
  std::size_t k = 1;
  std::size_t n = 1;
  /// Whether run `index` belongs to this shard.
  bool holds(std::size_t index) const { return index % n == k - 1; }
};
/// Parses `K/N`; throws UsageError for anything but integers with 1 <= K <= N.
Shard parse_shard(const std::string& text);

}  // namespace sitesim::cli
