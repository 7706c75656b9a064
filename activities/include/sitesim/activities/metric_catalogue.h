#pragma once
// The one list of the run's summary figures: each figure's name, how it is
// read from a replication, its unit, its group and how it aggregates over
// replications. The runner's summary (RunResult::metrics), summary.json, the
// console table, the report's summary table, the sweep tables and `expect:`
// paths all read it, so a new figure is one row here (docs/cli.md,
// "summary.json").

#include "sitesim/activities/metric_intervals.h"
#include "sitesim/activities/results.h"
#include "sitesim/activities/scenario.h"

#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sitesim::activities {

/// What a group's figures are counted per: the run, or each entity of a list.
enum class MetricScope { run, activity, fleet, equipment, resource, worker };

/// The trip and conflict figures of one worker (or of all trips together)
/// in one replication; unreachable trips count in `trips` and `unreachable` only.
struct TripTally {
  int trips = 0, unreachable = 0, unavoidable = 0, planned = 0, past_horizon = 0;
  int naive_conflicts = 0, residual_conflicts = 0;
  double total_wait = 0.0, exposure = 0.0;
  double min_separation = 0.0;  ///< NaN: no conflict in the executed plans
  /// A worker's stationary work (stations.csv): its count and the share of
  /// `exposure` it holds; its conflicts are in `residual_conflicts`.
  int stations = 0;
  double station_exposure = 0.0;
};

/// What an extractor reads: one replication and, in an entity group, the
/// entity's record (the others are null).
struct MetricInput {
  const ReplicationResult& rep;
  const TripTally& all_trips;
  const ActivityRecord* activity = nullptr;
  const FleetRecord* fleet = nullptr;
  const EquipmentRecord* equipment = nullptr;
  const ResourceRecord* resource = nullptr;
  const TripTally* worker = nullptr;
};

/// How a figure is written in summary.json.
enum class SummaryForm {
  mean_ci,    ///< "key": mean, and "key_ci95": [lo, hi] with more than one replication
  spread,     ///< "key": {"mean", "sd", "ci95"}
  mean_only,  ///< "key": mean, written only when the figure exists
};

/// One figure of a group.
struct MetricDef {
  std::string_view field;  ///< the name's last part; "" for a group that is one figure (`makespan`)
  std::string_view unit;   ///< "s", "count", "fraction" (of time) or "share" (of replications)
  IntervalMethod
      interval;  ///< how its replications aggregate into a 95% interval (metric_intervals.h)
  /// Its value in one replication; NaN when it does not exist there (a cut
  /// replication's makespan): summarise_present leaves those out.
  double (*value)(const MetricInput&);
  SummaryForm form = SummaryForm::mean_ci;
  /// A figure only some entities of its group have: fleets with `breakdowns`,
  /// workers with stationary work (`work_at`, their own or an activity's).
  bool conditional = false;
  int headline = 0;  ///< position in the console summary (1 first); 0: not shown there
};

/// A group of figures: the first part of their dotted names and of their
/// place in summary.json.
struct MetricGroup {
  std::string_view name;
  MetricScope scope;
  /// Place of the group's columns in sweep.csv (headline figures first:
  /// the fleet trade-off); equal ranks keep name order.
  int sweep_rank;
  std::vector<MetricDef> figures;
  /// An entity group written only when it has entities (equipment: only
  /// bodies with breakdowns have figures); the others are always written.
  bool omit_when_empty = false;
};

/// Every group, in summary.json order.
const std::vector<MetricGroup>& metric_groups();

/// The summary.json keys outside the catalogue that an `expect:` path may
/// start with (the run's own description: seed, replications, finished).
std::span<const std::string_view> summary_header_keys();

/// Every first part an `expect:` metric path may have: the groups and the header keys.
std::vector<std::string> summary_roots();

/// An entity of a scenario list that a group counts per.
struct MetricEntity {
  std::string id;
  bool has_conditional = false;  ///< it has its group's `conditional` figures
};

/// The entities of `scope` in `sc`, in scenario order (one unnamed entity for `run`).
std::vector<MetricEntity> metric_entities(const Scenario& sc, MetricScope scope);

/// The dotted name: `group`, `group.field` or `group.id.field`.
std::string metric_name(const MetricGroup& g, const std::string& id, const MetricDef& m);

/// The group and figure a dotted name belongs to; null when the catalogue has no such figure.
struct MetricRef {
  const MetricGroup* group = nullptr;
  const MetricDef* figure = nullptr;
  std::string id;  ///< the entity of an entity group
};
MetricRef find_metric(std::string_view name);

/// The parts of an `expect:` path in summary.json: an entity group's id is
/// everything between the group and the figure, so ids may hold dots
/// (`workers.crew.1.mean_wait`); other paths split at every dot.
std::vector<std::string> metric_path_parts(std::string_view path);

/// Every figure of one replication by dotted name (NaN where absent): the
/// values the summary aggregates and the report's summary table shows.
std::map<std::string, double> replication_metrics(const Scenario& sc, const ReplicationResult& rep);

}  // namespace sitesim::activities
