// With a calendar, activities.csv and trips.csv end with wall-clock columns
// and report.html gives local times (docs/cli.md); the seconds columns keep
// their values.
#include "cli_helpers.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace sitesim::test {
namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(CalendarOutputs, ActivitiesAndTripsGetWallClockColumns) {
  const auto dir = scratch_dir("calendar_outputs");
  const auto file = dir / "shift.yaml";
  std::ofstream(file)
      << "sitesim: 1\n"
         "site:\n  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]\n"
         "  points: {A: [10, 10], B: [90, 10]}\n"
         "calendar:\n  start: 2026-03-02 08:00\n"
         "  hours: {mon: 08:00-17:00, tue: 08:00-17:00}\n  breaks: [12:00-13:00]\n"
         "workers:\n  - {id: w, radius: 0.5, speed: 1, trips: [{from: A, to: B, depart: 1h}]}\n"
         "activities:\n  - {id: build, duration: 10h}\n";
  ASSERT_EQ(run_sitesim("run " + file.string() + " -o " + (dir / "out").string() + " --quiet",
                        dir.string())
                .exit_code,
            0);
  const auto acts = lines(read_file(dir / "out" / "activities.csv"));
  ASSERT_EQ(acts.size(), 2u);
  EXPECT_EQ(acts[0],
            "replication,activity,start,finish,cycles,finished,down_time,start_clock,finish_clock");
  // 10 working hours from Monday 08:00: 8 on Monday, 2 on Tuesday from 08:00.
  EXPECT_EQ(acts[1], "0,build,0,93600,0,true,0,2026-03-02T08:00:00,2026-03-03T10:00:00");
  const auto trips = lines(read_file(dir / "out" / "trips.csv"));
  ASSERT_EQ(trips.size(), 2u);
  EXPECT_NE(trips[0].find(",detour,depart_clock,arrive_clock"), std::string::npos) << trips[0];
  // Departs at 1 h (09:00); the walk of about 80 units at speed 1 ends a minute or two later.
  EXPECT_NE(trips[1].find(",3600,"), std::string::npos) << trips[1];
  EXPECT_NE(trips[1].find(",2026-03-02T09:00:00,2026-03-02T09:0"), std::string::npos) << trips[1];
  const std::string page = read_file(dir / "out" / "report.html");
  EXPECT_NE(page.find("2026-03-03T10:00:00 local site time"), std::string::npos);
}

TEST(CalendarOutputs, ATimeZoneWritesTheOffsetInForce) {
  // Berlin: Friday 23 October 2026 15:00 is +02:00; after the change of
  // Sunday 25 October the Monday is +01:00. 3 working hours from Friday
  // 15:00 on 07:00-16:00 days: 1 h on Friday, 2 h from Monday 07:00.
  const auto dir = scratch_dir("calendar_zone_outputs");
  const auto file = dir / "zone.yaml";
  std::ofstream(file) << "sitesim: 1\n"
                         "site:\n  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]\n"
                         "  points: {A: [10, 10], B: [90, 10]}\n"
                         "calendar:\n  start: 2026-10-23 15:00\n  time_zone: Europe/Berlin\n"
                         "  hours: {mon: 07:00-16:00, fri: 07:00-16:00}\n"
                         "activities:\n  - {id: build, duration: 3h}\n";
  ASSERT_EQ(run_sitesim("run " + file.string() + " -o " + (dir / "out").string() + " --quiet",
                        dir.string())
                .exit_code,
            0);
  const auto acts = lines(read_file(dir / "out" / "activities.csv"));
  ASSERT_EQ(acts.size(), 2u);
  // Friday 13:00 UTC to Monday 08:00 UTC: 2 d 19 h = 241200 s (241200 - 3600 without the change).
  EXPECT_EQ(acts[1],
            "0,build,0,241200,0,true,0,2026-10-23T15:00:00+02:00,2026-10-26T09:00:00+01:00");
}

}  // namespace
}  // namespace sitesim::test
