#pragma once
// A scenario's machine with its work cycles in one replication: its own
// repeat, or one swing cycle per bucket while a fleet unit holds its loader
// resource (docs/scenario-format.md, section 5.2).

#include "schedule_model.h"

#include "sitesim/activities/scenario.h"
#include "sitesim/planning/machine.h"

#include <memory>

namespace sitesim::activities::detail {

std::shared_ptr<const planning::Machine> build_machine(const MachineEntry& m,
                                                       const ScheduleOutcome& outcome);

}  // namespace sitesim::activities::detail
