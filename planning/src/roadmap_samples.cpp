#include "roadmap_samples.h"
#include "sitesim/planning/assert.h"

#include "sitesim/planning/roadmap.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

namespace sitesim::planning::detail {
namespace {

int find_root(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    int& up = parent[static_cast<std::size_t>(i)];
    up = parent[static_cast<std::size_t>(up)];  // path halving
    i = up;
  }
  return i;
}

void unite(std::vector<int>& parent, int a, int b) {
  a = find_root(parent, a);
  b = find_root(parent, b);
  if (a == b) return;
  // The smaller index becomes the root, so the group's name is its minimum.
  if (a < b) {
    parent[static_cast<std::size_t>(b)] = a;
  } else {
    parent[static_cast<std::size_t>(a)] = b;
  }
}

// Samples of edge e: its start vertex, then every `spacing` (rounded so the
// steps are equal); its end vertex is the next edge's start.
// (The count is capped at kMaxRoadmapSamples before the cast: an uncapped
// 1e10-long edge would overflow int and silently give no samples at all.)
std::int64_t edge_sample_count(const Segment& e, double spacing) {
  const double n = std::ceil((e.b - e.a).norm() / spacing - 1e-9);
  return static_cast<std::int64_t>(std::clamp(n, 1.0, kMaxRoadmapSamples));
}

void sample_edge(const Segment& e, int owner, double spacing, std::vector<Sample>& out) {
  const std::int64_t n = edge_sample_count(e, spacing);
  for (std::int64_t i = 0; i < n; ++i)
    out.push_back({e.a + (static_cast<double>(i) / static_cast<double>(n)) * (e.b - e.a), owner});
}

// Boundary owners -1, -2, ...: a new owner wherever the boundary turns.
void sample_boundary(const Polygon& poly, double spacing, std::vector<Sample>& out) {
  const std::vector<Segment> es = edges(poly);
  int owner = -1;
  for (std::size_t i = 0; i < es.size(); ++i) {
    if (i > 0) {
      const Vec2 u = es[i - 1].b - es[i - 1].a;
      const Vec2 v = es[i].b - es[i].a;
      const bool straight =
          std::abs(u.x() * v.y() - u.y() * v.x()) <= 1e-12 * u.norm() * v.norm() && u.dot(v) > 0;
      if (!straight) --owner;
    }
    sample_edge(es[i], owner, spacing, out);
  }
}

void sample_polygon(const Polygon& poly, int owner, double spacing, std::vector<Sample>& out) {
  for (const Segment& e : edges(poly)) sample_edge(e, owner, spacing, out);
}

}  // namespace

std::vector<int> ownership_groups(const ObstacleIndex& index) {
  const auto& obstacles = index.obstacles();
  std::vector<int> parent(obstacles.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto& walls = index.walls();
  for (const Wall& w : walls) {
    if (w.owner < 0) continue;
    for (unsigned j : index.walls_near(box_of(w.seg))) {
      const Wall& v = walls[j];
      if (v.owner > w.owner && intersects(w.seg, v.seg)) unite(parent, w.owner, v.owner);
    }
  }
  // Containment without touching edges: one vertex inside the other polygon.
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    if (index.inside_obstacle(obstacles[i][0], static_cast<int>(i))) {
      for (std::size_t j = 0; j < obstacles.size(); ++j) {
        if (j != i && locate(obstacles[i][0], obstacles[j]) == Side::inside)
          unite(parent, static_cast<int>(i), static_cast<int>(j));
      }
    }
  }
  std::vector<int> group(obstacles.size());
  for (std::size_t i = 0; i < group.size(); ++i) group[i] = find_root(parent, static_cast<int>(i));
  return group;
}

std::vector<Sample> sample_walls(const ObstacleIndex& index, const std::vector<int>& groups,
                                 double spacing) {
  std::vector<Sample> out;
  sample_boundary(index.boundary(), spacing, out);
  const auto& obstacles = index.obstacles();
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const std::size_t first = out.size();
    sample_polygon(obstacles[i], groups[i], spacing, out);
    std::size_t kept = first;
    for (std::size_t k = first; k < out.size(); ++k) {
      const Vec2& p = out[k].p;
      if (index.inside_obstacle(p, static_cast<int>(i))) continue;
      if (locate(p, index.boundary()) == Side::outside) continue;
      out[kept++] = out[k];
    }
    out.resize(kept);
  }
  return out;
}

}  // namespace sitesim::planning::detail

namespace sitesim::planning {

double roadmap_sample_count(const Polygon& boundary, const std::vector<Polygon>& obstacles,
                            double spacing) {
  SITESIM_PLANNING_EXPECTS(spacing > 0.0, "roadmap_sample_count: spacing must be > 0");
  double n = 0.0;
  auto add = [&](const Polygon& poly) {
    for (const Segment& e : edges(poly))
      n += std::max(1.0, std::ceil((e.b - e.a).norm() / spacing - 1e-9));
  };
  add(boundary);
  for (const Polygon& p : obstacles) add(p);
  return n;
}

}  // namespace sitesim::planning
