#pragma once
// Writers of `sitesim run` outputs (docs/cli.md).

#include "sitesim/activities/results.h"
#include "sitesim/activities/scenario.h"

#include "csv_table.h"
#include "streamed_file.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sitesim::cli {

/// summary.json's content: means over replications; with several
/// replications a sibling `<key>_ci95` gives each figure's 95% CI.
nlohmann::ordered_json summary_json(const activities::Scenario& scenario,
                                    const activities::RunResult& result);

/// The run's CSVs (activities, trips, conflicts, epochs, stations, with
/// `trace` events, then trajectories and equipment) written under `dir` row by row as replications arrive, so a run
/// never holds more than one batch of them; each file is renamed into place
/// by finish(), which writes summary.json too. The bytes do not depend on
/// how the replications were batched.
class RunOutputStream {
 public:
  RunOutputStream(const activities::Scenario& scenario, std::string dir, bool trace);
  /// Appends one replication's rows (replications in order).
  void add(const activities::ReplicationResult& replication);
  /// Writes summary.json and puts every CSV in place.
  void finish(const activities::RunResult& result);

 private:
  const activities::Scenario& scenario_;
  CsvTable activities_;  ///< activities.csv's columns (wall-clock ones with a calendar)
  CsvTable trips_;       ///< trips.csv's columns
  CsvTable stations_;    ///< stations.csv's columns
  std::string dir_;
  std::vector<StreamedFile> files_;
};

/// A warning line when some trips end after the horizon (trips.past_horizon > 0), else "".
std::string past_horizon_warning(const activities::Scenario& scenario,
                                 const activities::RunResult& result);

/// "warning: ..." naming each fleet whose units were left waiting for a lane
/// route of site.roads at the end of some replication ("" when none was).
std::string lane_waiting_warning(const activities::RunResult& result);

/// A warning line when run.horizon cut the schedule of some replication short, else "".
std::string horizon_cut_warning(const activities::Scenario& scenario,
                                const activities::RunResult& result);

/// The short summary table printed on stdout.
std::string summary_table(const activities::RunResult& result);

}  // namespace sitesim::cli
