// Path queries against independent oracles: the A*-over-overlay shortest path
// against a plain full Dijkstra (Boost.Graph) on a graph the test builds itself
// from Roadmap::edges() with a brute-force attachment; the simplified path
// against brute-force wall distances.

#include "roadmap_test_sites.h"
#include "sitesim/planning/path_search.h"
#include "sitesim/planning/roadmap.h"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <gtest/gtest.h>

#include <optional>

namespace sitesim::planning {
namespace {

using test::Site;
constexpr int kSites = 200;

struct Foot {
  int edge = -1;
  double t = 0.0;
  Vec2 at{0, 0};
};

// Nearest usable edge whose foot is visible, ties by index: a linear scan.
std::optional<Foot> brute_attach(const Roadmap& r, const Vec2& p, double min_clearance) {
  std::optional<Foot> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < r.edges().size(); ++i) {
    const RoadmapEdge& e = r.edges()[i];
    if (e.clearance < min_clearance) continue;
    const Vec2 a = r.vertices()[static_cast<std::size_t>(e.a)],
               b = r.vertices()[static_cast<std::size_t>(e.b)];
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    const Vec2 foot = a + t * (b - a);
    const double d = (p - foot).norm();
    if (d >= best_d || !r.is_free(Segment{p, foot})) continue;
    best_d = d;
    best = Foot{static_cast<int>(i), t, foot};
  }
  return best;
}

using OracleGraph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                          boost::property<boost::edge_weight_t, double>>;

// Shortest start -> goal length through the usable roadmap edges, split at the
// feet (vertices n and n+1); nullopt when the goal's foot cannot be reached.
std::optional<double> dijkstra_oracle(const Roadmap& r, const Vec2& s, const Foot& fs,
                                      const Vec2& g, const Foot& fg, double min_clearance) {
  const std::size_t n = r.vertices().size();
  OracleGraph graph(n + 2);
  std::vector<Vec2> pos = r.vertices();
  pos.push_back(fs.at);
  pos.push_back(fg.at);
  auto link = [&](std::size_t a, std::size_t b) {
    boost::add_edge(a, b, (pos[a] - pos[b]).norm(), graph);
  };
  for (std::size_t i = 0; i < r.edges().size(); ++i) {
    const RoadmapEdge& e = r.edges()[i];
    const auto a = static_cast<std::size_t>(e.a), b = static_cast<std::size_t>(e.b);
    if (e.clearance < min_clearance) continue;
    std::vector<std::pair<double, std::size_t>> cuts;
    if (fs.edge == static_cast<int>(i)) cuts.emplace_back(fs.t, n);
    if (fg.edge == static_cast<int>(i)) cuts.emplace_back(fg.t, n + 1);
    std::sort(cuts.begin(), cuts.end());
    std::size_t prev = a;
    for (const auto& c : cuts) {
      link(prev, c.second);
      prev = c.second;
    }
    link(prev, b);
  }
  std::vector<double> dist(n + 2);
  boost::dijkstra_shortest_paths(graph, n, boost::distance_map(dist.data()));
  if (dist[n + 1] == std::numeric_limits<double>::max()) return std::nullopt;
  return (s - fs.at).norm() + dist[n + 1] + (fg.at - g).norm();
}

Vec2 random_free_point(const Site& s, test::Rng& rng) {
  const Vec2 lo = test::bbox_lo(s.boundary), hi = test::bbox_hi(s.boundary);
  while (true) {
    const Vec2 p(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()));
    if (test::free_point(s, p)) return p;
  }
}

TEST(PathSearch, ShortestPathLengthEqualsAFullDijkstraOracle) {
  int found = 0, unreachable = 0;
  for (int seed = 0; seed < kSites; ++seed) {
    const Site s = test::random_site(static_cast<std::uint64_t>(seed));
    const Roadmap r = build_roadmap(s.boundary, s.obstacles, {1.0, false});
    test::Rng rng(static_cast<std::uint64_t>(seed) + 7000);
    for (int q = 0; q < 4; ++q) {
      const Vec2 a = random_free_point(s, rng), b = random_free_point(s, rng);
      const double mc = q % 2 == 0 ? 0.0 : 0.8;
      const auto fa = brute_attach(r, a, mc), fb = brute_attach(r, b, mc);
      if (!fa || !fb) continue;
      PathQuery query{a, b, mc};
      query.simplify = false;
      const PathResult p = shortest_path(r, query);
      const auto oracle = dijkstra_oracle(r, a, *fa, b, *fb, mc);
      ASSERT_EQ(p.status == PathStatus::found, oracle.has_value())
          << "seed " << seed << " " << s.kind;
      if (!oracle) {
        ++unreachable;
        continue;
      }
      ++found;
      EXPECT_NEAR(p.length, *oracle, 1e-9 * std::max(1.0, *oracle))
          << "seed " << seed << " " << s.kind;
      EXPECT_EQ(p.points.front(), a);
      EXPECT_EQ(p.points.back(), b);
    }
  }
  EXPECT_GT(found, 300);
  EXPECT_GT(unreachable, 5);
}

// Every point of ab is free (sampled every 0.02) and its brute-force clearance.
double checked_clearance(const Site& s, const Vec2& a, const Vec2& b) {
  const int n = 1 + static_cast<int>((b - a).norm() / 0.02);
  for (int k = 0; k <= n; ++k) {
    const Vec2 p = a + (k / static_cast<double>(n)) * (b - a);
    if (!test::free_point(s, p) && test::brute_clearance(s, p, p) > 1e-9) return -1.0;
  }
  return test::brute_clearance(s, a, b);
}

TEST(PathSearch, SimplifiedPathIsFreeKeepsItsClearanceAndIsNeverLonger) {
  int fewer = 0, queries = 0;
  for (int seed = 0; seed < kSites; seed += 2) {
    const Site s = test::random_site(static_cast<std::uint64_t>(seed));
    const Roadmap r = build_roadmap(s.boundary, s.obstacles, {1.0, false});
    test::Rng rng(static_cast<std::uint64_t>(seed) + 9000);
    for (int q = 0; q < 3; ++q) {
      PathQuery query{random_free_point(s, rng), random_free_point(s, rng), q == 0 ? 0.0 : 0.6};
      const PathResult simple = shortest_path(r, query);
      query.simplify = false;
      const PathResult raw = shortest_path(r, query);
      ASSERT_EQ(simple.status, raw.status);
      if (raw.status != PathStatus::found) continue;
      ++queries;
      ASSERT_EQ(simple.points.front(), query.start);
      ASSERT_EQ(simple.points.back(), query.goal);
      EXPECT_LE(simple.length, raw.length + 1e-9);
      EXPECT_LE(simple.points.size(), raw.points.size());
      fewer += simple.points.size() < raw.points.size();
      double length = 0.0, min_c = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i + 1 < simple.points.size(); ++i) {
        const Vec2 &a = simple.points[i], &b = simple.points[i + 1];
        length += (b - a).norm();
        const double c = checked_clearance(s, a, b);
        ASSERT_GE(c, 0.0) << "seed " << seed << ": segment " << i << " not free";
        const bool connector = i == 0 || i + 2 == simple.points.size();
        if (!connector) {
          EXPECT_GE(c, std::min(raw.min_clearance, query.min_clearance) - 1e-9) << "seed " << seed;
          min_c = std::min(min_c, c);
        }
      }
      EXPECT_NEAR(simple.length, length, 1e-9 * std::max(1.0, length));
      if (std::isfinite(min_c)) {
        EXPECT_NEAR(simple.min_clearance, min_c, 1e-6 * std::max(1.0, min_c)) << "seed " << seed;
      }
    }
  }
  EXPECT_GT(queries, 150);
  EXPECT_GT(fewer, queries / 2);  // the sampled medial axis always has points to drop
}

TEST(PathSearch, AlternativesAreOrderedLooplessAndStartWithTheShortest) {
  for (int seed = 0; seed < 40; ++seed) {
    const Site s = test::random_site(static_cast<std::uint64_t>(seed));
    const Roadmap r = build_roadmap(s.boundary, s.obstacles, {1.0, false});
    test::Rng rng(static_cast<std::uint64_t>(seed) + 11000);
    const PathQuery query{random_free_point(s, rng), random_free_point(s, rng), 0.3};
    const auto paths = k_shortest_paths(r, query, 4);
    const PathResult best = shortest_path(r, query);
    ASSERT_FALSE(paths.empty());
    ASSERT_EQ(paths.front().status, best.status);
    if (best.status != PathStatus::found) continue;
    EXPECT_LE(paths.front().length, best.length + 1e-12);
    for (std::size_t i = 0; i < paths.size(); ++i) {
      if (i > 0) {
        EXPECT_GE(paths[i].length, paths[i - 1].length);
      }
      for (std::size_t j = 0; j < i; ++j)
        EXPECT_NE(paths[i].points, paths[j].points) << "seed " << seed;
      EXPECT_EQ(paths[i].points.front(), query.start);
      EXPECT_EQ(paths[i].points.back(), query.goal);
    }
  }
}

}  // namespace
}  // namespace sitesim::planning
