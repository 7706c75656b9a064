#pragma once
// Writers of `sitesim run` outputs (CLI_AND_OUTPUTS.md "run -o DIR").

#include "sitesim/activities/results.h"
#include "sitesim/activities/scenario.h"

#include <nlohmann/json.hpp>

#include <string>

namespace sitesim::cli {

/// summary.json's content: means over replications; with several
/// replications a sibling `<key>_ci95` gives each figure's 95% CI.
nlohmann::ordered_json summary_json(const activities::Scenario& scenario, const activities::RunResult& result);

/// Writes summary.json, activities.csv, trips.csv, conflicts.csv, epochs.csv
/// and, with `trace`, events.csv into `dir` (each atomically).
void write_run_outputs(const activities::Scenario& scenario, const activities::RunResult& result,
                       const std::string& dir, bool trace);

/// The short summary table printed on stdout.
std::string summary_table(const activities::RunResult& result);

}  // namespace sitesim::cli
