#pragma once
// The data model that report.html embeds as inline JSON (docs/report.md
// describes every key). Private to the report writer.

#include "report_html.h"
#include "report_thin.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <vector>

namespace sitesim::cli::report {

/// v rounded to `decimals` (0..6) decimal places, with -0 and non-finite values
/// mapped to 0, so that the page's numbers are short and the same on every
/// platform (k / 10^d is correctly rounded, so it prints as its short decimal).
inline double quantize(double v, int decimals = 2) {
  if (!std::isfinite(v)) return 0.0;
  const double scale = std::pow(10.0, decimals);
  const double r = std::round(v * scale) / scale;
  return r == 0.0 ? 0.0 : r;
}

/// [[x, y], ...] rounded to 0.01 length units.
nlohmann::ordered_json points_json(const std::vector<planning::Vec2>& pts);

/// Site, routes, epochs with their layouts' roadmaps, activities (static parts).
nlohmann::ordered_json layout_data(const activities::Scenario& scenario,
                                   const activities::ReplicationResult& rep,
                                   const ReportOptions& options);

/// Trips (selected), bodies (windowed, decimated), conflicts, per-worker waits,
/// the conflict histogram and the thinning figures; merged into `data`.
void replay_data(const activities::Scenario& scenario, const activities::ReplicationResult& rep,
                 const ReportOptions& options, nlohmann::ordered_json& data);

/// The machines (excavators, tower cranes) of rep.bodies, each once: parts'
/// shapes and motion knots [t, angle in degrees, hook radius, loaded, ...]
/// over the replay windows. Marks each part's entry of `bodies` (the
/// "bodies" array, in rep.bodies order) with its machine and part.
nlohmann::ordered_json machines_json(const activities::Scenario& scenario,
                                     const activities::ReplicationResult& rep,
                                     const std::vector<Window>& windows,
                                     nlohmann::ordered_json& bodies);

/// The diagonal of the site boundary's bounding box (length units, >= 0).
double site_diagonal(const activities::Scenario& scenario);

}  // namespace sitesim::cli::report
