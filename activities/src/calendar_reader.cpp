// `calendar:` (docs/scenario-format.md, Calendar): the start date and time,
// working hours per weekday, breaks and holidays, and the `calendar: none`
// opt-out of activities, equipment and fleets.
#include "scenario_parser.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace sitesim::activities::detail {
namespace {

constexpr const char* kWeekdays[7] = {"mon", "tue", "wed", "thu", "fri", "sat", "sun"};

bool digits(const std::string& s, std::size_t at, std::size_t n) {
  if (at + n > s.size()) return false;
  for (std::size_t i = at; i < at + n; ++i)
    if (s[i] < '0' || s[i] > '9') return false;
  return true;
}
int number_at(const std::string& s, std::size_t at, std::size_t n) {
  return std::stoi(s.substr(at, n));
}

// `YYYY-MM-DD` as days since 1970-01-01; none when malformed or no such date.
std::optional<std::int64_t> parse_date(const std::string& s) {
  if (s.size() != 10 || !digits(s, 0, 4) || s[4] != '-' || !digits(s, 5, 2) || s[7] != '-' ||
      !digits(s, 8, 2))
    return std::nullopt;
  const std::chrono::year_month_day ymd{
      std::chrono::year{number_at(s, 0, 4)},
      std::chrono::month{static_cast<unsigned>(number_at(s, 5, 2))},
      std::chrono::day{static_cast<unsigned>(number_at(s, 8, 2))}};
  if (!ymd.ok()) return std::nullopt;
  return std::chrono::sys_days{ymd}.time_since_epoch().count();
}

// `HH:MM` or `HH:MM:SS` as seconds from midnight, up to 24:00 when `end`.
std::optional<int> parse_clock(const std::string& s, bool end) {
  if (!(s.size() == 5 || s.size() == 8) || !digits(s, 0, 2) || s[2] != ':' || !digits(s, 3, 2))
    return std::nullopt;
  if (s.size() == 8 && (s[5] != ':' || !digits(s, 6, 2))) return std::nullopt;
  const int h = number_at(s, 0, 2), m = number_at(s, 3, 2),
            sec = s.size() == 8 ? number_at(s, 6, 2) : 0;
  if (m > 59 || sec > 59) return std::nullopt;
  const int v = h * 3600 + m * 60 + sec;
  if (v > 86400 || (v == 86400 && !end)) return std::nullopt;
  return v;
}

std::string clock_text(int s) {
  char buf[16];
  if (s % 60)
    std::snprintf(buf, sizeof buf, "%02d:%02d:%02d", s / 3600, s / 60 % 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%02d:%02d", s / 3600, s / 60 % 60);
  return buf;
}

}  // namespace

std::optional<DaySpan> ScenarioParser::day_span(const Field& f) {
  const std::string shape = "expected a span 'HH:MM-HH:MM' (24:00 may end it)";
  if (!f.node.IsScalar()) {
    r_.diags().error(f.blame(), f.path, shape + ", found " + describe(f.node));
    return std::nullopt;
  }
  const std::string& s = f.node.Scalar();
  const auto dash = s.find('-');
  const auto a = dash == std::string::npos ? std::nullopt : parse_clock(s.substr(0, dash), false);
  const auto b = dash == std::string::npos ? std::nullopt : parse_clock(s.substr(dash + 1), true);
  if (!a || !b) {
    r_.diags().error(f.node, f.path, shape + ", found " + describe(f.node));
    return std::nullopt;
  }
  if (*b <= *a) {
    r_.diags().error(
        f.node, f.path,
        "a span must end after it starts on the same day (got " + s +
            "); a shift across midnight is two spans: one to 24:00, one from 00:00 the next day");
    return std::nullopt;
  }
  return DaySpan{*a, *b};
}

std::optional<std::vector<DaySpan>> ScenarioParser::day_spans(const Field& f, bool allow_off) {
  std::vector<DaySpan> out;
  if (allow_off && f.node.IsScalar() && f.node.Scalar() == "off") return out;
  bool ok = true;
  if (f.node.IsSequence()) {
    for (std::size_t i = 0; i < f.node.size(); ++i) {
      if (auto s = day_span(r_.item(f, i)))
        out.push_back(*s);
      else
        ok = false;
    }
  } else if (auto s = day_span(f)) {
    out.push_back(*s);
  } else {
    return std::nullopt;
  }
  if (!ok) return std::nullopt;
  std::vector<DaySpan> sorted = out;
  std::sort(sorted.begin(), sorted.end(), [](DaySpan x, DaySpan y) { return x.begin < y.begin; });
  for (std::size_t i = 1; i < sorted.size(); ++i) {
    if (sorted[i].begin < sorted[i - 1].end) {
      r_.diags().error(f.node, f.path,
                       "spans overlap: " + clock_text(sorted[i - 1].begin) + "-" +
                           clock_text(sorted[i - 1].end) + " and " + clock_text(sorted[i].begin) +
                           "-" + clock_text(sorted[i].end));
      return std::nullopt;
    }
  }
  return sorted;
}

void ScenarioParser::calendar(const Field& f) {
  if (!r_.expect_map(f, "calendar")) return;
  CalendarSpec spec;
  bool ok = true;
  const Field start = r_.child(f, "start");
  if (r_.require(start)) {
    const std::string s = start.node.IsScalar() ? start.node.Scalar() : std::string();
    // `YYYY-MM-DD`, `YYYY-MM-DD HH:MM[:SS]` or with a `T` between.
    const auto day = parse_date(s.substr(0, 10));
    const auto sod = s.size() == 10 ? std::optional<int>(0)
                     : s.size() > 11 && (s[10] == ' ' || s[10] == 'T')
                         ? parse_clock(s.substr(11), false)
                         : std::nullopt;
    if (day && sod) {
      spec.start_day = *day;
      spec.start_second = *sod;
    } else {
      r_.diags().error(start.blame(), start.path,
                       "expected a local date and time 'YYYY-MM-DD HH:MM' (a real date), found " +
                           describe(start.node));
      ok = false;
    }
  }
  const Field zone = r_.child(f, "time_zone");
  bool zone_ok = true;
  if (zone.present()) {
    if (auto name = r_.string(zone)) {
      if (const std::string why = time_zone_defect(*name); !why.empty()) {
        r_.diags().error(zone.node, zone.path, why);
        zone_ok = false;
      } else {
        spec.time_zone = *name;
      }
    } else {
      zone_ok = false;
    }
    ok = ok && zone_ok;
  }
  // A start the zone's clocks skip or repeat names no single instant t = 0.
  if (ok && !spec.time_zone.empty()) {
    if (const std::string why = start_defect(spec); !why.empty()) {
      r_.diags().error(start.node, start.path,
                       why + " (got " + start.node.Scalar() + "); start at another time");
      ok = false;
    }
  }
  const Field hours = r_.child(f, "hours");
  if (r_.require(hours) && r_.expect_map(hours, "calendar.hours")) {
    // A misspelt day (reported by expect_map) is no day off: judge no working time then.
    for (const auto& kv : hours.node)
      if (!kv.first.IsScalar() || std::find(std::begin(kWeekdays), std::end(kWeekdays),
                                            kv.first.Scalar()) == std::end(kWeekdays))
        ok = false;
    for (std::size_t w = 0; w < 7; ++w) {
      const Field d = r_.child(hours, kWeekdays[w]);
      if (!d.present()) continue;
      if (auto spans = day_spans(d, true))
        spec.week[w] = *spans;
      else
        ok = false;
    }
  } else {
    ok = false;
  }
  if (const Field b = r_.child(f, "breaks"); b.present()) {
    if (auto spans = day_spans(b, false))
      spec.breaks = *spans;
    else
      ok = false;
  }
  if (const Field h = r_.child(f, "holidays"); h.present() && r_.expect_sequence(h)) {
    for (std::size_t i = 0; i < h.node.size(); ++i) {
      const Field d = r_.item(h, i);
      const auto v = d.node.IsScalar() ? parse_date(d.node.Scalar()) : std::nullopt;
      if (!v) {
        r_.diags().error(d.blame(), d.path,
                         "expected a date 'YYYY-MM-DD' (a real date), found " + describe(d.node));
        ok = false;
        continue;
      }
      spec.holidays.push_back(*v);
    }
    std::sort(spec.holidays.begin(), spec.holidays.end());
    spec.holidays.erase(std::unique(spec.holidays.begin(), spec.holidays.end()),
                        spec.holidays.end());
  }
  if (!ok) return;
  WorkingCalendar cal(spec);
  // Holidays are finitely many dates, so some week day must keep working time.
  if (cal.working_between(0.0, 7 * 86400.0) <= 0.0) {
    r_.diags().error(hours.node, hours.path,
                     "the calendar has no working time (every day is off or taken by the breaks)");
    return;
  }
  sc_.calendar = std::move(cal);
}

bool ScenarioParser::on_calendar(const Field& entry) {
  const Field c = r_.child(entry, "calendar");
  if (!c.present()) return true;
  auto v = r_.choice(c, {"site", "none"});
  if (!v) return true;
  if (*v == "none" && !sc_.calendar)
    r_.diags().warning(c.node, c.path,
                       "'calendar: none' has no effect: the scenario has no top-level 'calendar'");
  return *v == "site";
}

}  // namespace sitesim::activities::detail
