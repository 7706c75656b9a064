#pragma once
// A scenario's machine with its work cycles in one replication: its own
// repeat, or one swing cycle per bucket while a fleet unit holds its loader
// resource (docs/scenario-format.md, section 5.2), on the working calendar
// when the scenario has one (section 9.7).

#include "schedule_model.h"

#include "sitesim/activities/scenario.h"
#include "sitesim/activities/working_calendar.h"
#include "sitesim/planning/machine.h"

#include <memory>

namespace sitesim::activities::detail {

/// `cal`: the working calendar the machine's own repeat follows (null: none,
/// or `calendar: none`); then its cycles run back to back in working time
/// from `start`, whole cycles within one working span each, starting before
/// `horizon` (docs/scenario-format.md, section 9.7). A loader's cycles follow
/// its services, which the schedule already cut at the calendar's gaps.
std::shared_ptr<const planning::Machine> build_machine(const MachineEntry& m,
                                                       const ScheduleOutcome& outcome,
                                                       const WorkingCalendar* cal, double horizon);

}  // namespace sitesim::activities::detail
