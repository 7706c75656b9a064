#pragma once
/// The site's working calendar (docs/scenario-format.md, `calendar`): which
/// instants of the run are working time. Instants are seconds elapsed since
/// the project start (t = 0, the calendar's start date and time); working
/// hours, breaks and holidays are written in local site time. Without a time
/// zone local time is a fixed offset from UTC (no daylight saving); with one
/// (an IANA name, `Europe/Berlin`, read from the system's tz database through
/// Howard Hinnant's date/tz library) it follows the zone's offset changes, so
/// a 07:00 start stays 07:00 on the wall clock across a change and the day
/// around it is an hour shorter or longer in elapsed time. The operations
/// below are all the schedule needs to make durations progress in working
/// time only.

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace date {
class time_zone;
}

namespace sitesim::activities {

/// A span of a day in seconds from local midnight: [begin, end), 0 <= begin < end <= 86400.
struct DaySpan {
  int begin = 0;
  int end = 0;
};

/// What `calendar:` says, validated by the loader.
struct CalendarSpec {
  /// Local date of t = 0 as days since 1970-01-01, and its second of the day.
  std::int64_t start_day = 0;
  int start_second = 0;
  /// Working spans per weekday, Monday first; sorted, disjoint. Empty: a day off.
  std::array<std::vector<DaySpan>, 7> week;
  /// Taken out of every working day (a lunch break).
  std::vector<DaySpan> breaks;
  /// Local dates that are not worked, as days since 1970-01-01 (sorted, unique).
  std::vector<std::int64_t> holidays;
  /// IANA time zone of the site (`Europe/Berlin`); empty: a fixed offset, no daylight saving.
  std::string time_zone;
};

/// Why `name` is no time zone of the system's tz database ("" when it is one).
std::string time_zone_defect(const std::string& name);

/// Why the local start of `spec` (in its `time_zone`) names no single instant
/// ("" when it does): a wall-clock time skipped or repeated by a change of
/// offset. Only for a spec whose `time_zone` has no defect.
std::string start_defect(const CalendarSpec& spec);

class WorkingCalendar {
 public:
  /// `spec.week` must hold some working time that `breaks` leave (the loader checks).
  explicit WorkingCalendar(CalendarSpec spec);

  const CalendarSpec& spec() const { return spec_; }
  /// The first working instant at or after `t`.
  double next_working(double t) const;
  /// True when `t` lies in working time (a span's end is not in it).
  bool is_working(double t) const { return next_working(t) == t; }
  /// The instant at which `work` seconds of working time starting at `t` are
  /// done: `t` itself for no work; else the work ends inside a span, or at
  /// its end (never at the next span's start).
  double add_working(double t, double work) const;
  /// Working seconds inside [a, b] (0 when b <= a).
  double working_between(double a, double b) const;
  /// For a working instant `t`: the end of the working span that holds it.
  double span_end(double t) const;
  /// Local wall-clock time of `t`, ISO 8601: without a time zone no offset
  /// (`2026-03-02T07:00:00`), with one the zone's offset at `t`
  /// (`2026-03-30T07:00:00+02:00`); fractions of a second are dropped, counting down.
  std::string wall_clock(double t) const;

 private:
  /// Working spans of local day `d` (days since the start date), in elapsed seconds.
  void day_spans(std::int64_t d, std::vector<std::pair<double, double>>& out) const;
  std::int64_t day_of(double t) const;
  /// Local seconds of `t` counted from local midnight of the start date.
  double local_of(double t) const;
  /// The elapsed instant of local second `r` counted from local midnight of
  /// the start date; a local time skipped by a change of offset maps to the
  /// change, one repeated by it to its first occurrence (so the map never
  /// decreases and a day's spans stay ordered and disjoint).
  double elapsed_of_local(std::int64_t r) const;
  /// UTC offset in seconds at elapsed `t` (0 without a time zone).
  std::int64_t offset_at(double t) const;
  /// Most consecutive days without working time (holidays in a row plus a week).
  std::int64_t max_idle_days() const;

  CalendarSpec spec_;
  /// The zone (null without `time_zone`), the UTC second of t = 0 and the
  /// local second, from the Unix epoch, of the start date's midnight.
  const date::time_zone* zone_ = nullptr;
  std::int64_t utc0_ = 0;
  std::int64_t midnight0_ = 0;
  /// Per weekday (Monday first): the spans with the breaks taken out, and their total.
  std::array<std::vector<DaySpan>, 7> worked_;
  std::array<double, 7> per_day_{};
};

}  // namespace sitesim::activities
