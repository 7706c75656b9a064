// Plausibility warnings (docs/scenario-format.md section 14.2): values the
// format accepts but that are most likely slips of a unit or a name, such as a
// walking speed of 12 m/s or a trip from a point to itself. Warnings, not
// errors: the scenario still loads and runs.
#include "number_text.h"
#include "scenario_parser.h"

#include "sitesim/activities/limits.h"

namespace sitesim::activities::detail {
namespace {

/// Metres in one length unit of units.length, or 0 when the label is not a known unit.
double metres_per_unit(const std::string& unit) {
  if (unit == "m") return 1.0;
  if (unit == "ft") return 0.3048;
  if (unit == "yd") return 0.9144;
  if (unit == "km") return 1000.0;
  if (unit == "cm") return 0.01;
  if (unit == "mm") return 0.001;
  return 0.0;
}

std::string fig(double v) { return significant_text(v, 4); }

}  // namespace

void ScenarioParser::warn_fast(const Field& entry, double speed, double limit, const char* what) {
  const double scale = metres_per_unit(sc_.length_unit);
  // Above the hard limit it is an error already (check_speed_limits).
  if (scale <= 0.0 || !(speed * scale > limit) || speed > limits::kMaxSpeed) return;
  const Field k = r_.child(entry, "speed");
  std::string msg = fig(speed) + " " + sc_.length_unit + "/s";
  if (sc_.length_unit != "m") msg += " (" + fig(speed * scale) + " m/s)";
  r_.diags().warning(
      k.blame(), k.path,
      msg + " is faster than " + what + " (more than " + fig(limit) +
          " m/s); speeds are in length units per second, so check the unit (7 km/h is 1.944 m/s)");
}

void ScenarioParser::warn_round_trip(const Field& trip, const Trip& t) {
  if (!t.from || !t.to || *t.from != *t.to) return;
  const std::string where = t.from_name.empty()
                                ? "[" + fig(t.from->x()) + ", " + fig(t.from->y()) + "]"
                                : "'" + t.from_name + "'";
  r_.diags().warning(trip.node, trip.path,
                     "the trip starts and ends at the same point (" + where +
                         "): it has no walk to plan; check 'from' and 'to'");
}

}  // namespace sitesim::activities::detail
