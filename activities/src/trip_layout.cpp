#include "trip_layout.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "sitesim/planning/conflict_time.h"
#include "sitesim/planning/geometry.h"

namespace sitesim::activities::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Presence {
  double from, to;
};

// The parts of [t0, t1] in which obstacle i is present, merged.
std::vector<Presence> presence(const std::vector<LayoutEpoch>& epochs, int i, double t0,
                               double t1) {
  std::vector<Presence> out;
  for (std::size_t k = 0; k < epochs.size(); ++k) {
    const double a = std::max(epochs[k].start, t0),
                 b = std::min(k + 1 < epochs.size() ? epochs[k + 1].start : kInf, t1);
    if (a >= b) continue;
    const auto& p = epochs[k].present;
    if (std::find(p.begin(), p.end(), i) == p.end()) continue;
    if (!out.empty() && out.back().to == a)
      out.back().to = b;
    else
      out.push_back({a, b});
  }
  return out;
}

// A stand-in parked at c while present, at `away` otherwise (jumps: two knots at one time).
planning::Trajectory stand_in(const planning::Vec2& c, const planning::Vec2& away,
                              const std::vector<Presence>& parts, double t0, double t1) {
  planning::Trajectory tr;
  for (const Presence& p : parts) {
    if (p.from > t0) tr.knots.push_back({p.from, away});
    tr.knots.push_back({p.from, c});
    tr.knots.push_back({p.to, c});
    if (p.to < t1) tr.knots.push_back({p.to, away});
  }
  return tr;
}

}  // namespace

// Where a stand-in waits while its obstacle is absent: outside the site's
// bounding box by more than the box's own size, so it has no region on any
// worker path whatever the site's coordinates.
planning::Vec2 away_from(const planning::Polygon& boundary) {
  double x1 = -kInf, y1 = -kInf, x0 = kInf, y0 = kInf;
  for (const auto& p : boundary) {
    x0 = std::min(x0, p.x()), y0 = std::min(y0, p.y()), x1 = std::max(x1, p.x()),
    y1 = std::max(y1, p.y());
  }
  if (boundary.empty()) x0 = y0 = x1 = y1 = 0.0;
  const double size = std::max(x1 - x0, y1 - y0) + 1.0;
  return {x1 + size, y1 + size};
}

void edge_points(const planning::Polygon& poly, double spacing,
                 std::vector<planning::Vec2>& centres) {
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const planning::Vec2& a = poly[k];
    const planning::Vec2& b = poly[(k + 1) % poly.size()];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    for (int j = 0; j < n; ++j) centres.push_back(a + (b - a) * (static_cast<double>(j) / n));
  }
}

double cover_disks(const planning::Polygon& poly, std::vector<planning::Vec2>& centres) {
  double x0 = kInf, y0 = kInf, x1 = -kInf, y1 = -kInf;
  for (const auto& p : poly) {
    x0 = std::min(x0, p.x()), y0 = std::min(y0, p.y()), x1 = std::max(x1, p.x()),
    y1 = std::max(y1, p.y());
  }
  // About 200 grid points for a compact polygon; a thin diagonal sliver (small
  // area, large box) or a long outline gets a coarser grid, so the work stays
  // at most ~2000 grid and ~4000 edge points (the cover stands only for an
  // instant, so coarse disks cost a plan little).
  double perimeter = 0.0;
  for (std::size_t k = 0; k < poly.size(); ++k)
    perimeter += (poly[(k + 1) % poly.size()] - poly[k]).norm();
  const double g = std::max({kRingSpacing, std::sqrt(std::abs(planning::signed_area(poly)) / 200.0),
                             std::sqrt((x1 - x0) * (y1 - y0) / 2000.0), perimeter / 4000.0});
  edge_points(poly, g, centres);
  for (double x = std::floor(x0 / g) * g; x <= x1; x += g)
    for (double y = std::floor(y0 / g) * g; y <= y1; y += g)
      if (planning::locate({x, y}, poly) == planning::Side::inside) centres.emplace_back(x, y);
  return 1.21 * g;  // > g / sqrt(2) + g / 2
}

namespace {

// The stand-ins of one obstacle present in `parts` of [t0, t1]. The ring on
// its edges stands whenever it is present: a worker outside cannot get in
// without passing within the worker's radius + buffer of an edge, hence of a
// ring disk. Only at each appearance inside the window could a worker already
// be inside: the coarse cover of the whole polygon stands for kAppearInstant
// then.
void add_stand_ins(const Obstacle& o, const planning::Vec2& away,
                   const std::vector<Presence>& parts, double t0, double t1,
                   std::vector<planning::MovingBody>& out) {
  std::vector<planning::Vec2> ring;
  // The ring's spacing grows for a very long perimeter (at most about 8000 disks).
  double perimeter = 0.0;
  for (std::size_t k = 0; k < o.polygon.size(); ++k)
    perimeter += (o.polygon[(k + 1) % o.polygon.size()] - o.polygon[k]).norm();
  const double spacing = std::max(kRingSpacing, perimeter / 8000.0);
  edge_points(o.polygon, spacing, ring);
  for (const auto& c : ring) out.push_back({o.id, spacing / 2.0, stand_in(c, away, parts, t0, t1)});
  std::vector<Presence> instants;
  for (const Presence& p : parts)
    if (p.from > t0) instants.push_back({p.from, std::min(p.to, p.from + kAppearInstant)});
  if (instants.empty()) return;
  std::vector<planning::Vec2> cover;
  const double radius = cover_disks(o.polygon, cover);
  for (const auto& c : cover) out.push_back({o.id, radius, stand_in(c, away, instants, t0, t1)});
}

}  // namespace

TripLayout trip_layout(const Site& site, const std::vector<LayoutEpoch>& epochs, double t0,
                       double t1) {
  TripLayout out;
  // The common case first: no epoch starts inside the window (one search, no
  // scan of the obstacles).
  const auto after = std::upper_bound(epochs.begin(), epochs.end(), t0,
                                      [](double t, const LayoutEpoch& e) { return t < e.start; });
  if (after != epochs.begin() && (after == epochs.end() || after->start >= t1)) {
    out.present = std::prev(after)->present;
    out.every = out.present;
    return out;
  }
  const planning::Vec2 away = away_from(site.boundary);
  for (int i = 0; i < static_cast<int>(site.obstacles.size()); ++i) {
    const auto parts = presence(epochs, i, t0, t1);
    if (parts.empty()) continue;
    out.every.push_back(i);
    if (parts.size() == 1 && parts[0].from <= t0 && parts[0].to >= t1) {
      out.present.push_back(i);
      continue;
    }
    add_stand_ins(site.obstacles[static_cast<std::size_t>(i)], away, parts, t0, t1, out.changing);
  }
  // The layouts in force in the window, from the one at t0 on.
  for (auto e = after == epochs.begin() ? after : std::prev(after);
       e != epochs.end() && e->start < t1 && out.layouts.size() < kWindowLayouts; ++e) {
    const auto next = std::next(e);
    if (next != epochs.end() && next->start <= std::max(e->start, t0))
      continue;  // in force for no time
    out.layouts.push_back(e->present);
  }
  out.layouts.push_back(out.present);
  out.layouts.push_back(out.every);
  return out;
}

void merge_stand_in_conflicts(planning::SafetyReport& report,
                              const std::vector<planning::MovingBody>& bodies, std::size_t first) {
  std::vector<planning::Conflict> kept, stand_ins;
  for (auto& c : report.conflicts) (c.body < first ? kept : stand_ins).push_back(std::move(c));
  if (stand_ins.empty()) {
    report.conflicts = std::move(kept);
    return;
  }
  std::stable_sort(stand_ins.begin(), stand_ins.end(), [&](const auto& a, const auto& b) {
    return std::tie(bodies[a.body].id, a.begin) < std::tie(bodies[b.body].id, b.begin);
  });
  for (auto& c : stand_ins) {
    planning::Conflict* last =
        kept.size() > 0 && kept.back().body >= first ? &kept.back() : nullptr;
    if (last && bodies[last->body].id == bodies[c.body].id && c.begin <= last->end) {
      last->end = std::max(last->end, c.end);
      if (c.min_separation < last->min_separation) {
        last->min_separation = c.min_separation, last->min_time = c.min_time, last->at = c.at;
      }
    } else {
      kept.push_back(std::move(c));
    }
  }
  std::stable_sort(kept.begin(), kept.end(), [](const auto& a, const auto& b) {
    return std::tie(a.begin, a.body) < std::tie(b.begin, b.body);
  });
  report.exposure = planning::conflict_time(kept, bodies);
  report.conflicts = std::move(kept);
}

}  // namespace sitesim::activities::detail
