// Machines' cycle schedules (machine_timeline.h).
#include "machine_timeline.h"

#include <limits>

namespace sitesim::activities::detail {

std::shared_ptr<const planning::Machine> build_machine(const MachineEntry& m,
                                                       const ScheduleOutcome& outcome) {
  auto make = [&](planning::CycleSchedule cs) {
    return m.crane
               ? std::make_shared<const planning::Machine>(m.tower, std::move(cs), m.slice_bound)
               : std::make_shared<const planning::Machine>(m.excavator, std::move(cs),
                                                           m.slice_bound);
  };
  if (m.loader.empty()) return make({m.start, m.until, {}});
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
