#include "path_simplify.h"

#include <utility>

namespace sitesim::planning::detail {
namespace {

// Index of the point of (i, j) farthest from the chord p[i] p[j], and its distance.
std::pair<std::size_t, double> farthest(const std::vector<Vec2>& p, std::size_t i, std::size_t j) {
  const Segment chord{p[i], p[j]};
  std::pair<std::size_t, double> best{i + 1, -1.0};
  for (std::size_t k = i + 1; k < j; ++k) {
    const double d = distance(p[k], chord);
    if (d > best.second) best = {k, d};
  }
  return best;
}

// Exact clearance of the chord when it may replace the run, else -1.
double chord_clearance(const ObstacleIndex& walls, const Segment& chord, double min_clearance) {
  const double c = walls.clearance(chord);
  if (c < min_clearance) return -1.0;
  // Both ends lie on the (free) roadmap; a chord that touches no wall
  // (c > 0) cannot enter an obstacle or leave the site, so only a zero
  // clearance needs the full freeness test.
  if (c <= 0.0 && !walls.is_free(chord)) return -1.0;
  return c;
}

// Douglas-Peucker over points first..last: per point, whether it stays, and
// for a kept point the exact clearance of the segment leaving it.
struct Kept {
  std::vector<bool> keep;
  std::vector<double> clearance;
};

Kept thin(const ObstacleIndex& walls, const RawPath& path, std::size_t first, std::size_t last,
          double tolerance, double min_clearance) {
  const std::vector<Vec2>& p = path.points;
  Kept k{std::vector<bool>(p.size(), false), std::vector<double>(p.size(), -1.0)};
  k.keep[first] = k.keep[last] = true;
  std::vector<std::pair<std::size_t, std::size_t>> todo{{first, last}};
  while (!todo.empty()) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    if (j == i + 1) {
      k.clearance[i] = path.clearance[i];
      continue;
    }
    const auto [far, dev] = farthest(p, i, j);
    if (dev <= tolerance) {
      const double c = chord_clearance(walls, Segment{p[i], p[j]}, min_clearance);
      if (c >= 0.0) {
        k.clearance[i] = c;
        continue;
      }
    }
    k.keep[far] = true;
    todo.emplace_back(far, j);
    todo.emplace_back(i, far);
  }
  return k;
}

}  // namespace

RawPath douglas_peucker(const ObstacleIndex& walls, const RawPath& path, double tolerance,
                        double min_clearance) {
  const std::vector<Vec2>& p = path.points;
  if (p.size() < 5) return path;  // start, foot, foot, goal: nothing to drop
  // Roadmap part: points 1 .. n-2 (the first and last segments are connectors).
  const std::size_t last = p.size() - 2;
  const Kept k = thin(walls, path, 1, last, tolerance, min_clearance);
  RawPath out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (i != 0 && i + 1 != p.size() && !k.keep[i]) continue;
    out.points.push_back(p[i]);
    if (i + 1 == p.size()) break;
    const bool connector = i == 0 || i == last;
    out.clearance.push_back(connector ? path.clearance[i] : k.clearance[i]);
    out.connector.push_back(connector);
  }
  return out;
}

}  // namespace sitesim::planning::detail
