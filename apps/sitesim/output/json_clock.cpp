#include "json_clock.h"

#include <string>

namespace sitesim::cli {
namespace {

using nlohmann::ordered_json;

// The figure's mean over the replications where it exists, unrounded: the
// same instant the CSV clock cell of a single replication shows (the JSON
// number beside it is that mean rounded to 15 digits).
std::optional<double> mean_of(const activities::RunResult& r, const std::string& metric) {
  const auto it = r.metrics.find(metric);
  if (it == r.metrics.end() || it->second.n == 0) return std::nullopt;
  return it->second.mean;
}

}  // namespace

ordered_json clock_json(const activities::WorkingCalendar& calendar,
                        const std::optional<double>& t) {
  return t ? ordered_json(calendar.wall_clock(*t)) : ordered_json(nullptr);
}

void add_summary_clocks(const activities::Scenario& sc, const activities::RunResult& r,
                        ordered_json& summary) {
  if (!sc.calendar) return;
  const activities::WorkingCalendar& cal = *sc.calendar;
  if (summary.contains("makespan") && summary["makespan"].is_object())
    summary["makespan"]["finish_clock"] = clock_json(cal, mean_of(r, "makespan"));
  if (!summary.contains("activities")) return;
  // Appended after each activity's seconds figures (and their _ci95), as the
  // CSV's clock columns follow its seconds columns.
  for (auto& [id, entry] : summary["activities"].items()) {
    entry["start_clock"] = clock_json(cal, mean_of(r, "activities." + id + ".start"));
    entry["finish_clock"] = clock_json(cal, mean_of(r, "activities." + id + ".finish"));
  }
}

}  // namespace sitesim::cli
