#include "sitesim/activities/working_calendar.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <date/tz.h>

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

const date::time_zone* find_zone(const std::string& name) {
  // date throws for a name missing from the database (and when it cannot read one).
  try {
    return date::locate_zone(name);
  } catch (const std::exception&) {
    return nullptr;
  }
}

date::local_seconds local_start(const CalendarSpec& spec) {
  return date::local_seconds{std::chrono::seconds{spec.start_day * 86400 + spec.start_second}};
}

}  // namespace

std::string time_zone_defect(const std::string& name) {
  if (find_zone(name)) return {};
  return "unknown time zone '" + name +
         "': give an IANA name of the system's tz database (/usr/share/zoneinfo), such as "
         "'Europe/Berlin' or 'UTC'";
}

std::string start_defect(const CalendarSpec& spec) {
  const date::time_zone* z = find_zone(spec.time_zone);
  if (!z) return time_zone_defect(spec.time_zone);
  const date::local_info i = z->get_info(local_start(spec));
  if (i.result == date::local_info::nonexistent)
    return "the local time does not exist in " + spec.time_zone +
           " (the clocks skip it as the offset changes)";
  if (i.result == date::local_info::ambiguous)
    return "the local time occurs twice in " + spec.time_zone +
           " (the clocks repeat it as the offset changes)";
  return {};
}

WorkingCalendar::WorkingCalendar(CalendarSpec spec) : spec_(std::move(spec)) {
  midnight0_ = spec_.start_day * 86400;
  if (!spec_.time_zone.empty()) {
    zone_ = find_zone(spec_.time_zone);
    if (!zone_) throw std::invalid_argument(time_zone_defect(spec_.time_zone));
    utc0_ = zone_->to_sys(local_start(spec_), date::choose::earliest).time_since_epoch().count();
  } else {
    utc0_ = midnight0_ + spec_.start_second;  // UTC taken as local time: a fixed offset
  }
  for (std::size_t w = 0; w < 7; ++w) {
    worked_[w] = subtract(spec_.week[w], spec_.breaks);
    for (const DaySpan& s : worked_[w]) per_day_[w] += s.end - s.begin;
  }
}

std::int64_t WorkingCalendar::offset_at(double t) const {
  if (!zone_) return 0;
  const date::sys_seconds at{
      std::chrono::seconds{utc0_ + static_cast<std::int64_t>(std::floor(t))}};
  return zone_->get_info(at).offset.count();
}

double WorkingCalendar::local_of(double t) const {
  // Integers first (they are exact), the fraction of `t` last.
  if (!zone_) return t + spec_.start_second;
  return t + static_cast<double>(utc0_ + offset_at(t) - midnight0_);
}

double WorkingCalendar::elapsed_of_local(std::int64_t r) const {
  if (!zone_) return static_cast<double>(r - spec_.start_second);
  const date::local_seconds l{std::chrono::seconds{midnight0_ + r}};
  // earliest: a repeated local time is its first occurrence; a skipped one
  // (nonexistent) maps to the instant of the change with either choice.
  return static_cast<double>(zone_->to_sys(l, date::choose::earliest).time_since_epoch().count() -
                             utc0_);
}

std::int64_t WorkingCalendar::day_of(double t) const {
  return static_cast<std::int64_t>(std::floor(local_of(t) / kDay));
}

std::int64_t WorkingCalendar::max_idle_days() const {
  return static_cast<std::int64_t>(spec_.holidays.size()) + 8;
}

void WorkingCalendar::day_spans(std::int64_t d, std::vector<std::pair<double, double>>& out) const {
  out.clear();
  const std::int64_t date = spec_.start_day + d;
  if (std::binary_search(spec_.holidays.begin(), spec_.holidays.end(), date)) return;
  const std::int64_t base = d * 86400;
  for (const DaySpan& s : worked_[static_cast<std::size_t>(weekday_index(date))]) {
    const double a = elapsed_of_local(base + s.begin), b = elapsed_of_local(base + s.end);
    if (b > a) out.emplace_back(a, b);  // a span inside a skipped hour is empty
  }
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
  const double local = std::floor(local_of(t));
  const auto day = static_cast<std::int64_t>(std::floor(local / kDay));
  const auto sod = static_cast<std::int64_t>(local - static_cast<double>(day) * kDay);
  const std::chrono::year_month_day ymd{
      std::chrono::sys_days{std::chrono::days{spec_.start_day + day}}};
  char buf[48];
  std::snprintf(buf, sizeof buf, "%04d-%02u-%02uT%02d:%02d:%02d", static_cast<int>(ymd.year()),
                static_cast<unsigned>(ymd.month()), static_cast<unsigned>(ymd.day()),
                static_cast<int>(sod / 3600), static_cast<int>(sod / 60 % 60),
                static_cast<int>(sod % 60));
  if (!zone_) return buf;
  const std::int64_t off = offset_at(t), mag = off < 0 ? -off : off;
  char zone[16];
  std::snprintf(zone, sizeof zone, "%c%02d:%02d", off < 0 ? '-' : '+', static_cast<int>(mag / 3600),
                static_cast<int>(mag / 60 % 60));
  return buf + std::string(zone);
}

}  // namespace sitesim::activities
