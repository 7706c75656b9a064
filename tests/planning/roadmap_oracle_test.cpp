// The roadmap against independent oracles on 240 seeded random sites
// (docs/roadmap.md): Boost.Geometry DE-9IM for freeness, brute-force
// segment distances for clearance, grid flood fill for reachability, a grid
// distance transform for the best bottleneck clearance.

#include "roadmap_test_sites.h"
#include "sitesim/planning/path_search.h"
#include "sitesim/planning/roadmap.h"

#include <boost/geometry.hpp>
#include <gtest/gtest.h>

#include <map>

namespace sitesim::planning {
namespace {

namespace bg = boost::geometry;
using BP = bg::model::d2::point_xy<double>;
using BPoly = bg::model::polygon<BP, false, false>;
using BLine = bg::model::linestring<BP>;
using test::Site;

constexpr int kSites = 240;
constexpr double kSpacing = 1.0;

BPoly to_bg(const Polygon& p) {
  BPoly out;
  for (const Vec2& q : counter_clockwise(p)) out.outer().emplace_back(q.x(), q.y());
  return out;
}

bool free_by_de9im(const Site& s, const Vec2& a, const Vec2& b) {
  const BLine line{{a.x(), a.y()}, {b.x(), b.y()}};
  // Outside the boundary by more than rounding (Voronoi vertices come back
  // from the integer grid with ~1e-15 relative error).
  std::vector<BLine> outside;
  bg::difference(line, to_bg(s.boundary), outside);
  double out_len = 0.0;
  for (const BLine& l : outside) out_len += static_cast<double>(bg::length(l));
  if (out_len > 1e-9) return false;
  for (const Polygon& o : s.obstacles) {
    // Interior of the edge meets interior of the obstacle.
    if (bg::relate(line, to_bg(o), bg::de9im::mask("T********"))) return false;
  }
  return true;
}

TEST(RoadmapOracle, EveryEdgeIsFreeAndItsClearanceIsTheTrueWallDistance) {
  std::map<std::string, int> edges_by_kind;
  for (int seed = 0; seed < kSites; ++seed) {
    const Site s = test::random_site(static_cast<std::uint64_t>(seed));
    const Roadmap r = build_roadmap(s.boundary, s.obstacles, {kSpacing, false});
    ASSERT_FALSE(r.edges().empty()) << "seed " << seed << " " << s.kind;
    for (const RoadmapEdge& e : r.edges()) {
      const Vec2& a = r.vertices()[static_cast<std::size_t>(e.a)];
      const Vec2& b = r.vertices()[static_cast<std::size_t>(e.b)];
      ASSERT_TRUE(free_by_de9im(s, a, b)) << "seed " << seed << " " << s.kind << " edge "
                                          << a.transpose() << " -> " << b.transpose();
      const double truth = test::brute_clearance(s, a, b);
      ASSERT_NEAR(e.clearance, truth, 1e-9 + 1e-6 * truth) << "seed " << seed << " " << s.kind;
      ASSERT_NEAR(e.length, (b - a).norm(), 1e-12 * (1 + e.length));
      ASSERT_GT(e.length, 0.0);
    }
    edges_by_kind[s.kind] += static_cast<int>(r.edges().size());
  }
  EXPECT_EQ(edges_by_kind.size(), 6u);
}

// True when p is within d of an obstacle wall (the cell around p may hold a free point).
bool near_obstacle(const Site& s, const Vec2& p, double d) {
  auto on_boundary = [&](const Vec2& q) {
    for (std::size_t j = 0; j < s.boundary.size(); ++j) {
      if (test::point_segment(q, s.boundary[j], s.boundary[(j + 1) % s.boundary.size()]) < 1e-9)
        return true;
    }
    return false;
  };
  for (const Polygon& o : s.obstacles) {
    for (std::size_t i = 0; i < o.size(); ++i) {
      const Vec2& a = o[i];
      const Vec2& b = o[(i + 1) % o.size()];
      // A wall lying on the boundary separates no free space from the obstacle.
      if (on_boundary(a) && on_boundary(b) && on_boundary(0.5 * (a + b))) continue;
      if (test::point_segment(p, a, b) < d) return true;
    }
  }
  return false;
}

// Start and goal at centres of grid cells that are clearly free (wall
// distance > h): "same region" when the clearly-free cells connect them
// (4-neighbours, each step a free segment), "different regions" when even
// every cell holding a free point (8-neighbours) does not; otherwise ambiguous.
TEST(RoadmapOracle, PathIsFoundExactlyWhenStartAndGoalShareAFreeRegion) {
  int same = 0, different = 0, ambiguous = 0;
  for (int seed = 0; seed < kSites; ++seed) {
    const Site s = test::random_site(static_cast<std::uint64_t>(seed));
    const Roadmap r = build_roadmap(s.boundary, s.obstacles, {kSpacing, false});
    const test::Grid g = test::distance_grid(s, 0.5);
    const auto clear = test::components(
        g, [&](int c) { return g.dist[static_cast<std::size_t>(c)] > g.h; }, false);
    const auto maybe = test::components(
        g,
        [&](int c) {
          return g.dist[static_cast<std::size_t>(c)] >= 0 ||
                 near_obstacle(s, g.centre(c), 0.71 * g.h);
        },
        true);
    std::vector<int> clear_cells;
    for (int c = 0; c < static_cast<int>(clear.size()); ++c) {
      if (clear[static_cast<std::size_t>(c)] >= 0) clear_cells.push_back(c);
    }
    if (clear_cells.empty()) continue;
    test::Rng rng(static_cast<std::uint64_t>(seed) + 1000);
    for (int q = 0; q < 6; ++q) {
      const int a =
          clear_cells[static_cast<std::size_t>(rng.index(static_cast<int>(clear_cells.size())))];
      const int b =
          clear_cells[static_cast<std::size_t>(rng.index(static_cast<int>(clear_cells.size())))];
      const PathResult p = shortest_path(r, {g.centre(a), g.centre(b), 0.0});
      const bool found = p.status == PathStatus::found;
      if (clear[static_cast<std::size_t>(a)] == clear[static_cast<std::size_t>(b)]) {
        ++same;
        EXPECT_TRUE(found) << "seed " << seed << " " << s.kind << " " << g.centre(a).transpose()
                           << " -> " << g.centre(b).transpose() << ": " << to_string(p.status);
      } else if (maybe[static_cast<std::size_t>(a)] != maybe[static_cast<std::size_t>(b)]) {
        ++different;
        EXPECT_FALSE(found) << "seed " << seed << " " << s.kind;
      } else {
        ++ambiguous;
      }
      if (found) {
        for (std::size_t i = 0; i + 1 < p.points.size(); ++i)
          ASSERT_TRUE(free_by_de9im(s, p.points[i], p.points[i + 1])) << "seed " << seed;
      }
    }
  }
  EXPECT_GT(same, 500);
  EXPECT_GT(different, 40);
  EXPECT_LT(ambiguous, (same + different) / 10) << "the oracle decides too few cases";
}

// Largest b such that a path of cells with wall distance >= b joins a and b
// (cells added in decreasing distance, union-find until joined).
double grid_bottleneck(const test::Grid& g, int a, int b) {
  std::vector<int> order;
  for (int c = 0; c < static_cast<int>(g.dist.size()); ++c) {
    if (g.dist[static_cast<std::size_t>(c)] >= 0) order.push_back(c);
  }
  std::sort(order.begin(), order.end(), [&](int x, int y) {
    return g.dist[static_cast<std::size_t>(x)] > g.dist[static_cast<std::size_t>(y)];
  });
  std::vector<int> parent(g.dist.size(), -1);
  auto find = [&](int x) {
    while (parent[static_cast<std::size_t>(x)] != x) x = parent[static_cast<std::size_t>(x)];
    return x;
  };
  for (int c : order) {
    parent[static_cast<std::size_t>(c)] = c;
    const int i = c % g.nx, j = c / g.nx;
    const int nb[] = {i > 0 ? c - 1 : -1, i + 1 < g.nx ? c + 1 : -1, j > 0 ? c - g.nx : -1,
                      j + 1 < g.ny ? c + g.nx : -1};
    for (int n : nb) {
      if (n >= 0 && parent[static_cast<std::size_t>(n)] >= 0)
        parent[static_cast<std::size_t>(find(n))] = find(c);
    }
    if (parent[static_cast<std::size_t>(a)] >= 0 && parent[static_cast<std::size_t>(b)] >= 0 &&
        find(a) == find(b))
      return g.dist[static_cast<std::size_t>(c)];
  }
  return -1.0;
}

// Best bottleneck clearance of the roadmap: the largest min_clearance with
// which a path is still found (bisection over the edges' clearances).
double roadmap_bottleneck(const Roadmap& r, const Vec2& a, const Vec2& b) {
  std::vector<double> cs;
  for (const RoadmapEdge& e : r.edges()) cs.push_back(e.clearance);
  std::sort(cs.begin(), cs.end());
  cs.erase(std::unique(cs.begin(), cs.end()), cs.end());
  std::size_t lo = 0, hi = cs.size();  // cs[lo] works (checked), cs[hi] does not
  if (shortest_path(r, {a, b, cs[0]}).status != PathStatus::found) return -1.0;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (shortest_path(r, {a, b, cs[mid]}).status == PathStatus::found ? lo : hi) = mid;
  }
  return cs[lo];
}

TEST(RoadmapOracle, BestBottleneckClearanceMatchesADistanceTransformWithinTheSpacing) {
  int checked = 0;
  for (int seed = 0; seed < kSites; seed += 4) {
    const Site s = test::random_site(static_cast<std::uint64_t>(seed));
    const Roadmap r = build_roadmap(s.boundary, s.obstacles, {kSpacing, false});
    const test::Grid g = test::distance_grid(s, 0.5);
    // Ends with a wide clearance, so the bottleneck lies between them.
    std::vector<int> wide;
    for (int c = 0; c < static_cast<int>(g.dist.size()); ++c) {
      if (g.dist[static_cast<std::size_t>(c)] > 3.0) wide.push_back(c);
    }
    if (wide.size() < 2) continue;
    test::Rng rng(static_cast<std::uint64_t>(seed) + 77);
    const int a = wide[static_cast<std::size_t>(rng.index(static_cast<int>(wide.size())))];
    const int b = wide[static_cast<std::size_t>(rng.index(static_cast<int>(wide.size())))];
    const double oracle = grid_bottleneck(g, a, b);
    if (oracle < 0) continue;
    const Vec2 pa = g.centre(a), pb = g.centre(b);
    const double mine =
        std::min({roadmap_bottleneck(r, pa, pb), g.dist[static_cast<std::size_t>(a)],
                  g.dist[static_cast<std::size_t>(b)]});
    EXPECT_NEAR(mine, oracle, kSpacing + g.h) << "seed " << seed << " " << s.kind;
    ++checked;
  }
  EXPECT_GT(checked, 40);
}

}  // namespace
}  // namespace sitesim::planning
