#pragma once
// Wall-clock fields of the JSON outputs (summary.json, the plan JSON): with a
// `calendar`, a time a user reads gets its local site time beside it, in the
// form of the CSV clock cells (docs/cli.md, "summary.json", "plan JSON";
// docs/scenario-format.md section 9.7). Without a calendar nothing is added.

#include "sitesim/activities/results.h"
#include "sitesim/activities/scenario.h"

#include <nlohmann/json.hpp>

#include <optional>

namespace sitesim::cli {

/// `t` as local site time (WorkingCalendar::wall_clock), or null when `t`
/// does not exist (an unfinished activity's finish). Needs a calendar.
nlohmann::ordered_json clock_json(const activities::WorkingCalendar& calendar,
                                  const std::optional<double>& t);

/// With a calendar, adds summary.json's clock fields to `summary`:
/// `makespan.finish_clock` and `activities.<id>.start_clock`, `.finish_clock`,
/// each the wall-clock time of the figure's mean (null where the figure is).
/// Without a calendar `summary` is unchanged.
void add_summary_clocks(const activities::Scenario& scenario, const activities::RunResult& result,
                        nlohmann::ordered_json& summary);

}  // namespace sitesim::cli
