// Machines' cycle schedules (machine_timeline.h).
#include "machine_timeline.h"

#include <limits>
#include <optional>
#include <vector>

namespace sitesim::activities::detail {

namespace {

/// Cycle starts of `period` on the calendar: back to back in working time
/// from the first working instant at or after `start`; a cycle that would
/// not end by its working span's end is not begun, the machine standing at
/// rest until the next span opens (a cycle never spans a night or a break,
/// as a loader's). Only whole cycles that end by `until`; starts before
/// `horizon`.
std::vector<double> working_starts(const WorkingCalendar& cal, double period, double start,
                                   std::optional<double> until, double horizon) {
  std::vector<double> out;
  const double tol = 1e-9 * period;
  for (double t = cal.next_working(start); t < horizon; t = cal.next_working(t)) {
    if (until && t + period > *until + tol) break;
    const double span = cal.span_end(t);
    if (t + period > span + tol) {
      t = span;  // too little left of this span
      continue;
    }
    out.push_back(t);
    t += period;
  }
  return out;
}

}  // namespace

std::shared_ptr<const planning::Machine> build_machine(const MachineEntry& m,
                                                       const ScheduleOutcome& outcome,
                                                       const WorkingCalendar* cal, double horizon) {
  auto make = [&](planning::CycleSchedule cs) {
    return m.crane
               ? std::make_shared<const planning::Machine>(m.tower, std::move(cs), m.slice_bound)
               : std::make_shared<const planning::Machine>(m.excavator, std::move(cs),
                                                           m.slice_bound);
  };
  if (m.loader.empty() && !cal) return make({m.start, m.until, {}});
  if (m.loader.empty()) {
    planning::CycleSchedule cs;
    cs.start = std::numeric_limits<double>::infinity();  // no cycle but those listed
    cs.starts = working_starts(*cal, make({})->period(), m.start, m.until, horizon);
    return make(std::move(cs));
  }
  // One cycle per bucket: back to back from each service's start, the whole
  // cycles that fit in it (the loader serves one truck at a time, so the
  // services and their cycles never overlap).
  const double period = make({})->period();
  planning::CycleSchedule cs;
  cs.start = std::numeric_limits<double>::infinity();  // no cycle unless a service holds one
  if (auto it = outcome.services.find(m.loader); it != outcome.services.end()) {
    for (const auto& [a, b] : it->second)
      for (double s = a; s + period <= b + 1e-9 * period; s += period) cs.starts.push_back(s);
  }
  return make(std::move(cs));
}

}  // namespace sitesim::activities::detail
