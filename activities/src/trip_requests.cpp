// The trips that depart in one replication, from the trip templates of the
// workers (absolute times) and of the activities (offsets from the
// activity's start, existing while it runs).
#include "schedule_model.h"

#include "sitesim/activities/working_calendar.h"

#include <algorithm>
#include <cmath>

namespace sitesim::activities::detail {
namespace {

// Departures of one template inside [begin, end): a one-off trip departs at
// begin + depart; a recurring one at begin + start + k * every, skipping
// those outside the calendar's working time (docs/scenario-format.md, Calendar).
void departures(const Trip& t, double begin, double end, const WorkingCalendar* cal,
                std::vector<double>& out) {
  if (!t.every) {
    if (begin + t.depart < end || t.depart == 0.0) out.push_back(begin + t.depart);
    return;
  }
  const double stop = t.until ? std::min(end, begin + *t.until) : end;
  for (std::int64_t k = 0;; ++k) {
    const double d = begin + t.start + static_cast<double>(k) * *t.every;
    if (d >= stop) break;
    if (cal && !cal->is_working(d)) continue;
    out.push_back(d);
  }
}

}  // namespace

std::vector<TripRequest> list_trips(const Scenario& sc, const ScheduleOutcome& outcome) {
  std::vector<TripRequest> out;
  // Worker trips without an `until` recur while the project runs (to the
  // horizon when the scenario has no activities).
  const double project_end = sc.activities.empty() ? sc.run.horizon : outcome.makespan;
  std::vector<double> times;
  const WorkingCalendar* cal = sc.calendar ? &*sc.calendar : nullptr;
  for (std::size_t w = 0; w < sc.workers.size(); ++w) {
    for (std::size_t k = 0; k < sc.workers[w].trips.size(); ++k) {
      const Trip& t = sc.workers[w].trips[k];
      times.clear();
      departures(t, 0.0, t.every ? project_end : sc.run.horizon, cal, times);
      for (double d : times)
        out.push_back(
            {d, w, &t, "workers[" + std::to_string(w) + "].trips[" + std::to_string(k) + "]", ""});
    }
  }
  for (std::size_t a = 0; a < sc.activities.size(); ++a) {
    const Activity& act = sc.activities[a];
    const ActivityRecord& rec = outcome.activities[a];
    if (!rec.started) continue;
    const double end = rec.finished ? rec.finish : sc.run.horizon;
    for (std::size_t k = 0; k < act.trips.size(); ++k) {
      const ActivityTrip& at = act.trips[k];
      std::size_t w = 0;
      while (sc.workers[w].id != at.worker) ++w;
      times.clear();
      departures(at.trip, rec.start, end, cal, times);
      for (double d : times)
        out.push_back({d, w, &at.trip,
                       "activities[" + std::to_string(a) + "].trips[" + std::to_string(k) + "]",
                       act.id});
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const TripRequest& x, const TripRequest& y) { return x.depart < y.depart; });
  return out;
}

std::vector<StationRequest> list_stations(const Scenario& sc, const ScheduleOutcome& outcome) {
  std::vector<StationRequest> out;
  const double project_end = sc.activities.empty() ? sc.run.horizon : outcome.makespan;
  const WorkingCalendar* cal = sc.calendar ? &*sc.calendar : nullptr;
  auto add = [&](std::size_t w, const WorkAt& x, double begin, double end,
                 const std::string& source, const std::string& act) {
    const double from = begin + x.from;
    const double until = std::min({x.until ? begin + *x.until : end, end, sc.run.horizon});
    if (!(from < until)) return;
    if (!cal || !x.on_calendar) {
      out.push_back({w, &x, from, until, source, act});
      return;
    }
    // On the calendar the worker is there in working time only: one station
    // per working span that meets [from, until] (docs/scenario-format.md, 8.2).
    for (double t = cal->next_working(from); t < until; t = cal->next_working(t)) {
      const double e = std::min(cal->span_end(t), until);
      out.push_back({w, &x, t, e, source, act});
      t = e;
    }
  };
  for (std::size_t w = 0; w < sc.workers.size(); ++w)
    for (std::size_t k = 0; k < sc.workers[w].work_at.size(); ++k)
      add(w, sc.workers[w].work_at[k], 0.0, project_end,
          "workers[" + std::to_string(w) + "].work_at[" + std::to_string(k) + "]", "");
  for (std::size_t a = 0; a < sc.activities.size(); ++a) {
    const Activity& act = sc.activities[a];
    const ActivityRecord& rec = outcome.activities[a];
    if (!rec.started) continue;
    const double end = rec.finished ? rec.finish : sc.run.horizon;
    for (std::size_t k = 0; k < act.work_at.size(); ++k) {
      std::size_t w = 0;
      while (sc.workers[w].id != act.work_at[k].worker) ++w;
      add(w, act.work_at[k].work, rec.start, end,
          "activities[" + std::to_string(a) + "].work_at[" + std::to_string(k) + "]", act.id);
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const StationRequest& x, const StationRequest& y) {
    return x.from < y.from;
  });
  return out;
}

}  // namespace sitesim::activities::detail
