// Walkway preference (site.walkways, planning.off_walkway_factor): a route
// round a block takes the longer way along the walkway only when the factor
// makes the other way dearer, and on random sites without moving bodies the
// chosen route is the cheapest by (length on walkways + factor x length off)
// among the routes the search finds with other factors.
#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"
#include "sitesim/planning/walkways.h"

#include <gtest/gtest.h>

#include <random>
#include <sstream>

namespace sitesim::activities {
namespace {

Scenario load(const std::string& text) {
  LoadResult r = load_scenario_text(text, "walkways.yaml");
  std::string why;
  for (const auto& d : r.diagnostics) why += d.message + "\n";
  EXPECT_TRUE(r.scenario) << why;
  return r.scenario ? *r.scenario : Scenario{};
}

// A block [20, 80] x [10, 50] in a 100 x 60 site; from (10, 40) to (90, 40).
// Over the top: about 15 + 60 + 15 plus the side ways, some 95 to 115 m;
// under it: about 35 + 60 + 35, some 130 to 150 m. The walkway is the U
// under the block (y < 40 at the sides), so the way under it is on the
// walkway and the way over it almost all off it: under costs its length,
// over about f times its own; f = 2 makes under cheaper, f = 1.1 does not.
std::string block(double factor) {
  std::ostringstream y;
  y << R"(sitesim: 2
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
  obstacles:
    - {id: block, rect: {min: [20, 10], max: [80, 50]}}
  walkways:
    - {id: u, polygon: [[0, 0], [100, 0], [100, 40], [80, 40], [80, 10], [20, 10], [20, 40], [0, 40]]}
workers:
  - {id: w, radius: 0.5, speed: 1, trips: [{from: [10, 40], to: [90, 40]}]}
planning: {off_walkway_factor: )"
    << factor << "}\n";
  return y.str();
}

TEST(Walkways, TheWayUnderTheBlockIsTakenOnlyWhenTheFactorSaysSo) {
  const RunResult plain = run_scenario(load(block(1.0)));
  const RunResult low = run_scenario(load(block(1.1)));
  const RunResult high = run_scenario(load(block(2.0)));
  const TripRecord& p = plain.replications[0].trips.at(0);
  const TripRecord& l = low.replications[0].trips.at(0);
  const TripRecord& h = high.replications[0].trips.at(0);
  EXPECT_LT(p.length, 120.0);  // over the top
  EXPECT_NEAR(l.length, p.length, 1e-9);
  EXPECT_GT(h.length, 125.0);  // under the block, on the walkway
  EXPECT_EQ(h.status, planning::PlanStatus::safe);
  // Its arrival is its walk: the factor is a cost, not a slower walk.
  EXPECT_NEAR(h.arrive, h.length / 1.0, 1e-6);
  const planning::Walkways u(
      {{{0, 0}, {100, 0}, {100, 40}, {80, 40}, {80, 10}, {20, 10}, {20, 40}, {0, 40}}});
  const double off_h = u.off_length(h.path), off_p = u.off_length(p.path);
  EXPECT_LT(off_h, 1.0);             // all but the ends on the walkway
  EXPECT_GT(off_p, 0.8 * p.length);  // the top way is off it
  EXPECT_LT(h.length - off_h + 2.0 * off_h,
            p.length - off_p + 2.0 * off_p);  // the cheaper at f = 2
}

TEST(Walkways, RandomSitesWithoutBodiesChooseTheCheapestWeightedRoute) {
  std::mt19937_64 rng(911);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int differing = 0;
  for (int trial = 0; trial < 10; ++trial) {
    std::ostringstream base;
    base << "sitesim: 2\nsite:\n  boundary: [[0, 0], [120, 0], [120, 80], [0, 80]]\n  obstacles:\n";
    for (int k = 0; k < 4; ++k) {
      const double x = 15 + 85 * u(rng), y = 10 + 55 * u(rng), s = 4 + 8 * u(rng);
      base << "    - {id: o" << k << ", rect: {min: [" << x << ", " << y << "], max: [" << x + s
           << ", " << y + s << "]}}\n";
    }
    std::vector<planning::Vec2> line;
    for (int k = 0; k < 4; ++k) line.emplace_back(5 + 110 * u(rng), 5 + 70 * u(rng));
    base << "  walkways:\n    - {id: path, width: 4, polyline: [";
    for (std::size_t k = 0; k < line.size(); ++k)
      base << (k ? ", " : "") << "[" << line[k].x() << ", " << line[k].y() << "]";
    base << "]}\n";
    base << "workers:\n  - id: w\n    radius: 0.5\n    speed: 1.3\n    trips:\n";
    for (int k = 0; k < 5; ++k)
      base << "      - {from: [" << 2 + 10 * u(rng) << ", " << 5 + 70 * u(rng) << "], to: ["
           << 108 + 10 * u(rng) << ", " << 5 + 70 * u(rng) << "], depart: " << k << "}\n";
    std::vector<RunResult> runs;
    const double factors[] = {1.0, 1.5, 3.0};
    for (double f : factors)
      runs.push_back(run_scenario(
          load(base.str() + "planning: {off_walkway_factor: " + std::to_string(f) + "}\n")));
    const Scenario sc = load(base.str());
    const planning::Walkways walk(sc.site.walkways.at(0).area);
    for (std::size_t t = 0; t < runs[0].replications[0].trips.size(); ++t) {
      for (std::size_t i = 0; i < 3; ++i) {
        const TripRecord& mine = runs[i].replications[0].trips[t];
        if (mine.status != planning::PlanStatus::safe) continue;
        const double f = factors[i];
        const double c_mine = mine.length + (f - 1.0) * walk.off_length(mine.path);
        for (std::size_t j = 0; j < 3; ++j) {
          const TripRecord& other = runs[j].replications[0].trips[t];
          if (other.status != planning::PlanStatus::safe) continue;
          const double c_other = other.length + (f - 1.0) * walk.off_length(other.path);
          // The search's routes are thinned walks of roadmap arcs: a few
          // centimetres of slack for the thinning of a route's two ends.
          EXPECT_LE(c_mine, c_other + 0.05)
              << "trial " << trial << " trip " << t << " f " << f << " vs " << factors[j];
          differing += std::abs(mine.length - other.length) > 1e-6 ? 1 : 0;
        }
      }
    }
  }
  EXPECT_GT(differing, 0);  // some factor changes some route
}

}  // namespace
}  // namespace sitesim::activities
