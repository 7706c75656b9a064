// The working calendar's arithmetic against closed forms and against a
// brute-force walk, minute by minute, over random calendars.
#include "sitesim/activities/working_calendar.h"

#include <gtest/gtest.h>

#include <chrono>
#include <random>

namespace sitesim::activities {
namespace {

using std::chrono::days;
using std::chrono::sys_days;

std::int64_t date(int y, unsigned m, unsigned d) {
  return sys_days{std::chrono::year{y} / std::chrono::month{m} / std::chrono::day{d}}
      .time_since_epoch()
      .count();
}

constexpr int H = 3600;

// Mon-Fri 08:00-17:00 with a 12:00-13:00 lunch: 8 working hours a day.
CalendarSpec office_week(int start_hour) {
  CalendarSpec s;
  s.start_day = date(2026, 3, 2);  // a Monday
  s.start_second = start_hour * H;
  for (int w = 0; w < 5; ++w) s.week[static_cast<std::size_t>(w)] = {{8 * H, 17 * H}};
  s.breaks = {{12 * H, 13 * H}};
  return s;
}

TEST(WorkingCalendar, FortyHoursOfEightHourDaysEndFridayAtFive) {
  const WorkingCalendar cal(office_week(8));
  const double end = cal.add_working(0.0, 40.0 * H);
  // Mon 08:00 + 4 days + 9 h: Friday 17:00 (the lunch hours are not worked).
  EXPECT_EQ(end, 4 * 86400.0 + 9 * H);
  EXPECT_EQ(cal.wall_clock(end), "2026-03-06T17:00:00");
  EXPECT_EQ(cal.working_between(0.0, end), 40.0 * H);
}

TEST(WorkingCalendar, AHolidayPushesTheEndToTheNextWorkingDay) {
  CalendarSpec s = office_week(8);
  s.holidays = {date(2026, 3, 4)};  // Wednesday off
  const WorkingCalendar cal(std::move(s));
  const double end = cal.add_working(0.0, 40.0 * H);
  EXPECT_EQ(cal.wall_clock(end), "2026-03-09T17:00:00");  // the Monday after
  EXPECT_EQ(end, 7 * 86400.0 + 9 * H);
}

TEST(WorkingCalendar, WorkStartedAtNightBeginsWithTheShift) {
  const WorkingCalendar cal(office_week(0));  // t = 0 is Monday 00:00
  EXPECT_EQ(cal.next_working(0.0), 8.0 * H);
  EXPECT_EQ(cal.add_working(0.0, 1.0 * H), 9.0 * H);
  // Four morning hours end at the lunch break, not after it.
  EXPECT_EQ(cal.add_working(0.0, 4.0 * H), 12.0 * H);
  EXPECT_EQ(cal.add_working(0.0, 4.5 * H), 13.5 * H);
  EXPECT_FALSE(cal.is_working(12.0 * H));
  EXPECT_TRUE(cal.is_working(13.0 * H));
  EXPECT_EQ(cal.span_end(9.0 * H), 12.0 * H);
  // Friday 16:00 + 2 h: 1 h on Friday, 1 h from Monday 08:00.
  const double fri16 = 4 * 86400.0 + 16 * H;
  EXPECT_EQ(cal.add_working(fri16, 2.0 * H), 7 * 86400.0 + 9 * H);
  EXPECT_EQ(cal.next_working(4 * 86400.0 + 17 * H), 7 * 86400.0 + 8 * H);
  EXPECT_EQ(cal.wall_clock(86400.0 + 61.5), "2026-03-03T00:01:01");
}

// --- brute force -----------------------------------------------------------

// Minute m of the run is worked: its local date is no holiday and its minute
// of the day lies in one of its weekday's spans and in no break.
bool brute_working(const CalendarSpec& s, std::int64_t m) {
  const std::int64_t local = m + s.start_second / 60;
  const std::int64_t day = local >= 0 ? local / 1440 : -((-local + 1439) / 1440);
  const std::int64_t minute = local - day * 1440;
  const std::int64_t d = s.start_day + day;
  for (std::int64_t h : s.holidays)
    if (h == d) return false;
  const std::chrono::weekday wd{sys_days{days{d}}};
  const auto& spans = s.week[wd.iso_encoding() - 1];
  const int sec = static_cast<int>(minute * 60);
  bool in = false;
  for (const DaySpan& x : spans) in = in || (x.begin <= sec && sec < x.end);
  for (const DaySpan& x : s.breaks) in = in && !(x.begin <= sec && sec < x.end);
  return in;
}

int rand_minute(std::mt19937_64& g, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(g);
}

CalendarSpec random_spec(std::mt19937_64& g) {
  CalendarSpec s;
  s.start_day = date(2026, 1, 1) + rand_minute(g, 0, 400);
  s.start_second = rand_minute(g, 0, 1439) * 60;
  bool any = false;
  while (!any) {
    for (auto& day : s.week) {
      day.clear();
      if (rand_minute(g, 0, 3) == 0) continue;  // a day off
      int at = rand_minute(g, 0, 600);
      const int n = rand_minute(g, 1, 3);
      for (int k = 0; k < n && at < 1440; ++k) {
        const int end = std::min(1440, at + rand_minute(g, 1, 500));
        day.push_back({at * 60, end * 60});
        at = end + rand_minute(g, 1, 120);
      }
      any = true;
    }
    s.breaks.clear();
    if (rand_minute(g, 0, 1)) {
      const int b = rand_minute(g, 600, 800);
      s.breaks.push_back({b * 60, (b + rand_minute(g, 1, 90)) * 60});
    }
    // Breaks could take every span away; the loader rejects that, so do the oracle.
    bool left = false;
    for (std::int64_t m = 0; m < 7 * 1440 && !left; ++m)
      left = brute_working({s.start_day, 0, s.week, s.breaks, {}, {}}, m);
    any = left;
  }
  for (int k = rand_minute(g, 0, 6); k > 0; --k)
    s.holidays.push_back(s.start_day + rand_minute(g, -2, 40));
  std::sort(s.holidays.begin(), s.holidays.end());
  s.holidays.erase(std::unique(s.holidays.begin(), s.holidays.end()), s.holidays.end());
  return s;
}

TEST(WorkingCalendar, AgreesWithAMinuteByMinuteWalkOnRandomCalendars) {
  std::mt19937_64 g(20260302);
  constexpr std::int64_t kMinutes = 80 * 1440;
  for (int c = 0; c < 60; ++c) {
    const CalendarSpec spec = random_spec(g);
    const WorkingCalendar cal(spec);
    std::vector<char> worked(kMinutes);
    for (std::int64_t m = 0; m < kMinutes; ++m)
      worked[static_cast<std::size_t>(m)] = brute_working(spec, m);
    for (int q = 0; q < 40; ++q) {
      const std::int64_t m0 = rand_minute(g, 0, 30 * 1440);
      const double t0 = 60.0 * static_cast<double>(m0);
      // next_working: the first worked minute at or after m0.
      std::int64_t m = m0;
      while (!worked[static_cast<std::size_t>(m)]) ++m;
      ASSERT_EQ(cal.next_working(t0), 60.0 * static_cast<double>(m))
          << "calendar " << c << " t " << t0;
      ASSERT_EQ(cal.is_working(t0), m == m0);
      // add_working of k minutes: walk until k worked minutes are counted.
      const int k = rand_minute(g, 1, 4000);
      std::int64_t end = m0;
      for (int done = 0; done < k; ++end) done += worked[static_cast<std::size_t>(end)];
      ASSERT_EQ(cal.add_working(t0, 60.0 * k), 60.0 * static_cast<double>(end))
          << "calendar " << c << " t " << t0;
      // working_between over a random window: the worked minutes inside it.
      const std::int64_t m1 = m0 + rand_minute(g, 0, 20 * 1440);
      double sum = 0.0;
      for (std::int64_t x = m0; x < m1; ++x)
        sum += worked[static_cast<std::size_t>(x)] ? 60.0 : 0.0;
      ASSERT_EQ(cal.working_between(t0, 60.0 * static_cast<double>(m1)), sum) << "calendar " << c;
      // Round trip: the work added and counted back.
      ASSERT_EQ(cal.working_between(t0, cal.add_working(t0, 60.0 * k)), 60.0 * k);
      // Half a minute in: a fraction of a minute of work in a worked minute.
      if (worked[static_cast<std::size_t>(m0)]) {
        ASSERT_EQ(cal.add_working(t0, 30.0), t0 + 30.0);
      }
    }
  }
}

// --- time zones ----------------------------------------------------------
// Europe/Berlin in 2026: summer time (+02:00) from Sunday 29 March 01:00 UTC
// (02:00 local jumps to 03:00) to Sunday 25 October 01:00 UTC (03:00 local
// falls back to 02:00); +01:00 otherwise (the EU rule, written out by hand
// below as the oracle, independent of the tz database).

CalendarSpec berlin_office(std::int64_t day, int start_hour) {
  CalendarSpec s = office_week(start_hour);
  s.start_day = day;
  s.week = {};
  for (int w = 0; w < 5; ++w) s.week[static_cast<std::size_t>(w)] = {{7 * H, 16 * H}};
  s.time_zone = "Europe/Berlin";
  return s;
}

TEST(WorkingCalendarZone, SpringForwardShortensTheWeekendNotTheWorkingDay) {
  // Friday 27 March 07:00 (+01:00) + 16 h: Friday's 8 h, then Monday 30 March
  // 07:00-16:00 (+02:00). Elapsed: Fri 06:00 UTC to Mon 14:00 UTC = 3 d 8 h,
  // one hour less than without the zone.
  const WorkingCalendar cal(berlin_office(date(2026, 3, 27), 7));
  const double end = cal.add_working(0.0, 16.0 * H);
  EXPECT_EQ(end, 3 * 86400.0 + 8 * H);
  EXPECT_EQ(cal.wall_clock(0.0), "2026-03-27T07:00:00+01:00");
  EXPECT_EQ(cal.wall_clock(end), "2026-03-30T16:00:00+02:00");
  EXPECT_EQ(cal.next_working(9.0 * H),
            3 * 86400.0 - 1.0 * H);  // Fri 16:00 -> Mon 07:00 (05:00 UTC)
  CalendarSpec fixed = berlin_office(date(2026, 3, 27), 7);
  fixed.time_zone.clear();
  const WorkingCalendar plain(fixed);
  EXPECT_EQ(plain.add_working(0.0, 16.0 * H), 3 * 86400.0 + 9 * H);
  EXPECT_EQ(plain.wall_clock(3 * 86400.0 + 9 * H), "2026-03-30T16:00:00");
}

TEST(WorkingCalendarZone, FallBackLengthensTheWeekend) {
  // Friday 23 October 07:00 (+02:00, 05:00 UTC) + 16 h ends Monday 26 October
  // 16:00 (+01:00, 15:00 UTC): 3 d 10 h elapsed.
  const WorkingCalendar cal(berlin_office(date(2026, 10, 23), 7));
  const double end = cal.add_working(0.0, 16.0 * H);
  EXPECT_EQ(end, 3 * 86400.0 + 10 * H);
  EXPECT_EQ(cal.wall_clock(end), "2026-10-26T16:00:00+01:00");
  EXPECT_EQ(cal.working_between(0.0, end), 16.0 * H);
}

TEST(WorkingCalendarZone, ADayAcrossAChangeIsItsLocalHours) {
  // Round the clock from Saturday 00:00: Sunday 29 March lasts 23 h, Sunday
  // 25 October 25 h; a night shift 00:00-06:00 on 25 October works 7 h.
  CalendarSpec s;
  s.start_day = date(2026, 3, 28);
  s.time_zone = "Europe/Berlin";
  for (auto& d : s.week) d = {{0, 24 * H}};
  const WorkingCalendar spring(s);
  EXPECT_EQ(spring.wall_clock(86400.0 + 2 * H - 1), "2026-03-29T01:59:59+01:00");
  EXPECT_EQ(spring.wall_clock(86400.0 + 2 * H), "2026-03-29T03:00:00+02:00");
  EXPECT_EQ(spring.wall_clock(86400.0 + 23 * H), "2026-03-30T00:00:00+02:00");
  EXPECT_EQ(spring.add_working(0.0, 72.0 * H), 72.0 * H);  // all of it is working time
  s.start_day = date(2026, 10, 25);
  for (auto& d : s.week) d = {};
  s.week[6] = {{0, 6 * H}};  // Sunday
  const WorkingCalendar night(s);
  EXPECT_EQ(night.working_between(0.0, 86400.0), 7.0 * H);
  EXPECT_EQ(night.span_end(0.0), 7.0 * H);
  EXPECT_EQ(night.wall_clock(2 * H), "2026-10-25T02:00:00+02:00");
  EXPECT_EQ(night.wall_clock(3 * H), "2026-10-25T02:00:00+01:00");  // the hour again
  // A span inside the skipped hour is no working time at all.
  s.start_day = date(2026, 3, 29);
  s.week[6] = {{2 * H + 600, 2 * H + 2400}, {4 * H, 5 * H}};
  const WorkingCalendar skipped(s);
  EXPECT_EQ(skipped.working_between(0.0, 86400.0), 1.0 * H);
  EXPECT_EQ(skipped.next_working(0.0),
            3.0 * H);  // 04:00 +02:00 is 02:00 UTC, 3 h after 00:00 +01:00
}

TEST(WorkingCalendarZone, DefectsNameTheZoneOrTheStart) {
  EXPECT_EQ(time_zone_defect("Europe/Berlin"), "");
  EXPECT_EQ(time_zone_defect("UTC"), "");
  EXPECT_NE(time_zone_defect("Mars/Olympus_Mons"), "");
  EXPECT_NE(time_zone_defect("europe/berlin"), "");  // names are case-sensitive
  CalendarSpec s = berlin_office(date(2026, 3, 29), 2);
  s.start_second = 2 * H + 30 * 60;
  EXPECT_NE(start_defect(s).find("does not exist"), std::string::npos);
  s.start_day = date(2026, 10, 25);
  EXPECT_NE(start_defect(s).find("occurs twice"), std::string::npos);
  s.start_second = 7 * H;
  EXPECT_EQ(start_defect(s), "");
}

// UTC offset in Berlin at UTC second `u` of 2026 or 2027 (the EU rule).
std::int64_t eu_offset(std::int64_t u) {
  using namespace std::chrono;
  const year y = year_month_day{floor<days>(sys_seconds{seconds{u}})}.year();
  const auto change = [&](month m) {
    return (sys_days{year_month_weekday_last{y, m, weekday_last{Sunday}}}
                .time_since_epoch()
                .count()) *
               86400 +
           3600;
  };
  return u >= change(March) && u < change(October) ? 2 * H : H;
}

// Minute m of the run is worked under the zone: its local time (from the
// hand rule) falls in a span of its local date's weekday and in no break.
bool brute_zone_working(const CalendarSpec& s, std::int64_t utc0, std::int64_t m) {
  const std::int64_t u = utc0 + 60 * m;
  const std::int64_t local = u + eu_offset(u);
  const std::int64_t d = local >= 0 ? local / 86400 : -((-local + 86399) / 86400);
  const int sec = static_cast<int>(local - d * 86400);
  for (std::int64_t h : s.holidays)
    if (h == d) return false;
  const std::chrono::weekday wd{sys_days{days{d}}};
  bool in = false;
  for (const DaySpan& x : s.week[wd.iso_encoding() - 1]) in = in || (x.begin <= sec && sec < x.end);
  for (const DaySpan& x : s.breaks) in = in && !(x.begin <= sec && sec < x.end);
  return in;
}

// No span or break edge, and no start, between 02:00 and 03:00, where a
// local time is skipped or repeated: there "in a span" and "between its
// ends" part (docs/scenario-format.md, section 9.7 says the ends rule).
bool clear_of_changes(const CalendarSpec& s) {
  const auto bad = [](int x) { return x >= 2 * H && x < 3 * H; };
  if (bad(s.start_second)) return false;
  for (const auto& day : s.week)
    for (const DaySpan& x : day)
      if (bad(x.begin) || bad(x.end)) return false;
  for (const DaySpan& x : s.breaks)
    if (bad(x.begin) || bad(x.end)) return false;
  return true;
}

TEST(WorkingCalendarZone, AgreesWithAMinuteByMinuteWalkAcrossChanges) {
  std::mt19937_64 g(20261025);
  constexpr std::int64_t kMinutes = 50 * 1440;
  int checked = 0;
  for (int c = 0; c < 60; ++c) {
    CalendarSpec spec = random_spec(g);
    if (!clear_of_changes(spec)) continue;
    // Start within 3 weeks before a change, so that the walk crosses it.
    spec.start_day = (c % 2 ? date(2026, 3, 29) : date(2026, 10, 25)) - rand_minute(g, 0, 21);
    for (auto& h : spec.holidays) h = spec.start_day + rand_minute(g, -2, 40);
    std::sort(spec.holidays.begin(), spec.holidays.end());
    spec.holidays.erase(std::unique(spec.holidays.begin(), spec.holidays.end()),
                        spec.holidays.end());
    spec.time_zone = "Europe/Berlin";
    const std::int64_t local0 = spec.start_day * 86400 + spec.start_second;
    const std::int64_t utc0 = eu_offset(local0 - H) == H ? local0 - H : local0 - 2 * H;
    const WorkingCalendar cal(spec);
    std::vector<char> worked(kMinutes);
    bool any = false;
    for (std::int64_t m = 0; m < kMinutes; ++m)
      any |= worked[static_cast<std::size_t>(m)] = brute_zone_working(spec, utc0, m);
    if (!any) continue;
    ++checked;
    for (int q = 0; q < 40; ++q) {
      const std::int64_t m0 = rand_minute(g, 0, 25 * 1440);
      const double t0 = 60.0 * static_cast<double>(m0);
      std::int64_t m = m0;
      while (!worked[static_cast<std::size_t>(m)]) ++m;
      ASSERT_EQ(cal.next_working(t0), 60.0 * static_cast<double>(m))
          << "calendar " << c << " t " << t0;
      const int k = rand_minute(g, 1, 3000);
      std::int64_t end = m0;
      for (int done = 0; done < k; ++end) done += worked[static_cast<std::size_t>(end)];
      ASSERT_EQ(cal.add_working(t0, 60.0 * k), 60.0 * static_cast<double>(end))
          << "calendar " << c << " t " << t0;
      const std::int64_t m1 = m0 + rand_minute(g, 0, 20 * 1440);
      double sum = 0.0;
      for (std::int64_t x = m0; x < m1; ++x)
        sum += worked[static_cast<std::size_t>(x)] ? 60.0 : 0.0;
      ASSERT_EQ(cal.working_between(t0, 60.0 * static_cast<double>(m1)), sum) << "calendar " << c;
      // The wall clock's offset is the hand rule's.
      const std::int64_t off = eu_offset(utc0 + 60 * m0);
      ASSERT_EQ(cal.wall_clock(t0).substr(19), off == H ? "+01:00" : "+02:00");
    }
  }
  EXPECT_GT(checked, 20);
}

}  // namespace
}  // namespace sitesim::activities
