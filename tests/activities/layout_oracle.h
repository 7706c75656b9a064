#pragma once
// Obstacles as axis-aligned rectangles and the layout epochs that put them
// up and take them down: the exact point-to-rectangle distance and which
// obstacles stand at a time, read straight off the run's epochs
// (independent of the planner's roadmaps and stand-ins).

#include "sitesim/activities/results.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sitesim::activities::test {

struct Rect {
  double x0, y0, x1, y1;
};

inline double rect_distance(const Vec2& p, const Rect& r) {
  const double dx = std::max({r.x0 - p.x(), 0.0, p.x() - r.x1}),
               dy = std::max({r.y0 - p.y(), 0.0, p.y() - r.y1});
  return std::hypot(dx, dy);
}

/// True when obstacle `obstacle` stands at t: it is in the last epoch begun
/// by t (the first epoch before it begins).
inline bool present_at(const std::vector<LayoutEpoch>& epochs, int obstacle, double t) {
  const LayoutEpoch* in = &epochs.front();
  for (const auto& e : epochs)
    if (e.start <= t) in = &e;
  return std::find(in->present.begin(), in->present.end(), obstacle) != in->present.end();
}

}  // namespace sitesim::activities::test
