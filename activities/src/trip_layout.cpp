#include "trip_layout.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "sitesim/planning/geometry.h"

namespace sitesim::activities::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Where a stand-in waits while its obstacle is absent: far outside any site,
// so it has no region on any worker path.
const planning::Vec2 kAway{1e9, 1e9};

struct Presence {
  double from, to;
};

// The parts of [t0, t1] in which obstacle i is present, merged.
std::vector<Presence> presence(const std::vector<LayoutEpoch>& epochs, int i, double t0, double t1) {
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

// A stand-in parked at c while present, away otherwise (jumps: two knots at one time).
planning::Trajectory stand_in(const planning::Vec2& c, const std::vector<Presence>& parts, double t0, double t1) {
  planning::Trajectory tr;
  for (const Presence& p : parts) {
    if (p.from > t0) tr.knots.push_back({p.from, kAway});
    tr.knots.push_back({p.from, c});
    tr.knots.push_back({p.to, c});
    if (p.to < t1) tr.knots.push_back({p.to, kAway});
  }
  return tr;
}

}  // namespace

double cover_disks(const planning::Polygon& poly, std::vector<planning::Vec2>& centres) {
  double x0 = kInf, y0 = kInf, x1 = -kInf, y1 = -kInf;
  for (const auto& p : poly) {
    x0 = std::min(x0, p.x()), y0 = std::min(y0, p.y()), x1 = std::max(x1, p.x()), y1 = std::max(y1, p.y());
  }
  const double area = std::abs(planning::signed_area(poly));
  double perimeter = 0.0;
  for (std::size_t k = 0; k < poly.size(); ++k) perimeter += (poly[(k + 1) % poly.size()] - poly[k]).norm();
  // About 20000 grid points and 8000 edge points at most, whatever the polygon.
  const double d = std::max({kCoverSpacing, std::sqrt(area / 20000.0), perimeter / 8000.0});
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const planning::Vec2& a = poly[k];
    const planning::Vec2& b = poly[(k + 1) % poly.size()];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / d)));
    for (int j = 0; j < n; ++j) centres.push_back(a + (b - a) * (static_cast<double>(j) / n));
  }
  for (double x = std::floor(x0 / d) * d; x <= x1; x += d)
    for (double y = std::floor(y0 / d) * d; y <= y1; y += d)
      if (planning::locate({x, y}, poly) == planning::Side::inside) centres.emplace_back(x, y);
  return kCoverSlack * d;
}

TripLayout trip_layout(const Site& site, const std::vector<LayoutEpoch>& epochs, double t0, double t1) {
  TripLayout out;
  for (int i = 0; i < static_cast<int>(site.obstacles.size()); ++i) {
    const auto parts = presence(epochs, i, t0, t1);
    if (parts.empty()) continue;
    out.every.push_back(i);
    if (parts.size() == 1 && parts[0].from <= t0 && parts[0].to >= t1) {
      out.present.push_back(i);
      continue;
    }
    std::vector<planning::Vec2> centres;
    const double radius = cover_disks(site.obstacles[static_cast<std::size_t>(i)].polygon, centres);
    for (const auto& c : centres)
      out.changing.push_back({site.obstacles[static_cast<std::size_t>(i)].id, radius, stand_in(c, parts, t0, t1)});
  }
  return out;
}

void merge_stand_in_conflicts(planning::SafetyReport& report, const std::vector<planning::MovingBody>& bodies,
                              std::size_t first) {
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
    planning::Conflict* last = kept.size() > 0 && kept.back().body >= first ? &kept.back() : nullptr;
    if (last && bodies[last->body].id == bodies[c.body].id && c.begin <= last->end) {
      last->end = std::max(last->end, c.end);
      if (c.min_separation < last->min_separation) {
        last->min_separation = c.min_separation, last->min_time = c.min_time, last->at = c.at;
      }
    } else {
      kept.push_back(std::move(c));
    }
  }
  std::stable_sort(kept.begin(), kept.end(),
                   [](const auto& a, const auto& b) { return std::tie(a.begin, a.body) < std::tie(b.begin, b.body); });
  report.exposure = 0.0;
  for (const auto& c : kept) report.exposure += c.end - c.begin;
  report.conflicts = std::move(kept);
}

}  // namespace sitesim::activities::detail
