#include "sitesim/activities/working_calendar.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace sitesim::activities {
namespace {

constexpr double kDay = 86400.0;

// 0 = Monday ... 6 = Sunday, of a date given as days since 1970-01-01.
int weekday_index(std::int64_t days) {
  const std::chrono::weekday w{std::chrono::sys_days{std::chrono::days{days}}};
  return static_cast<int>(w.iso_encoding()) - 1;
}

// `spans` minus `cuts`, both sorted and disjoint.
std::vector<DaySpan> subtract(const std::vector<DaySpan>& spans, const std::vector<DaySpan>& cuts) {
  std::vector<DaySpan> out;
  for (DaySpan s : spans) {
    int at = s.begin;
    for (const DaySpan& c : cuts) {
      if (c.end <= at || c.begin >= s.end) continue;
      if (c.begin > at) out.push_back({at, c.begin});
      at = std::max(at, c.end);
    }
    if (at < s.end) out.push_back({at, s.end});
  }
  return out;
}

}  // namespace

WorkingCalendar::WorkingCalendar(CalendarSpec spec) : spec_(std::move(spec)) {
  for (std::size_t w = 0; w < 7; ++w) {
    worked_[w] = subtract(spec_.week[w], spec_.breaks);
    for (const DaySpan& s : worked_[w]) per_day_[w] += s.end - s.begin;
  }
}

std::int64_t WorkingCalendar::day_of(double t) const {
  return static_cast<std::int64_t>(std::floor((t + spec_.start_second) / kDay));
}

std::int64_t WorkingCalendar::max_idle_days() const {
  return static_cast<std::int64_t>(spec_.holidays.size()) + 8;
}

void WorkingCalendar::day_spans(std::int64_t d, std::vector<std::pair<double, double>>& out) const {
  out.clear();
  const std::int64_t date = spec_.start_day + d;
  if (std::binary_search(spec_.holidays.begin(), spec_.holidays.end(), date)) return;
  const double base = static_cast<double>(d) * kDay - spec_.start_second;
  for (const DaySpan& s : worked_[static_cast<std::size_t>(weekday_index(date))])
    out.emplace_back(base + s.begin, base + s.end);
}

double WorkingCalendar::next_working(double t) const {
  std::vector<std::pair<double, double>> spans;
  const std::int64_t first = day_of(t);
  for (std::int64_t d = first; d <= first + max_idle_days(); ++d) {
    day_spans(d, spans);
    for (const auto& [a, b] : spans)
      if (b > t) return std::max(a, t);
  }
  return t;  // unreachable: the loader rejects a calendar without working time
}

double WorkingCalendar::span_end(double t) const {
  std::vector<std::pair<double, double>> spans;
  const std::int64_t first = day_of(t);
  for (std::int64_t d = first; d <= first + max_idle_days(); ++d) {
    day_spans(d, spans);
    for (const auto& [a, b] : spans)
      if (b > t) return b;
  }
  return t;
}

double WorkingCalendar::add_working(double t, double work) const {
  if (!(work > 0.0)) return t;
  std::vector<std::pair<double, double>> spans;
  double left = work;
  std::int64_t idle = 0;
  for (std::int64_t d = day_of(t);; ++d) {
    day_spans(d, spans);
    idle = spans.empty() ? idle + 1 : 0;
    if (idle > max_idle_days()) return t;  // unreachable (see next_working)
    for (const auto& [a, b] : spans) {
      if (b <= t) continue;
      const double from = std::max(a, t);
      if (left <= b - from) return from + left;
      left -= b - from;
    }
  }
}

double WorkingCalendar::working_between(double a, double b) const {
  if (!(b > a)) return 0.0;
  std::vector<std::pair<double, double>> spans;
  double sum = 0.0;
  const std::int64_t last = day_of(b);
  for (std::int64_t d = day_of(a); d <= last; ++d) {
    day_spans(d, spans);
    for (const auto& [x, y] : spans) sum += std::max(0.0, std::min(y, b) - std::max(x, a));
  }
  return sum;
}

std::string WorkingCalendar::wall_clock(double t) const {
  const double local = std::floor(t + spec_.start_second);
  const auto day = static_cast<std::int64_t>(std::floor(local / kDay));
  const auto sod = static_cast<std::int64_t>(local - static_cast<double>(day) * kDay);
  const std::chrono::year_month_day ymd{std::chrono::sys_days{std::chrono::days{spec_.start_day + day}}};
  char buf[48];
  std::snprintf(buf, sizeof buf, "%04d-%02u-%02uT%02d:%02d:%02d", static_cast<int>(ymd.year()),
                static_cast<unsigned>(ymd.month()), static_cast<unsigned>(ymd.day()), static_cast<int>(sod / 3600),
                static_cast<int>(sod / 60 % 60), static_cast<int>(sod % 60));
  return buf;
}

}  // namespace sitesim::activities
