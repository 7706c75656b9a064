#pragma once
/// The site's working calendar (docs/scenario-format.md, `calendar`): which
/// instants of the run are working time. Instants are seconds elapsed since
/// the project start (t = 0, the calendar's start date and time); working
/// hours, breaks and holidays are written in local site time, a fixed offset
/// from UTC (no daylight saving). The three operations below are all the
/// schedule needs to make durations progress in working time only.

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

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
};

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
  /// Local wall-clock time of `t`, ISO 8601 without offset: `2026-03-02T07:00:00`
  /// (fractions of a second are dropped, counting down).
  std::string wall_clock(double t) const;

 private:
  /// Working spans of local day `d` (days since the start date), in elapsed seconds.
  void day_spans(std::int64_t d, std::vector<std::pair<double, double>>& out) const;
  std::int64_t day_of(double t) const;
  /// Most consecutive days without working time (holidays in a row plus a week).
  std::int64_t max_idle_days() const;

  CalendarSpec spec_;
  /// Per weekday (Monday first): the spans with the breaks taken out, and their total.
  std::array<std::vector<DaySpan>, 7> worked_;
  std::array<double, 7> per_day_{};
};

}  // namespace sitesim::activities
