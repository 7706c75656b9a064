#pragma once
// Motion that progresses in working time only (docs/scenario-format.md,
// Calendar): outside working time a body stands where it is, as a repair
// makes it stand in equipment_breakdowns.h, and goes on at the next shift.

#include "equipment_breakdowns.h"

#include "sitesim/activities/scenario.h"
#include "sitesim/activities/working_calendar.h"
#include "sitesim/planning/trajectory.h"

#include <vector>

namespace sitesim::activities::detail {

/// Appends the knots of a straight move from `from` to `to` that takes `work`
/// working seconds from instant `t0` (standing until the first working
/// instant, and through every gap between spans); returns the instant it ends.
/// `reverse`: the move is driven backwards (Knot::reverse on its knots).
double working_leg(const WorkingCalendar& cal, double t0, const planning::Vec2& from,
                   const planning::Vec2& to, double work, std::vector<planning::Knot>& knots,
                   bool reverse = false);

/// A trajectory written on the working clock from `start` (its knot times:
/// `start` + working seconds since `start`; knots before `start` keep their
/// time) on the elapsed clock, with stands in the non-working gaps.
planning::Trajectory on_working_clock(const WorkingCalendar& cal, double start,
                                      const planning::Trajectory& scripted);

/// The elapsed instant `t` on the working clock from `start` (the inverse of
/// on_working_clock's time map; `t` itself before `start`).
double working_clock(const WorkingCalendar& cal, double start, double t);

/// Drops the knots after `end`, ending with a knot at `end` interpolated
/// between its neighbours (nothing when the trajectory ends before).
void cut_after(planning::Trajectory& tr, double end);

/// Scripted equipment `e` on the calendar over [0, horizon]: its route driven
/// on the working clock from `start`, standing outside working time; `until`
/// and `horizon` stay elapsed instants. With `failures` (a body with
/// breakdowns), failures and repairs also happen on the working clock.
FailingMotion calendar_equipment(const WorkingCalendar& cal, const Equipment& e, double horizon,
                                 engine::RandomStream* failures);

}  // namespace sitesim::activities::detail
