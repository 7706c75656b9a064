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

}  // namespace

RawPath douglas_peucker(const ObstacleIndex& walls, const RawPath& path, double tolerance, double min_clearance) {
  const std::vector<Vec2>& p = path.points;
  if (p.size() < 5) return path;  // start, foot, foot, goal: nothing to drop
  // Roadmap part: points 1 .. n-2 (the first and last segments are connectors).
  const std::size_t first = 1, last = p.size() - 2;
  std::vector<double> out_clearance(p.size(), -1.0);  // clearance of the kept segment leaving point k
  std::vector<bool> keep(p.size(), false);
  keep[0] = keep[first] = keep[last] = keep[p.size() - 1] = true;
  std::vector<std::pair<std::size_t, std::size_t>> todo{{first, last}};
  while (!todo.empty()) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    if (j == i + 1) {
      out_clearance[i] = path.clearance[i];
      continue;
    }
    const auto [k, dev] = farthest(p, i, j);
    if (dev <= tolerance) {
      const double c = chord_clearance(walls, Segment{p[i], p[j]}, min_clearance);
      if (c >= 0.0) {
        out_clearance[i] = c;
        continue;
      }
    }
    keep[k] = true;
    todo.emplace_back(k, j);
    todo.emplace_back(i, k);
  }
  RawPath out;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (!keep[k]) continue;
    out.points.push_back(p[k]);
    if (k + 1 == p.size()) break;
    const bool connector = k == 0 || k == last;
    out.clearance.push_back(connector ? path.clearance[k] : out_clearance[k]);
    out.connector.push_back(connector);
  }
  return out;
}

}  // namespace sitesim::planning::detail
