// The roadmap and its paths against FCL's distance queries, an oracle that
// shares no code with planning/src nor with the brute-force wall scan of
// roadmap_test_sites.h (docs/roadmap.md). FCL is used for distance/clearance
// queries only, never its continuous (CCD) checks.
//
// The 2-D site is modelled in 3-D with z as a dummy axis:
//  * every obstacle, and the site boundary, is a triangle mesh
//    (fcl::BVHModel<fcl::OBBRSSd>) of its walls: each polygon edge extruded
//    over z in [-1, 1] as a quad split into two triangles. Caps are left out on
//    purpose: a segment at z = 0 is always nearer to a side wall than to a cap,
//    and the roadmap's clearance is the distance to the walls anyway (FCL's
//    mesh distance is surface to surface, it knows no interiors -- freeness is
//    therefore checked as "FCL distance > 0 and the midpoint is free").
//  * a roadmap edge or path segment a-b is the degenerate triangle
//    (a, b, b) at z = 0 (one-triangle BVHModel). The 3-D distance from it to
//    a vertical wall quad spanning z = 0 equals the 2-D segment-segment
//    distance (the nearest point of the wall to any point at z = 0 is at z = 0).
// Mesh-mesh distance in FCL is exact triangle-triangle distance (PQP's
// TriangleDistance: segment-segment closest points over the 9 edge pairs plus
// the vertex-face cases), no GJK iteration, so it must agree with the exact
// clearance to rounding: 1e-6 relative + 1e-9 absolute.
//
// What a bug looks like here: a clearance computed from the wrong obstacle group
// (the boundary forgotten, an obstacle skipped, the hull used although convexify
// is off, a stale R-tree candidate set) reports more than the FCL distance and
// fails EdgeClearanceIsTheFclDistance with the seed, the edge and the FCL
// distance to each group; a clearance taken only at the edge's end points (not
// the minimum along it) fails where the edge passes a vertex mid-way; an edge
// through a wall gives FCL distance 0; a path whose simplified chord cuts a
// corner below the query's clearance fails PathSegmentsKeepTheQueryClearance.

#include "roadmap_test_sites.h"
#include "sitesim/planning/path_search.h"
#include "sitesim/planning/roadmap.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace sitesim::planning {
namespace {

using test::Site;
using Mesh = fcl::BVHModel<fcl::OBBRSSd>;

constexpr int kSites = 240;       // as roadmap_oracle_test.cpp
constexpr double kSpacing = 1.0;  // as roadmap_oracle_test.cpp
constexpr double kAbs = 1e-9;
constexpr double kRel = 1e-6;

// Walls of a polygon extruded over z in [-1, 1]: per edge a quad as two triangles.
std::shared_ptr<Mesh> walls_mesh(const Polygon& p) {
  std::vector<fcl::Vector3d> v;
  std::vector<fcl::Triangle> t;
  for (const Vec2& q : p) {
    v.emplace_back(q.x(), q.y(), -1.0);
    v.emplace_back(q.x(), q.y(), 1.0);
  }
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    // bottom_i = 2i, top_i = 2i + 1
    t.emplace_back(2 * i, 2 * j, 2 * j + 1);
    t.emplace_back(2 * i, 2 * j + 1, 2 * i + 1);
  }
  auto m = std::make_shared<Mesh>();
  m->beginModel(static_cast<int>(t.size()), static_cast<int>(v.size()));
  m->addSubModel(v, t);
  m->endModel();
  return m;
}

// Segment a-b at z = 0 as the degenerate triangle (a, b, b).
std::shared_ptr<Mesh> segment_mesh(const Vec2& a, const Vec2& b) {
  auto m = std::make_shared<Mesh>();
  m->beginModel(1, 3);
  m->addTriangle(fcl::Vector3d(a.x(), a.y(), 0.0), fcl::Vector3d(b.x(), b.y(), 0.0),
                 fcl::Vector3d(b.x(), b.y(), 0.0));
  m->endModel();
  return m;
}

// The site as FCL objects: group 0 is the boundary, group k + 1 obstacle k.
struct FclSite {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> groups;

  explicit FclSite(const Site& s) {
    groups.push_back(std::make_unique<fcl::CollisionObjectd>(walls_mesh(s.boundary)));
    for (const Polygon& o : s.obstacles)
      groups.push_back(std::make_unique<fcl::CollisionObjectd>(walls_mesh(o)));
  }

  // FCL distance from segment a-b to every group.
  std::vector<double> distances(const Vec2& a, const Vec2& b) const {
    fcl::CollisionObjectd seg(segment_mesh(a, b));
    std::vector<double> out;
    for (const auto& g : groups) {
      fcl::DistanceRequestd req(true);  // nearest points: exact triangle pairs
      fcl::DistanceResultd res;
      fcl::distance(&seg, g.get(), req, res);
      out.push_back(res.min_distance);
    }
    return out;
  }
};

double min_of(const std::vector<double>& d) { return *std::min_element(d.begin(), d.end()); }

std::string describe(const std::vector<double>& d) {
  std::ostringstream os;
  os.precision(12);
  os << "FCL distance to boundary " << d[0];
  for (std::size_t k = 1; k < d.size(); ++k) os << ", obstacle " << k - 1 << " " << d[k];
  return os.str();
}

double tol(double truth) { return kAbs + kRel * truth; }

TEST(RoadmapFclOracle, EdgeClearanceIsTheFclDistance) {
  const auto t0 = std::chrono::steady_clock::now();
  int edges = 0, positive = 0, spokes = 0;
  double worst_abs = 0.0, worst_rel = 0.0, worst_vs_brute = 0.0;
  int worst_seed = -1;
  for (int seed = 0; seed < kSites; ++seed) {
    const Site s = test::random_site(static_cast<std::uint64_t>(seed));
    const Roadmap r = build_roadmap(s.boundary, s.obstacles, {kSpacing, false});
    ASSERT_FALSE(r.edges().empty()) << "seed " << seed;
    const FclSite f(s);
    for (std::size_t i = 0; i < r.edges().size(); ++i) {
      const RoadmapEdge& e = r.edges()[i];
      const Vec2& a = r.vertices()[static_cast<std::size_t>(e.a)];
      const Vec2& b = r.vertices()[static_cast<std::size_t>(e.b)];
      const std::vector<double> d = f.distances(a, b);
      const double fcl_d = min_of(d);
      ++edges;
      const double err = std::abs(e.clearance - fcl_d);
      if (err > worst_abs) {
        worst_abs = err;
        worst_seed = seed;
      }
      if (fcl_d > 0) worst_rel = std::max(worst_rel, err / fcl_d);
      // FCL against the header's brute force too: if this fails, the oracle
      // model (not the roadmap) is wrong.
      worst_vs_brute = std::max(worst_vs_brute, std::abs(fcl_d - test::brute_clearance(s, a, b)));
      ASSERT_NEAR(e.clearance, fcl_d, tol(fcl_d))
          << "seed " << seed << " " << s.kind << " edge " << i << " (" << a.transpose() << ") -> ("
          << b.transpose() << "): reported " << e.clearance << "; " << describe(d);
      // Free: lies in the free face (midpoint test) and touches no wall, except
      // the dead-end spokes of clearance 0 that the sampled GVD leaves where a
      // bisector of two samples meets a wall (at the site's corners, beside a
      // reflex boundary corner, in a hair-thin obstacle/boundary gap): those may
      // touch a wall at one end point only, never along the edge.
      ASSERT_TRUE(test::free_point(s, 0.5 * (a + b)))
          << "seed " << seed << " edge " << i << " inside an obstacle";
      if (fcl_d == 0.0) {
        ++spokes;
        const double t = 1e-6;
        const double inner = min_of(f.distances(a + t * (b - a), b - t * (b - a)));
        const double ends = std::min(min_of(f.distances(a, a)), min_of(f.distances(b, b)));
        ASSERT_GT(inner, 0.0) << "seed " << seed << " edge " << i << " (" << a.transpose()
                              << ") -> (" << b.transpose() << ") runs along or through a wall";
        ASSERT_LE(ends, kAbs) << "seed " << seed << " edge " << i;
        continue;
      }
      ++positive;
    }
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "[fcl oracle] %d edges on %d sites: %d with FCL distance > 0, %d zero-clearance spokes "
      "touching a wall "
      "at one end; largest |reported - FCL| %.3g (seed %d), relative %.3g; largest |FCL - brute| "
      "%.3g; %.2f s\n",
      edges, kSites, positive, spokes, worst_abs, worst_seed, worst_rel, worst_vs_brute, secs);
  EXPECT_GT(edges, 500);
  EXPECT_GT(positive, 500);
  EXPECT_LT(spokes, edges / 20) << "zero-clearance spokes are meant to be rare";
  EXPECT_LT(worst_vs_brute, 1e-9);
}

// A random free point with wall distance > d (by rejection), or false.
bool pick_point(const Site& s, test::Rng& rng, double d, Vec2& out) {
  for (int tries = 0; tries < 1000; ++tries) {
    const Vec2 p(rng.uniform(0.0, 60.0), rng.uniform(0.0, 60.0));
    if (test::free_point(s, p) && test::brute_clearance(s, p, p) > d) {
      out = p;
      return true;
    }
  }
  return false;
}

// Every segment of a found (simplified) path keeps the query's clearance from
// every wall: the roadmap part (all but the first and last segment, which hold
// the start/goal connectors) by the contract of PathQuery::min_clearance, the
// connectors at least min(radius, reported connector_clearance) -- connectors
// are exempt by PathResult's convention. The smallest FCL distance over all
// segments is the smaller of the reported min_clearance and connector_clearance
// (collinear segments merged by the polyline cleanup keep that minimum).
TEST(RoadmapFclOracle, PathSegmentsKeepTheQueryClearance) {
  const auto t0 = std::chrono::steady_clock::now();
  const double radii[] = {0.0, 0.5, 1.0, 1.5};
  int queries = 0, found = 0, segments = 0, roadmap_segments = 0;
  double worst_margin = 1e300;  // smallest FCL distance - radius over roadmap segments
  double worst_report = 0.0;    // largest |min FCL distance - reported minimum| per path
  int exempt = 0;               // paths whose connector comes nearer than the radius
  for (int seed = 0; seed < kSites; ++seed) {
    const Site s = test::random_site(static_cast<std::uint64_t>(seed));
    const Roadmap r = build_roadmap(s.boundary, s.obstacles, {kSpacing, false});
    const FclSite f(s);
    test::Rng rng(static_cast<std::uint64_t>(seed) + 5000);
    for (int q = 0; q < 8; ++q) {
      const double radius = radii[q % 4];
      Vec2 start, goal;
      if (!pick_point(s, rng, radius, start) || !pick_point(s, rng, radius, goal)) continue;
      ++queries;
      const PathResult p = shortest_path(r, {start, goal, radius});
      if (p.status != PathStatus::found) continue;
      ++found;
      ASSERT_GE(p.points.size(), 2u);
      EXPECT_EQ(p.points.front(), start);
      EXPECT_EQ(p.points.back(), goal);
      const std::size_t n = p.points.size() - 1;  // segments
      double smallest = 1e300;
      for (std::size_t i = 0; i < n; ++i) {
        const Vec2& a = p.points[i];
        const Vec2& b = p.points[i + 1];
        const std::vector<double> d = f.distances(a, b);
        const double fcl_d = min_of(d);
        smallest = std::min(smallest, fcl_d);
        ++segments;
        const bool end = i == 0 || i + 1 == n;
        const double need = end ? std::min(radius, p.connector_clearance) : radius;
        ASSERT_GE(fcl_d, need - kAbs)
            << "seed " << seed << " " << s.kind << " radius " << radius << " segment " << i << "/"
            << n << " (" << a.transpose() << ") -> (" << b.transpose() << "); " << describe(d);
        ASSERT_TRUE(test::free_point(s, 0.5 * (a + b)) || fcl_d == 0.0)
            << "seed " << seed << " segment " << i;
        if (!end) {
          ++roadmap_segments;
          ASSERT_GT(fcl_d, 0.0) << "seed " << seed << " segment " << i;
          worst_margin = std::min(worst_margin, fcl_d - radius);
        }
      }
      const double reported = std::min(p.min_clearance, p.connector_clearance);
      worst_report = std::max(worst_report, std::abs(smallest - reported));
      if (p.connector_clearance < radius) ++exempt;
      EXPECT_NEAR(smallest, reported, tol(smallest)) << "seed " << seed << " radius " << radius;
      if (n >= 3) {
        EXPECT_GE(p.min_clearance, radius - kAbs) << "seed " << seed;
      }
    }
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "[fcl oracle] %d queries, %d paths found, %d segments (%d roadmap-part), smallest FCL "
      "distance - radius "
      "on the roadmap part %.3g; largest |FCL - reported| path minimum %.3g; %d paths with a "
      "connector nearer "
      "than the radius; %.2f s\n",
      queries, found, segments, roadmap_segments, worst_margin, worst_report, exempt, secs);
  EXPECT_GT(found, 400);
  EXPECT_GT(roadmap_segments, 1000);
}

}  // namespace
}  // namespace sitesim::planning
