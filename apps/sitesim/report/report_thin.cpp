#include "report_thin.h"

#include "sitesim/planning/geometry.h"

#include <algorithm>
#include <functional>
#include <queue>
#include <tuple>
#include <utility>

namespace sitesim::cli::report {
namespace {

using planning::Knot;

// Deviation at knot k of the straight motion from knot a to knot b.
double deviation(const Knot& a, const Knot& b, const Knot& k) {
  const double span = b.t - a.t;
  if (span <= 0.0) return planning::distance(k.p, planning::Segment{a.p, b.p});
  const double f = (k.t - a.t) / span;
  return (a.p + f * (b.p - a.p) - k.p).norm();
}

// The knot at t, with the reverse flag of the knot pair that holds t.
Knot interpolate(const planning::Trajectory& tr, double t) {
  auto it = std::upper_bound(tr.knots.begin(), tr.knots.end(), t,
                             [](double x, const Knot& k) { return x < k.t; });
  const bool reverse = it != tr.knots.begin() && it != tr.knots.end() && (it - 1)->reverse;
  return Knot{t, tr.position(t), reverse};
}

// Notable first: (residual, unavoidable, naive conflicts, wait) descending.
bool more_notable(const activities::TripRecord& a, const activities::TripRecord& b) {
  const auto key = [](const activities::TripRecord& t) {
    return std::make_tuple(t.residual_conflicts,
                           t.status == planning::PlanStatus::unavoidable ? 1 : 0, t.naive_conflicts,
                           t.wait);
  };
  return key(a) > key(b);
}

bool is_notable(const activities::TripRecord& t) {
  return t.residual_conflicts > 0 || t.naive_conflicts > 0 || t.wait > 0.0 ||
         t.status != planning::PlanStatus::safe;
}

}  // namespace

std::vector<Knot> decimate_knots(const std::vector<Knot>& knots, double tolerance) {
  if (knots.size() <= 2) return knots;
  // Explicit stack: a month of truck cycles would overflow recursion. A knot
  // where driving backwards begins or ends is kept (the zone is drawn by it),
  // so each interval of the stack is driven one way.
  std::vector<std::size_t> cuts{0};
  for (std::size_t i = 1; i + 1 < knots.size(); ++i)
    if (knots[i].reverse != knots[i - 1].reverse) cuts.push_back(i);
  cuts.push_back(knots.size() - 1);
  std::vector<char> keep(knots.size(), 0);
  std::vector<std::pair<std::size_t, std::size_t>> stack;
  for (std::size_t c = 0; c < cuts.size(); ++c) {
    keep.at(cuts[c]) = 1;
    if (c > 0) stack.emplace_back(cuts[c - 1], cuts[c]);
  }
  // Douglas-Peucker is quadratic when every split peels off one knot (a
  // zigzag of growing amplitude); after kDecimateWorkPerKnot deviations per
  // knot, the intervals still pending keep all their knots: exact, less thin.
  std::size_t budget = kDecimateWorkPerKnot * knots.size();
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    if (b - a - 1 > budget) {
      std::fill(keep.begin() + static_cast<std::ptrdiff_t>(a),
                keep.begin() + static_cast<std::ptrdiff_t>(b), 1);
      continue;
    }
    budget -= b - a - 1;
    std::size_t worst = a;
    double worst_dev = -1.0;
    for (std::size_t k = a + 1; k < b; ++k) {
      const double d = deviation(knots[a], knots[b], knots[k]);
      if (d > worst_dev) {
        worst_dev = d;
        worst = k;
      }
    }
    if (worst_dev <= tolerance) continue;
    keep[worst] = 1;
    stack.emplace_back(a, worst);
    stack.emplace_back(worst, b);
  }
  std::vector<Knot> out;
  for (std::size_t i = 0; i < knots.size(); ++i)
    if (keep[i]) out.push_back(knots[i]);
  return out;
}

std::vector<Window> merge_windows(std::vector<Window> windows) {
  std::sort(windows.begin(), windows.end(), [](const Window& a, const Window& b) {
    return a.t0 < b.t0 || (a.t0 == b.t0 && a.t1 < b.t1);
  });
  std::vector<Window> out;
  for (const Window& w : windows) {
    if (!out.empty() && w.t0 <= out.back().t1)
      out.back().t1 = std::max(out.back().t1, w.t1);
    else
      out.push_back(w);
  }
  return out;
}

std::vector<Knot> replay_knots(const planning::Trajectory& trajectory,
                               const std::vector<Window>& windows, double tolerance) {
  std::vector<Knot> out;
  const auto& ks = trajectory.knots;
  if (ks.empty()) return out;
  for (const Window& w : windows) {
    std::vector<Knot> part{interpolate(trajectory, w.t0)};
    auto it = std::upper_bound(ks.begin(), ks.end(), w.t0,
                               [](double t, const Knot& k) { return t < k.t; });
    for (; it != ks.end() && it->t < w.t1; ++it) part.push_back(*it);
    part.push_back(interpolate(trajectory, w.t1));
    const std::vector<Knot> thin = decimate_knots(part, tolerance);
    out.insert(out.end(), thin.begin(), thin.end());
  }
  return out;
}

planning::Polygon thin_outline(const planning::Polygon& poly, double tolerance,
                               std::size_t max_vertices) {
  const std::size_t n = poly.size();
  if (n <= 3) return poly;
  std::vector<std::size_t> prev(n), next(n);
  for (std::size_t i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  const auto height = [&](std::size_t i) {
    return planning::distance(poly[i], planning::Segment{poly[prev[i]], poly[next[i]]});
  };
  // Lazy-deletion heap of (height, index, version): a stale entry's version is old.
  using Entry = std::tuple<double, std::size_t, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  std::vector<std::size_t> version(n, 0);
  std::vector<char> alive(n, 1);
  for (std::size_t i = 0; i < n; ++i) heap.emplace(height(i), i, 0);
  std::size_t left = n;
  while (left > 3 && !heap.empty()) {
    const auto [h, i, v] = heap.top();
    if (!alive[i] || v != version[i]) {
      heap.pop();
      continue;
    }
    if (h > tolerance && left <= max_vertices) break;
    heap.pop();
    alive[i] = 0;
    --left;
    next[prev[i]] = next[i];
    prev[next[i]] = prev[i];
    for (const std::size_t j : {prev[i], next[i]}) heap.emplace(height(j), j, ++version[j]);
  }
  planning::Polygon out;
  for (std::size_t i = 0; i < n; ++i)
    if (alive[i]) out.push_back(poly[i]);
  return out;
}

std::vector<std::size_t> select_trips(const std::vector<activities::TripRecord>& trips,
                                      std::size_t max_trips) {
  std::vector<std::size_t> all(trips.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  if (trips.size() <= max_trips) return all;
  std::vector<std::size_t> notable;
  for (std::size_t i : all)
    if (is_notable(trips[i])) notable.push_back(i);
  std::stable_sort(notable.begin(), notable.end(),
                   [&](std::size_t a, std::size_t b) { return more_notable(trips[a], trips[b]); });
  notable.resize(std::min(notable.size(), max_trips / 2));
  std::vector<char> chosen(trips.size(), 0);
  for (std::size_t i : notable) chosen[i] = 1;
  std::vector<std::size_t> rest;
  for (std::size_t i : all)
    if (!chosen[i]) rest.push_back(i);
  const std::size_t room = max_trips - notable.size();
  // Evenly spread: the j-th of `room` picks sits at floor(j * n / room).
  for (std::size_t j = 0; j < room && !rest.empty(); ++j) chosen[rest[j * rest.size() / room]] = 1;
  std::vector<std::size_t> out;
  for (std::size_t i : all)
    if (chosen[i]) out.push_back(i);
  return out;
}

}  // namespace sitesim::cli::report
