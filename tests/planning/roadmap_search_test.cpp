// The roadmap search (sipp_search.cpp) against independent references: the
// per-trip region index against forbidden_regions, the sweep's arrivals
// against sweep_levels, and the search against a brute-force time-expanded
// search on the same roadmap (roadmap_search_oracle.h), with every plan it
// calls safe sampled every 0.01 s against every body and obstacle.
#include "region_index.h"
#include "roadmap_search_oracle.h"
#include "velocity_internal.h"
#include "velocity_oracle.h"

#include "sitesim/planning/roadmap_search.h"
#include "sitesim/planning/velocity_plan.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <random>
#include <thread>
#include <vector>

namespace sitesim::planning {
namespace {

Polygon box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

TEST(RegionIndex, GivesTheRegionsOfForbiddenRegions) {
  std::mt19937 rng(11);
  std::size_t outside = 0;
  for (int i = 0; i < 200; ++i) {
    const auto in = oracle::random_instance(rng);
    const RegionQuery q{in.rw, in.buffer, in.v, in.depart, 200.0};
    const detail::RegionIndex index(in.bodies, q);
    const auto want = forbidden_regions(in.path, in.bodies, q);
    for (const double until : {q.horizon, in.depart + 0.5 * in.path.length() / in.v + 3.0}) {
      // The index gives forbidden_regions' pieces (the same values, in order)
      // but only those the worker can meet: a region entirely before the
      // worker can reach its segment, or after `until`, is left out. Every
      // other one is given (the box is the region's exact t-extent).
      const auto got = index.regions(in.path, in.depart, until);
      std::size_t k = 0, needed = 0;
      for (const RegionPiece& w : want) {
        const double reach = in.depart + in.path.cum()[w.segment] / in.v;
        const bool meets = w.box.t_max >= reach && w.box.t_min <= until && reach <= until;
        needed += meets;
        if (k < got.size() && std::tie(got[k].body, got[k].segment, got[k].piece) ==
                                  std::tie(w.body, w.segment, w.piece)) {
          EXPECT_EQ(got[k].box.t_min, w.box.t_min) << i;
          EXPECT_EQ(got[k].e, w.e) << i;
          ++k;
        } else {
          EXPECT_FALSE(meets) << i << ": a piece the worker can meet is missing";
        }
      }
      EXPECT_EQ(k, got.size()) << i << ": a piece forbidden_regions does not give";
      outside += want.size() - needed;
      // Widening the window gives the missing pieces exactly once.
      if (until < q.horizon) {
        auto both = index.regions(in.path, in.depart, until);
        for (const RegionPiece& p : index.regions_after(in.path, in.depart, until, q.horizon))
          both.push_back(p);
        const auto all = index.regions(in.path, in.depart, q.horizon);
        ASSERT_EQ(both.size(), all.size()) << i;
        std::sort(both.begin(), both.end(), [](const RegionPiece& x, const RegionPiece& y) {
          return std::tie(x.body, x.segment, x.piece) < std::tie(y.body, y.segment, y.piece);
        });
        for (std::size_t j = 0; j < all.size(); ++j)
          EXPECT_EQ(std::tie(both[j].body, both[j].segment, both[j].piece),
                    std::tie(all[j].body, all[j].segment, all[j].piece))
              << i;
      }
    }
  }
  EXPECT_GT(outside, 0u);  // the filter is exercised
}

TEST(SweepArrivals, LowestArrivalIsTheSweepsAndGapsAreOrderedAndFree) {
  std::mt19937 rng(2024);
  int several = 0;
  for (int i = 0; i < 300; ++i) {
    const auto in = oracle::random_instance(rng);
    const double horizon = 400.0, L = in.path.length();
    const auto pieces =
        forbidden_regions(in.path, in.bodies, {in.rw, in.buffer, in.v, in.depart, horizon});
    const auto plan = detail::sweep_levels(pieces, L, in.v, in.depart, horizon);
    const auto gaps = detail::sweep_arrivals(pieces, L, in.v, in.depart, horizon);
    ASSERT_EQ(plan.has_value(), !gaps.empty()) << i;
    if (!plan) continue;
    EXPECT_NEAR(gaps.front().lo, plan->levels.back(), 1e-9) << i;
    several += gaps.size() > 1;
    for (std::size_t k = 0; k < gaps.size(); ++k) {
      EXPECT_LT(gaps[k].lo, gaps[k].hi) << i;
      if (k) {
        EXPECT_GE(gaps[k].lo, gaps[k - 1].hi) << i;
      }
      // The end point is free at each gap's earliest arrival.
      const double t = gaps[k].lo + L / in.v;
      for (const auto& b : in.bodies) {
        const double R = in.rw + b.radius + in.buffer;
        EXPECT_GE((in.path.position(L) - b.trajectory.position(t)).norm(), R * (1 - 1e-6)) << i;
      }
    }
  }
  EXPECT_GT(several, 30);  // the later gaps are exercised
}

struct Site {
  Polygon boundary;
  std::vector<Polygon> obstacles;
};

Site random_site(std::mt19937& rng) {
  std::uniform_real_distribution<double> c(6.0, 24.0), half(1.5, 4.0);
  Site s{box(0, 0, 30, 30), {}};
  const int n = 2 + static_cast<int>(rng() % 3);
  for (int k = 0; k < n; ++k) {
    const double x = c(rng), y = c(rng), w = half(rng), h = half(rng);
    s.obstacles.push_back(box(x - w, y - h, x + w, y + h));
  }
  return s;
}

std::vector<MovingBody> random_bodies(std::mt19937& rng, const Site& s) {
  std::uniform_real_distribution<double> xy(0.0, 30.0), sp(0.5, 2.5), rad(0.5, 1.5), u(0.0, 1.0);
  std::vector<MovingBody> out;
  const int moving = 2 + static_cast<int>(rng() % 4), standing = static_cast<int>(rng() % 3);
  for (int b = 0; b < moving; ++b) {
    RouteMotion m;
    for (int k = 2 + static_cast<int>(rng() % 2); k > 0; --k)
      m.route.emplace_back(xy(rng), xy(rng));
    m.speed = sp(rng);
    m.pattern = MotionPattern::back_and_forth;
    m.start = 10.0 * u(rng);
    m.dwell = u(rng) < 0.3 ? 3.0 * u(rng) : 0.0;
    out.push_back({"m" + std::to_string(b), rad(rng), route_trajectory(m, 300.0)});
  }
  for (int b = 0; b < standing; ++b) {
    Vec2 p(xy(rng), xy(rng));
    out.push_back({"s" + std::to_string(b), rad(rng), {{{0.0, p}}}});
  }
  (void)s;
  return out;
}

// Every 0.01 s of the plan: clear of every body (R (1 - 1e-6)) and of every obstacle.
void expect_clear(const WorkerPath& path, const VelocityPlan& plan,
                  const std::vector<MovingBody>& bodies, double rw, double buffer, const Site& site,
                  int instance) {
  const Trajectory tr = plan_trajectory(path, plan);
  for (double t = plan.depart; t <= plan.arrive; t += 0.01) {
    const Vec2 p = tr.position(t);
    for (const auto& b : bodies) {
      const double R = rw + b.radius + buffer;
      ASSERT_GE((p - b.trajectory.position(t)).norm(), R * (1 - 1e-6))
          << instance << " body " << b.id << " t " << t;
    }
    for (const Polygon& o : site.obstacles) ASSERT_NE(locate(p, o, 0.0), Side::inside) << instance;
  }
}

// SITESIM_ORACLE_DEBUG=N prints instance N (bodies, the search's route, the grid's plan).
TEST(RoadmapSearchOracle, NeverLaterThanTheTimeExpandedGridAndEverySafePlanIsClear) {
  std::mt19937 rng(7);
  int instances = 0, planned = 0, off_shortest = 0, grid_only_none = 0;
  std::uniform_real_distribution<double> xy(1.0, 29.0), u(0.0, 1.0);
  while (instances < 300) {
    const Site site = random_site(rng);
    const Roadmap roadmap = build_roadmap(site.boundary, site.obstacles, {2.0, false});
    const double rw = 0.3 + 0.3 * u(rng), v = 1.0 + u(rng), buffer = 0.3 * u(rng),
                 depart = 5.0 * u(rng);
    const Vec2 start(xy(rng), xy(rng)), goal(xy(rng), xy(rng));
    PathQuery q{start, goal, rw, false};
    const PathResult sp = shortest_path(roadmap, q);
    if (sp.status != PathStatus::found || sp.points.size() < 4) continue;
    const auto bodies = random_bodies(rng, site);
    const double horizon = depart + 1.5 * sp.length / v + 40.0;
    const double dt = 0.1;
    const auto tg = oracle::time_graph(roadmap, start, sp.points[1], goal,
                                       sp.points[sp.points.size() - 2], rw, v * dt);
    if (!tg) continue;
    ++instances;
    RoadmapSearch search(roadmap, q);
    ASSERT_EQ(search.status(), PathStatus::found);
    EXPECT_NEAR(search.shortest().length, sp.length, 1e-6 * sp.length) << instances;
    const auto route = search.earliest(bodies, {rw, v, buffer, depart, horizon});
    const auto grid = oracle::time_expanded_arrival(*tg, bodies, rw, buffer, v, depart, dt, horizon,
                                                    oracle::max_body_speed(bodies));
    if (const char* dbg = std::getenv("SITESIM_ORACLE_DEBUG"); dbg && std::atoi(dbg) == instances) {
      std::vector<std::pair<double, Vec2>> tr;
      oracle::time_expanded_arrival(*tg, bodies, rw, buffer, v, depart, dt, horizon,
                                    oracle::max_body_speed(bodies), &tr);
      std::printf("rw %g v %g buffer %g depart %g horizon %g\n", rw, v, buffer, depart, horizon);
      for (const auto& b : bodies) {
        std::printf("body %s r %g:", b.id.c_str(), b.radius);
        for (const auto& k : b.trajectory.knots) std::printf(" (%g %g %g)", k.t, k.p.x(), k.p.y());
        std::printf("\n");
      }
      if (route) {
        std::printf("search %g:", route->arrive);
        for (const Vec2& p : route->points) std::printf(" (%g %g)", p.x(), p.y());
        std::printf("\n");
      }
      std::printf("grid:");
      Vec2 last(1e9, 1e9);
      for (const auto& [t, p] : tr) {
        if ((p - last).norm() > 1e-12) std::printf(" [%g (%g %g)]", t, p.x(), p.y());
        last = p;
      }
      std::printf("\n");
    }
    if (grid) {
      ASSERT_TRUE(route) << instances << ": the grid arrives at " << *grid;
      EXPECT_LE(route->arrive, *grid + 1e-6) << instances;
    } else if (route) {
      ++grid_only_none;
    }
    if (!route) continue;
    ++planned;
    off_shortest += route->points != search.shortest().points;
    const WorkerPath path(route->points);
    EXPECT_NEAR(path.length(), route->length, 1e-9 * (1 + route->length)) << instances;
    PlanOptions o;
    o.safety_buffer = buffer;
    o.horizon = horizon;
    const VelocityPlan plan = plan_velocity(path, bodies, rw, v, depart, o);
    ASSERT_EQ(plan.status, PlanStatus::safe) << instances;
    EXPECT_NEAR(plan.arrive, route->arrive, 1e-6) << instances;
    expect_clear(path, plan, bodies, rw, buffer, site, instances);
    // The search's own executed plan (on its body index, without the pieces
    // no plan arriving by its arrival meets) is plan_velocity's: the same
    // arrival and wait to the bit, the same segments (a stop place may differ
    // in the last bits: the sweep's iterative deepening stops at another
    // cutoff when far pieces are absent, and the staircase's bisection
    // follows the pieces it sees) and sampled clear on its own.
    ASSERT_EQ(route->plan.status, PlanStatus::safe) << instances;
    EXPECT_EQ(route->plan.arrive, plan.arrive) << instances;
    EXPECT_EQ(route->plan.wait, plan.wait) << instances;
    ASSERT_EQ(route->plan.segments.size(), plan.segments.size()) << instances;
    for (std::size_t k = 0; k < plan.segments.size(); ++k) {
      EXPECT_EQ(route->plan.segments[k].action, plan.segments[k].action) << instances;
      EXPECT_NEAR(route->plan.segments[k].t0, plan.segments[k].t0, 1e-9) << instances;
      EXPECT_NEAR(route->plan.segments[k].s1, plan.segments[k].s1, 1e-9) << instances;
    }
    expect_clear(path, route->plan, bodies, rw, buffer, site, instances);
  }
  EXPECT_GT(planned, 200);
  EXPECT_GT(off_shortest, 20);  // instances where leaving the shortest route pays
  RecordProperty("planned", planned);
  RecordProperty("off_shortest", off_shortest);
  RecordProperty("grid_none_search_found", grid_only_none);
}

// The thinned chains are kept with the roadmap and shared by later trips:
// a search on a warm roadmap (several threads at once, as with --jobs) gives
// the same route and arrival as on a freshly built copy of it.
TEST(RoadmapSearch, WarmChainsGiveTheSameRoutesAsAFreshRoadmap) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> xy(1.0, 29.0), u(0.0, 1.0);
  int compared = 0;
  for (int i = 0; i < 40; ++i) {
    const Site site = random_site(rng);
    const Roadmap warm = build_roadmap(site.boundary, site.obstacles, {2.0, false});
    const auto bodies = random_bodies(rng, site);
    const double rw = 0.3 + 0.3 * u(rng), v = 1.0 + u(rng);
    std::vector<PathQuery> queries;
    for (int k = 0; k < 6; ++k)
      queries.push_back({{xy(rng), xy(rng)}, {xy(rng), xy(rng)}, rw, true});
    const RoadmapTrip trip{rw, v, 0.1, 0.0, 300.0};
    // Warm the roadmap's chains from two threads at once.
    std::vector<std::optional<RoadmapRoute>> first(queries.size());
    std::vector<std::thread> threads;
    for (int t = 0; t < 2; ++t) {
      threads.emplace_back([&, t] {
        for (std::size_t k = static_cast<std::size_t>(t); k < queries.size(); k += 2) {
          RoadmapSearch s(warm, queries[k]);
          if (s.status() == PathStatus::found) first[k] = s.earliest(bodies, trip);
        }
      });
    }
    for (auto& th : threads) th.join();
    for (std::size_t k = 0; k < queries.size(); ++k) {
      const Roadmap fresh = build_roadmap(site.boundary, site.obstacles, {2.0, false});
      RoadmapSearch again(warm, queries[k]), cold(fresh, queries[k]);
      ASSERT_EQ(again.status(), cold.status());
      if (cold.status() != PathStatus::found) continue;
      const auto a = again.earliest(bodies, trip), c = cold.earliest(bodies, trip);
      ASSERT_EQ(a.has_value(), c.has_value()) << i << " " << k;
      ASSERT_EQ(first[k].has_value(), c.has_value()) << i << " " << k;
      if (!c) continue;
      EXPECT_EQ(a->points, c->points) << i << " " << k;
      EXPECT_EQ(first[k]->points, c->points) << i << " " << k;
      EXPECT_EQ(a->arrive, c->arrive) << i << " " << k;
      EXPECT_EQ(first[k]->arrive, c->arrive) << i << " " << k;
      ++compared;
    }
  }
  EXPECT_GT(compared, 100);
}

TEST(RoadmapSearch, WithoutBodiesWalksTheShortestRoute) {
  const Roadmap roadmap = build_roadmap(box(0, 0, 40, 30), {box(10, 10, 30, 20)}, {2.0, false});
  RoadmapSearch search(roadmap, {{2, 15}, {38, 15}, 0.5});
  ASSERT_EQ(search.status(), PathStatus::found);
  const auto r = search.earliest({}, {0.5, 1.5, 0.0, 10.0, 1e4});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->points, search.shortest().points);
  EXPECT_NEAR(r->arrive, 10.0 + search.shortest().length / 1.5, 1e-9);
  EXPECT_EQ(r->waits, 0);
}

TEST(RoadmapSearch, TakesTheOtherSideOfABlockWhenAStandingBodyBlocksOne) {
  // A block in the middle: two ways round; a body stands on the southern one.
  const Roadmap roadmap = build_roadmap(box(0, 0, 40, 30), {box(10, 8, 30, 22)}, {2.0, false});
  RoadmapSearch search(roadmap, {{2, 14}, {38, 14}, 0.5});
  ASSERT_EQ(search.status(), PathStatus::found);
  const bool south = search.shortest().points[2].y() < 15.0;
  const MovingBody standing{"forklift", 1.5, {{{0.0, Vec2(20, south ? 4 : 26)}}}};
  const auto r = search.earliest({standing}, {0.5, 1.5, 0.0, 0.0, 1e3});
  ASSERT_TRUE(r);
  double y = 0.0;
  for (const Vec2& p : r->points) y += p.y() - 15.0;
  EXPECT_EQ(y > 0.0, south);  // round the other side
  EXPECT_EQ(r->waits, 0);
}

TEST(RoadmapSearch, UnreachableEndsSaySo) {
  const Roadmap roadmap = build_roadmap(box(0, 0, 40, 30), {box(10, 10, 30, 20)}, {2.0, false});
  EXPECT_EQ(RoadmapSearch(roadmap, {{15, 15}, {38, 15}, 0.5}).status(), PathStatus::start_blocked);
  EXPECT_EQ(RoadmapSearch(roadmap, {{2, 15}, {50, 15}, 0.5}).status(), PathStatus::goal_blocked);
  RoadmapSearch blocked(roadmap, {{2, 15}, {38, 15}, 0.5});
  const MovingBody on_goal{"truck", 2.0, {{{0.0, Vec2(38, 15)}}}};
  EXPECT_FALSE(blocked.earliest({on_goal}, {0.5, 1.5, 0.0, 0.0, 1e3}));
}

}  // namespace
}  // namespace sitesim::planning

namespace sitesim::planning {
namespace {

// least_exposure_plan is plan_velocity's fallback without the sweep: on every
// random instance where plan_velocity finds no safe plan, the same plan.
TEST(LeastExposurePlan, IsPlanVelocitysPlanWhenNoSafePlanExists) {
  std::mt19937 rng(5);
  int unavoidable = 0;
  for (int i = 0; i < 400; ++i) {
    const auto in = oracle::random_instance(rng);
    PlanOptions o;
    o.safety_buffer = in.buffer;
    o.horizon = in.depart + 1.2 * in.path.length() / in.v + 5.0;  // short: many have no safe plan
    const VelocityPlan want = plan_velocity(in.path, in.bodies, in.rw, in.v, in.depart, o);
    if (want.status == PlanStatus::safe) continue;
    ++unavoidable;
    const VelocityPlan got = least_exposure_plan(in.path, in.bodies, in.rw, in.v, in.depart, o);
    EXPECT_EQ(got.status, PlanStatus::unavoidable) << i;
    EXPECT_EQ(got.arrive, want.arrive) << i;
    EXPECT_EQ(got.wait, want.wait) << i;
    ASSERT_EQ(got.segments.size(), want.segments.size()) << i;
    for (std::size_t k = 0; k < got.segments.size(); ++k) {
      EXPECT_EQ(got.segments[k].t0, want.segments[k].t0) << i;
      EXPECT_EQ(got.segments[k].s1, want.segments[k].s1) << i;
    }
  }
  EXPECT_GT(unavoidable, 50);
}

}  // namespace
}  // namespace sitesim::planning
