#include "sitesim/activities/limits.h"

#include <algorithm>
#include <cmath>

namespace sitesim::activities::limits {

double site_extent(const Scenario& sc) {
  const Polygon& b = sc.site.boundary;
  if (b.empty()) return 0.0;
  Vec2 lo = b.front(), hi = b.front();
  for (const Vec2& p : b) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return std::max(hi.x() - lo.x(), hi.y() - lo.y());
}

double trip_count_bound(const Trip& t, double end) {
  if (!t.every) return 1.0;
  const double stop = t.until ? std::min(end, *t.until) : end;
  return stop > t.start ? std::ceil((stop - t.start) / *t.every) : 0.0;
}

double trip_count_bound(const Scenario& sc) {
  double n = 0.0;
  for (const Worker& w : sc.workers)
    for (const Trip& t : w.trips) n += trip_count_bound(t, sc.run.horizon);
  for (const Activity& a : sc.activities)
    for (const ActivityTrip& at : a.trips) n += trip_count_bound(at.trip, sc.run.horizon);
  return n;
}

}  // namespace sitesim::activities::limits
