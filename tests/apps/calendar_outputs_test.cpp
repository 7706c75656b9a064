// With a calendar, activities.csv and trips.csv end with wall-clock columns,
// summary.json and the plan JSON get `*_clock` fields and report.html gives
// local times (docs/cli.md); the seconds columns keep their values. Without
// a calendar no clock field appears; `check` and `sweep` read past them.
#include "cli_helpers.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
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

// The one-shift scenario of the tests above: `build` takes `duration`
// working time from Monday 08:00 (08:00-17:00, lunch 12:00-13:00), a worker
// walks A -> B at 1 h; `extra` adds top-level keys.
std::filesystem::path shift_file(const std::filesystem::path& dir, const std::string& duration,
                                 const std::string& extra = "", bool calendar = true) {
  const auto file = dir / "shift.yaml";
  std::ofstream(file) << "sitesim: 1\n"
                         "site:\n  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]\n"
                         "  points: {A: [10, 10], B: [90, 10]}\n"
                      << (calendar ? "calendar:\n  start: 2026-03-02 08:00\n"
                                     "  hours: {mon: 08:00-17:00, tue: 08:00-17:00}\n"
                                     "  breaks: [12:00-13:00]\n"
                                   : "")
                      << "workers:\n  - {id: w, radius: 0.5, speed: 1, trips: [{from: A, to: B, "
                         "depart: 1h}]}\n"
                         "activities:\n  - {id: build, duration: "
                      << duration << "}\n"
                      << extra;
  return file;
}

nlohmann::ordered_json summary_of(const std::filesystem::path& dir) {
  return nlohmann::ordered_json::parse(read_file(dir / "out" / "summary.json"));
}

// The cells of line `row` of a CSV without quoted cells.
std::vector<std::string> cells(const std::string& csv, std::size_t row) {
  std::vector<std::string> out;
  std::istringstream in(lines(csv).at(row));
  for (std::string c; std::getline(in, c, ',');) out.push_back(c);
  return out;
}

TEST(CalendarOutputs, SummaryJsonGivesTheFinishAndActivityTimesAsWallClock) {
  const auto dir = scratch_dir("summary_clock");
  const auto file = shift_file(dir, "10h");
  ASSERT_EQ(
      run_sitesim("run " + file.string() + " -o " + (dir / "out").string() + " --quiet --no-report",
                  dir.string())
          .exit_code,
      0);
  const auto j = summary_of(dir);
  // 10 working hours from Monday 08:00: 8 on Monday, 2 on Tuesday: 10:00.
  EXPECT_EQ(j["makespan"]["mean"], 93600.0);
  EXPECT_EQ(j["makespan"]["finish_clock"], "2026-03-03T10:00:00");
  const auto& build = j["activities"]["build"];
  EXPECT_EQ(build["start_clock"], "2026-03-02T08:00:00");
  EXPECT_EQ(build["finish_clock"], "2026-03-03T10:00:00");
  // After the seconds figures, as the CSV's clock columns follow its seconds columns.
  std::vector<std::string> keys;
  for (const auto& [k, v] : build.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"start", "finish", "start_clock", "finish_clock"}));
  // The same text as activities.csv's clock cells.
  const auto row = cells(read_file(dir / "out" / "activities.csv"), 1);
  EXPECT_EQ(build["start_clock"], row.at(7));
  EXPECT_EQ(build["finish_clock"], row.at(8));
}

TEST(CalendarOutputs, SummaryJsonClockCarriesTheTimeZoneOffset) {
  const auto dir = scratch_dir("summary_clock_zone");
  const auto file = dir / "zone.yaml";
  std::ofstream(file) << "sitesim: 1\n"
                         "site:\n  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]\n"
                         "calendar:\n  start: 2026-10-23 15:00\n  time_zone: Europe/Berlin\n"
                         "  hours: {mon: 07:00-16:00, fri: 07:00-16:00}\n"
                         "activities:\n  - {id: build, duration: 3h}\n";
  ASSERT_EQ(
      run_sitesim("run " + file.string() + " -o " + (dir / "out").string() + " --quiet --no-report",
                  dir.string())
          .exit_code,
      0);
  const auto j = summary_of(dir);
  // As activities.csv in ATimeZoneWritesTheOffsetInForce: Friday +02:00, Monday +01:00.
  EXPECT_EQ(j["makespan"]["finish_clock"], "2026-10-26T09:00:00+01:00");
  EXPECT_EQ(j["activities"]["build"]["start_clock"], "2026-10-23T15:00:00+02:00");
}

TEST(CalendarOutputs, SummaryJsonClockOfMeansAndOfUnfinishedActivities) {
  // Three replications of a 1 h to 3 h job on Monday morning (no break
  // before 12:00): the clock is 08:00 plus the mean finish, counted down.
  const auto dir = scratch_dir("summary_clock_mean");
  const auto file =
      shift_file(dir, "{uniform: {min: 1h, max: 3h}}", "run: {seed: 3, replications: 3}\n");
  ASSERT_EQ(
      run_sitesim("run " + file.string() + " -o " + (dir / "out").string() + " --quiet --no-report",
                  dir.string())
          .exit_code,
      0);
  const auto j = summary_of(dir);
  const auto& build = j["activities"]["build"];
  const double mean = build["finish"].get<double>();
  ASSERT_GT(mean, 3600.0);
  ASSERT_LT(mean, 3 * 3600.0);
  const auto s = static_cast<long>(std::floor(mean)) + 8 * 3600;
  char want[64];
  std::snprintf(want, sizeof want, "2026-03-02T%02ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  EXPECT_EQ(build["finish_clock"], want);
  EXPECT_EQ(j["makespan"]["finish_clock"], want);
  std::vector<std::string> keys;
  for (const auto& [k, v] : build.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"start", "start_ci95", "finish", "finish_ci95",
                                            "start_clock", "finish_clock"}));

  // Cut by the horizon at 1 h: no finish, so no finish clock (null, as the figure).
  const auto cut = scratch_dir("summary_clock_cut");
  const auto cut_file = shift_file(cut, "10h", "run: {horizon: 1h}\n");
  ASSERT_EQ(run_sitesim("run " + cut_file.string() + " -o " + (cut / "out").string() +
                            " --quiet --no-report",
                        cut.string())
                .exit_code,
            0);
  const auto c = summary_of(cut);
  EXPECT_TRUE(c["makespan"]["mean"].is_null());
  EXPECT_TRUE(c["makespan"]["finish_clock"].is_null());
  EXPECT_EQ(c["activities"]["build"]["start_clock"], "2026-03-02T08:00:00");
  EXPECT_TRUE(c["activities"]["build"]["finish"].is_null());
  EXPECT_TRUE(c["activities"]["build"]["finish_clock"].is_null());
}

TEST(CalendarOutputs, PlanJsonGivesDepartAndArriveAsWallClock) {
  const auto dir = scratch_dir("plan_clock");
  const auto file = shift_file(dir, "10h");
  ASSERT_EQ(
      run_sitesim("run " + file.string() + " -o " + (dir / "out").string() + " --quiet --no-report",
                  dir.string())
          .exit_code,
      0);
  const auto r = run_sitesim(
      "plan " + file.string() + " --trip 0 --json " + (dir / "plan.json").string(), dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto p = nlohmann::ordered_json::parse(read_file(dir / "plan.json"));
  EXPECT_EQ(p["depart"], 3600.0);
  EXPECT_EQ(p["depart_clock"], "2026-03-02T09:00:00");
  // The same text as the trip's trips.csv cells (the last two columns).
  const auto row = cells(read_file(dir / "out" / "trips.csv"), 1);
  EXPECT_EQ(p["depart_clock"], row.at(row.size() - 2));
  EXPECT_EQ(p["arrive_clock"], row.back());
  // Right after the row's seconds fields (detour), before the path.
  std::vector<std::string> keys;
  for (const auto& [k, v] : p.items()) keys.push_back(k);
  const auto at = std::find(keys.begin(), keys.end(), "detour");
  ASSERT_NE(at, keys.end());
  ASSERT_GE(keys.end() - at, 4);
  EXPECT_EQ(at[1], "depart_clock");
  EXPECT_EQ(at[2], "arrive_clock");
  EXPECT_EQ(at[3], "path");
}

TEST(CalendarOutputs, WithoutACalendarNoJsonGetsAClockField) {
  const auto dir = scratch_dir("no_clock");
  const auto file = shift_file(dir, "10h", "", false);
  ASSERT_EQ(
      run_sitesim("run " + file.string() + " -o " + (dir / "out").string() + " --quiet --no-report",
                  dir.string())
          .exit_code,
      0);
  ASSERT_EQ(
      run_sitesim("plan " + file.string() + " --json " + (dir / "plan.json").string(), dir.string())
          .exit_code,
      0);
  const std::string summary = read_file(dir / "out" / "summary.json");
  ASSERT_NE(summary.find("\"makespan\""), std::string::npos);
  EXPECT_EQ(summary.find("_clock"), std::string::npos) << summary;
  const std::string plan = read_file(dir / "plan.json");
  ASSERT_NE(plan.find("\"detour\""), std::string::npos);
  EXPECT_EQ(plan.find("_clock"), std::string::npos) << plan;
}

TEST(CalendarOutputs, CheckAndSweepReadPastTheClockFields) {
  // `expect` on the seconds figures of a calendar run passes; a sweep's
  // records and sweep.csv hold figures only.
  const auto dir = scratch_dir("check_sweep_clock");
  const auto file =
      shift_file(dir, "10h", "expect:\n  makespan: 93600\n  activities.build.finish: 93600\n");
  const auto c = run_sitesim("check " + file.string(), dir.string());
  EXPECT_EQ(c.exit_code, 0) << c.out << c.err;
  const auto s = run_sitesim(
      "sweep " + file.string() + " --set workers.w.speed=1,2 --quiet -o " + (dir / "sw").string(),
      dir.string());
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const std::string table = read_file(dir / "sw" / "sweep.csv");
  EXPECT_NE(table.find("makespan"), std::string::npos) << table;
  EXPECT_EQ(table.find("_clock"), std::string::npos) << table;
  const auto m = run_sitesim("merge " + (dir / "sw").string() + " -o " + (dir / "merged").string(),
                             dir.string());
  EXPECT_EQ(m.exit_code, 0) << m.err;
}

}  // namespace
}  // namespace sitesim::test
