// Runs on a working calendar (docs/scenario-format.md section 9.7) against
// closed forms: activity durations, fleet legs and scripted motion progress
// in working time only; recurring trips outside it are skipped.
#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"
#include "sitesim/planning/machine.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace sitesim::activities {
namespace {

constexpr double H = 3600.0, D = 86400.0;

Scenario load(const std::string& calendar, const std::string& rest) {
  std::ostringstream y;
  y << "sitesim: 1\nsite:\n  boundary: [[0, 0], [200, 0], [200, 100], [0, 100]]\n"
    << "  points: {A: [10, 50], B: [110, 50], C: [10, 90], E: [110, 90]}\n"
    << calendar << rest;
  LoadResult r = load_scenario_text(y.str(), "calendar.yaml");
  EXPECT_TRUE(r.scenario) << (r.diagnostics.empty() ? "" : r.diagnostics[0].to_string());
  EXPECT_TRUE(r.diagnostics.empty()) << r.diagnostics[0].to_string();
  return *r.scenario;
}

// Mon-Fri 08:00-17:00 with a 12:00-13:00 lunch: 8 working hours a day.
const char* kOffice =
    "calendar:\n  start: 2026-03-02 08:00\n"
    "  hours: {mon: 08:00-17:00, tue: 08:00-17:00, wed: 08:00-17:00, thu: 08:00-17:00, fri: "
    "08:00-17:00}\n"
    "  breaks: [12:00-13:00]\n";

// 07:00-16:00 every weekday; t = 0 is Monday 15:59, a minute before the shift ends.
const char* kLateStart =
    "calendar:\n  start: 2026-03-02 15:59\n"
    "  hours: {mon: 07:00-16:00, tue: 07:00-16:00, wed: 07:00-16:00, thu: 07:00-16:00, fri: "
    "07:00-16:00}\n";

Vec2 position(const BodyKnots& b, double t) {
  planning::Trajectory tr;
  for (const auto& k : b.knots) tr.knots.push_back({k.t, k.p});
  return tr.position(t);
}

TEST(CalendarRun, FortyHoursOfWorkEndFridayAtFiveAndCuringRunsAroundTheClock) {
  const Scenario sc = load(kOffice,
                           "activities:\n"
                           "  - {id: build, duration: 40h}\n"
                           "  - {id: cure, after: [build], duration: 3d, calendar: none}\n"
                           "  - {id: inspect, after: [{id: build, lag: 1h}], duration: 2h}\n");
  const ReplicationResult rep = run_scenario(sc).replications.at(0);
  // Monday 08:00 + 4 days + 9 h = Friday 17:00.
  EXPECT_EQ(rep.activities.at(0).finish, 4 * D + 9 * H);
  EXPECT_EQ(sc.calendar->wall_clock(rep.activities.at(0).finish), "2026-03-06T17:00:00");
  // Curing opts out: 3 days of elapsed time from Friday 17:00.
  EXPECT_EQ(rep.activities.at(1).start, 4 * D + 9 * H);
  EXPECT_EQ(rep.activities.at(1).finish, 7 * D + 9 * H);
  // The lag is elapsed (ready Friday 18:00); the work waits for Monday 08:00
  // and ends at 10:00.
  EXPECT_EQ(rep.activities.at(2).start, 7 * D);
  EXPECT_EQ(rep.activities.at(2).finish, 7 * D + 2 * H);
  EXPECT_EQ(rep.makespan, 7 * D + 9 * H);
}

TEST(CalendarRun, AUnitMidLegAtTheShiftEndStandsUntilTheNextShift) {
  const std::string fleet =
      "fleets:\n  - {id: trucks, count: 1, radius: 1, speed: 1, start_at: A, cycle: [{travel: [A, "
      "B]}]}\n"
      "activities:\n  - {id: haul, work: {fleet: trucks, cycles: 1}}\n";
  RunOptions o;
  o.body_knots = true;
  const ReplicationResult rep = run_scenario(load(kLateStart, fleet), o).replications.at(0);
  // 60 s of the 100 s leg before 16:00; the other 40 s from Tuesday 07:00 (t = 60 + 15 h).
  EXPECT_EQ(rep.activities.at(0).finish, 60.0 + 15 * H + 40.0);
  const BodyKnots& unit = rep.body_knots.at(0);
  EXPECT_EQ(position(unit, 60.0), Vec2(70.0, 50.0));
  EXPECT_EQ(position(unit, 8 * H), Vec2(70.0, 50.0));  // standing overnight
  EXPECT_EQ(position(unit, 60.0 + 15 * H), Vec2(70.0, 50.0));
  EXPECT_EQ(position(unit, 60.0 + 15 * H + 20.0), Vec2(90.0, 50.0));
  // Utilisation over working time: it drove the whole 100 working seconds it worked.
  EXPECT_DOUBLE_EQ(rep.fleets.at(0).utilization, 1.0);
  EXPECT_DOUBLE_EQ(rep.fleets.at(0).worked, 100.0);
}

TEST(CalendarRun, AFleetThatOptsOutDrivesThroughTheNight) {
  const std::string fleet =
      "fleets:\n  - {id: trucks, count: 1, radius: 1, speed: 1, start_at: A, cycle: [{travel: [A, "
      "B]}, {delay: 60}],"
      " calendar: none}\n"
      "activities:\n  - {id: haul, work: {fleet: trucks, cycles: 1}, calendar: none}\n";
  const ReplicationResult rep = run_scenario(load(kLateStart, fleet)).replications.at(0);
  EXPECT_EQ(rep.activities.at(0).finish, 160.0);
}

TEST(CalendarRun, ScriptedEquipmentStandsOutsideWorkingTime) {
  const std::string eq =
      "equipment:\n  - {id: roller, radius: 1, speed: 1, route: [A, B], start: 0}\n"
      "  - {id: pump, radius: 1, speed: 1, route: [C, E], start: 0, calendar: none}\n";
  RunOptions o;
  o.body_knots = true;
  Scenario sc = load(kLateStart, eq + "run: {horizon: 2d}\n");
  const ReplicationResult rep = run_scenario(sc, o).replications.at(0);
  const BodyKnots& roller = rep.body_knots.at(0);
  EXPECT_EQ(position(roller, 30.0), Vec2(40.0, 50.0));
  EXPECT_EQ(position(roller, 10 * H), Vec2(70.0, 50.0));
  EXPECT_EQ(position(roller, 60.0 + 15 * H + 10.0), Vec2(80.0, 50.0));
  EXPECT_EQ(position(roller, 60.0 + 15 * H + 40.0), Vec2(110.0, 50.0));
  EXPECT_EQ(position(roller, 1.5 * D), Vec2(110.0, 50.0));
  const BodyKnots& pump = rep.body_knots.at(1);
  EXPECT_EQ(position(pump, 90.0), Vec2(100.0, 90.0));  // around the clock
}

// Hourly departures from 06:00 on a 07:00-16:00 day: 07:00 ... 15:00 depart
// (9 trips); 06:00 is before the shift and 16:00 is its end. A lunch break
// 12:00-13:00 takes the 12:00 departure too.
TEST(CalendarRun, RecurringTripsOutsideWorkingTimeAreSkipped) {
  const std::string day = "calendar:\n  start: 2026-03-02 00:00\n  hours: {mon: 07:00-16:00}\n";
  const std::string crew =
      "workers:\n  - id: crew\n    radius: 0.5\n    speed: 1.2\n"
      "    trips: [{from: C, to: E, every: 1h, start: 6h, until: 20h}]\n"
      "run: {horizon: 1d}\n";
  const ReplicationResult rep = run_scenario(load(day, crew)).replications.at(0);
  std::vector<double> departs;
  for (const auto& t : rep.trips) departs.push_back(t.depart);
  std::vector<double> expected;
  for (int h = 7; h <= 15; ++h) expected.push_back(h * H);
  EXPECT_EQ(departs, expected);

  const ReplicationResult lunch =
      run_scenario(load(day + "  breaks: [12:00-13:00]\n", crew)).replications.at(0);
  departs.clear();
  for (const auto& t : lunch.trips) departs.push_back(t.depart);
  expected.erase(expected.begin() + 5);  // 12:00
  EXPECT_EQ(departs, expected);
}

// 07:00-16:00 every weekday; t = 0 is Monday 15:00, an hour before the shift ends.
const char* kLastHour =
    "calendar:\n  start: 2026-03-02 15:00\n"
    "  hours: {mon: 07:00-16:00, tue: 07:00-16:00, wed: 07:00-16:00, thu: 07:00-16:00, fri: "
    "07:00-16:00}\n";

TEST(CalendarRun, AQueueMoveUpStopsAtTheShiftEndAndGoesOnNextMorning) {
  // Two trucks (speed 4) join a loader line at [100, 50] (spacing 8) from
  // [60, 50] at t = 0: A drives 40 m to the place (10 s), B 32 m to place 1
  // (8 s, arriving at 10 s). A is served 3587 s, [10, 3597]. B starts up
  // once A is a spacing away (3597 + 8 / 4 = 3599), drives 1 s of its 2 s
  // before 16:00 (t = 3600, at x = 96), stands overnight and arrives at
  // Tuesday 07:00 + 1 s (t = 3600 + 15 h + 1 s = 57601). Its service of
  // 3587 working seconds ends at 61188, its 120 m back at 61218.
  const std::string fleet =
      "resources: {loader: {at: [100, 50], approach: [1, 0], spacing: 8}}\n"
      "fleets:\n  - {id: trucks, count: 2, radius: 2, speed: 4, start_at: [60, 50],\n"
      "     cycle: [{use: loader, duration: 3587}, {travel: [[100, 50], [110, 50], [110, 80], [60, "
      "80], [60, 50]]}]}\n"
      "activities:\n  - {id: haul, work: {fleet: trucks, cycles: 2}}\n";
  RunOptions o;
  o.body_knots = true;
  const ReplicationResult rep = run_scenario(load(kLastHour, fleet), o).replications.at(0);
  const BodyKnots& b = rep.body_knots.at(1);
  EXPECT_EQ(position(b, 3599.0), Vec2(92.0, 50.0));
  EXPECT_EQ(position(b, 3600.0), Vec2(96.0, 50.0));
  EXPECT_EQ(position(b, 30000.0), Vec2(96.0, 50.0));  // standing overnight, mid move-up
  EXPECT_EQ(position(b, 57600.5), Vec2(98.0, 50.0));
  EXPECT_EQ(position(b, 57601.0), Vec2(100.0, 50.0));
  EXPECT_EQ(rep.activities.at(0).finish, 61218.0);
  // A drove 3 s of its way back before 16:00 (10 m east, 2 m north) and stood there.
  EXPECT_EQ(position(rep.body_knots.at(0), 30000.0), Vec2(110.0, 52.0));
}

TEST(CalendarRun, AQueueLineWithAFleetOffTheCalendarKeepsElapsedTime) {
  // The same line, the fleet on `calendar: none`: B moves up at once,
  // [3599, 3601], and its service runs through the night.
  const std::string fleet =
      "resources: {loader: {at: [100, 50], approach: [1, 0], spacing: 8}}\n"
      "fleets:\n  - {id: trucks, count: 2, radius: 2, speed: 4, start_at: [60, 50], calendar: "
      "none,\n"
      "     cycle: [{use: loader, duration: 3587}, {travel: [[100, 50], [110, 50], [110, 80], [60, "
      "80], [60, 50]]}]}\n"
      "activities:\n  - {id: haul, work: {fleet: trucks, cycles: 2}, calendar: none}\n";
  RunOptions o;
  o.body_knots = true;
  const ReplicationResult rep = run_scenario(load(kLastHour, fleet), o).replications.at(0);
  EXPECT_EQ(position(rep.body_knots.at(1), 3601.0), Vec2(100.0, 50.0));
  EXPECT_EQ(rep.activities.at(0).finish, 3601.0 + 3587.0 + 30.0);
}

TEST(CalendarRun, ATimeZoneShiftsTheWorkingDayInElapsedTime) {
  // Berlin, Friday 27 March 2026 07:00 (+01:00): 16 working hours on
  // 07:00-16:00 days end on Monday 30 March 16:00 (+02:00), 3 d 8 h later.
  const Scenario sc = load(
      "calendar:\n  start: 2026-03-27 07:00\n  time_zone: Europe/Berlin\n"
      "  hours: {mon: 07:00-16:00, tue: 07:00-16:00, wed: 07:00-16:00, thu: 07:00-16:00, fri: "
      "07:00-16:00}\n"
      "  breaks: 12:00-13:00\n",
      "activities:\n  - {id: build, duration: 16h}\n");
  const ReplicationResult rep = run_scenario(sc).replications.at(0);
  EXPECT_EQ(rep.activities.at(0).finish, 3 * D + 8 * H);
  EXPECT_EQ(sc.calendar->wall_clock(rep.activities.at(0).finish), "2026-03-30T16:00:00+02:00");
  EXPECT_EQ(sc.calendar->wall_clock(0.0), "2026-03-27T07:00:00+01:00");
}

TEST(CalendarRun, ALoaderMachineCyclesOnlyInTheWorkingStretchesOfItsServices) {
  // One service of 7200 working seconds from Monday 15:00: [0, 3600] and
  // Tuesday [57600, 61200]. The excavator's cycle is 2 x 90 / 30 + 2 + 2 = 10 s:
  // 360 whole cycles in each stretch, 720 in all (one per 10 s of service),
  // none overnight (in elapsed time there would be 6120).
  const std::string rest =
      "resources: {loader: {}}\n"
      "fleets:\n  - {id: trucks, count: 1, radius: 2, speed: 4, start_at: A, cycle: [{use: loader, "
      "duration: 7200}]}\n"
      "machines:\n  - id: exc\n    loader: loader\n"
      "    excavator: {base: [150, 30], dig: 0, dump: 90, swing_rate: 30, dwell_dig: 2, "
      "dwell_dump: 2,"
      " tail_radius: 3, house_width: 3, reach: 9, boom_width: 1}\n"
      "activities:\n  - {id: load, work: {fleet: trucks, cycles: 1}}\n";
  const ReplicationResult rep = run_scenario(load(kLastHour, rest)).replications.at(0);
  std::vector<double> starts;
  for (const auto& b : rep.bodies)
    if (b.machine) starts = b.machine->cycle_starts(0.0, 100 * D);
  ASSERT_EQ(starts.size(), 720u);
  EXPECT_EQ(starts.front(), 0.0);
  EXPECT_NEAR(starts[359], 3590.0, 1e-6);
  EXPECT_EQ(starts[360], 57600.0);
  EXPECT_NEAR(starts.back(), 61190.0, 1e-6);
}

// An excavator with its own repeat on kOffice (t = 0 Monday 08:00; working
// [0, 14400) and [18000, 32400) each weekday): swings of 90 / 30 = 3 s, dwells
// 4 s at dump and 690 s at dig, a 700 s cycle. Whole cycles per span: 14400 /
// 700 = 20.6, so 20 a span (the last from 13300 to 14000 in the morning, none
// begun at 14000 since it would end at 14700, after 12:00).
std::vector<double> machine_starts(const std::string& calendar, const std::string& repeat) {
  const std::string rest =
      "machines:\n  - id: exc\n" + repeat +
      "    excavator: {base: [150, 30], dig: 0, dump: 90, swing_rate: 30, dwell_dig: 690, "
      "dwell_dump: 4, tail_radius: 3, house_width: 3, reach: 9, boom_width: 1}\n";
  const ReplicationResult rep = run_scenario(load(calendar, rest)).replications.at(0);
  for (const auto& b : rep.bodies)
    if (b.machine) return b.machine->cycle_starts(0.0, 100 * D);
  ADD_FAILURE() << "no machine body";
  return {};
}

TEST(CalendarRun, AMachineCyclesWholeCyclesInEachWorkingSpanAndRestsOverTheWeekend) {
  const std::vector<double> s = machine_starts(kOffice, "");
  // 40 a day, Monday to Friday, over the 30 days of the default horizon
  // (from Monday 2 March: 22 working days, the last Tuesday 31 March).
  ASSERT_EQ(s.size(), 22u * 40u);
  EXPECT_EQ(s[0], 0.0);
  EXPECT_NEAR(s[19], 13300.0, 1e-6);  // ends 14000 (11:53:20)
  EXPECT_EQ(s[20], 18000.0);          // 13:00, after lunch
  EXPECT_NEAR(s[39], 31300.0, 1e-6);  // ends 32000 (16:53:20)
  EXPECT_EQ(s[40], D);                // Tuesday 08:00
  // Friday's last, then Monday 9 March 08:00 (t = 7 days).
  EXPECT_NEAR(s[5 * 40 - 1], 4 * D + 31300.0, 1e-6);
  EXPECT_EQ(s[5 * 40], 7 * D);
  // At rest at dig over lunch and the weekend; mid-swing 1.5 s into a cycle (45 degrees).
  const Scenario sc = load(kOffice,
                           "machines:\n  - id: exc\n    excavator: {base: [150, 30], dig: 0, dump: "
                           "90, swing_rate: 30, dwell_dig: 690, dwell_dump: 4, tail_radius: 3, "
                           "house_width: 3, reach: 9, boom_width: 1}\n");
  const ReplicationResult rep = run_scenario(sc).replications.at(0);
  for (const auto& b : rep.bodies) {
    if (!b.machine || b.part != planning::MachinePart::boom) continue;
    for (const double t : {15000.0, 5 * D + 3 * H}) {
      const auto p = b.machine->pose(b.part, t);
      ASSERT_TRUE(p);
      EXPECT_NEAR((p->centre - Vec2(154.5, 30)).norm(), 0.0, 1e-9) << t;
    }
    const auto p = b.machine->pose(b.part, 18001.5);
    ASSERT_TRUE(p);
    EXPECT_NEAR(p->heading.x(), std::sqrt(0.5), 1e-9);
    EXPECT_NEAR(p->heading.y(), std::sqrt(0.5), 1e-9);
  }
}

TEST(CalendarRun, AMachineStartedBeforeAShiftEndResumesAfterTheBreakAndStopsByUntil) {
  // From 11:30 (12600): 12600 and 13300 (ends 14000); 14000 would end 14700,
  // after 12:00, so the next at 13:00 (18000), 18700, 19400 (ends 20100);
  // 20100 would end 20800, after until = 5h40min = 20400.
  const std::vector<double> s = machine_starts(kOffice, "    start: 12600\n    until: 20400\n");
  ASSERT_EQ(s.size(), 5u);
  const double want[] = {12600, 13300, 18000, 18700, 19400};
  for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(s[i], want[i], 1e-6) << i;
  // From Friday 16:00 (4 d + 28800): five cycles to 32300 (the sixth would
  // end 33000, after 17:00), then Monday 08:00 (7 d) to until = 7 d + 3600.
  const std::vector<double> f = machine_starts(kOffice, "    start: 374400\n    until: 608400\n");
  ASSERT_EQ(f.size(), 5u + 5u);  // Monday 08:00-09:00: 3600 / 700 = 5.1
  for (int i = 0; i < 5; ++i)
    EXPECT_NEAR(f[static_cast<std::size_t>(i)], 4 * D + 28800 + 700.0 * i, 1e-6) << i;
  EXPECT_EQ(f[5], 7 * D);
  EXPECT_NEAR(f[9], 7 * D + 2800, 1e-6);
}

TEST(CalendarRun, AMachineThatOptsOutCyclesInElapsedTime) {
  // Back to back from 0 through the night: 86400 / 700 = 123.4, 123 whole cycles by 1 d.
  const std::vector<double> s = machine_starts(kOffice, "    until: 1d\n    calendar: none\n");
  ASSERT_EQ(s.size(), 123u);
  EXPECT_NEAR(s[30], 21000.0, 1e-6);  // 13:50 on the wall clock, not shifted by lunch
  EXPECT_NEAR(s.back(), 122 * 700.0, 1e-6);
}

TEST(CalendarRun, NoneWithoutACalendarIsWarnedAbout) {
  const LoadResult r = load_scenario_text(
      "sitesim: 1\nsite:\n  boundary: [[0, 0], [10, 0], [10, 10], [0, 10]]\n"
      "activities:\n  - {id: cure, duration: 3d, calendar: none}\n",
      "none.yaml");
  ASSERT_TRUE(r.scenario);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].to_string(),
            "none.yaml:5:40: warning: activities[0].calendar: 'calendar: none' has no effect: the "
            "scenario has no "
            "top-level 'calendar'");
}

}  // namespace
}  // namespace sitesim::activities
