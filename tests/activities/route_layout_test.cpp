// Equipment routes and fleet travel legs against every obstacle that can be
// present while they are driven (docs/scenario-format.md section 10): located
// errors naming both places, the timing that clears a leg, and seeded random
// layouts against a brute-force oracle (exact times, every leg x obstacle).
#include "sitesim/activities/loader.h"

#include "sitesim/planning/geometry.h"

#include <gtest/gtest.h>

#include <random>
#include <sstream>

namespace sitesim::activities {
namespace {

std::vector<Diagnostic> of(const std::vector<Diagnostic>& all, Diagnostic::Severity s) {
  std::vector<Diagnostic> out;
  for (const auto& d : all)
    if (d.severity == s) out.push_back(d);
  return out;
}
std::vector<Diagnostic> errors(const LoadResult& r) {
  return of(r.diagnostics, Diagnostic::Severity::error);
}

std::string dump(const LoadResult& r) {
  std::string out;
  for (const auto& d : r.diagnostics) out += d.to_string() + "\n";
  return out;
}

// A 100 x 100 site with a lane along y = 50 and a pad on it that activities put up.
const std::string kSite = R"(sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {west: [5, 50], east: [95, 50]}
  obstacles:
    - {id: pad, rect: {min: [40, 45], max: [60, 55]}, initially: absent}
)";

TEST(RouteLayout, FleetLegThroughAnObstacleAddedDuringItsWorkIsAnErrorNamingBoth) {
  const std::string text = kSite + R"(resources: {loader: {capacity: 1}}
fleets:
  - id: trucks
    count: 1
    radius: 1
    speed: 5
    start_at: west
    cycle:
      - {use: loader, duration: 60}
      - {travel: [west, east]}
      - {travel: [east, west]}
activities:
  - {id: haul, work: {fleet: trucks, cycles: 10}}
  - {id: pump, duration: 1h, layout: {add: [pad]}}
)";
  const LoadResult r = load_scenario_text(text, "lane.yaml");
  ASSERT_FALSE(r.scenario);
  const auto e = errors(r);
  ASSERT_EQ(e.size(), 2u) << dump(r);
  EXPECT_EQ(e[0].line, 16);  // the first point of each travel leg
  EXPECT_EQ(e[0].path, "fleets[0].cycle[1].travel[0]");
  EXPECT_EQ(e[1].path, "fleets[0].cycle[2].travel[0]");
  for (const auto& d : e) {
    EXPECT_NE(
        d.message.find(
            "leg 0 of the route crosses obstacle 'pad' (site.obstacles[0] at line 6, column 7)"),
        std::string::npos)
        << d.message;
    EXPECT_NE(d.message.find("activity 'pump' (line 20, column 5) adds"), std::string::npos)
        << d.message;
  }
}

TEST(RouteLayout, FleetIsClearedWhenTheObstacleProvablyComesAfterOrGoesBefore) {
  // pad: added when the haul has finished (its on_finish, and by a successor);
  // fence: removed by the site preparation that the haul waits for, of unbounded duration.
  const std::string text = R"(sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {west: [5, 50], east: [95, 50]}
  obstacles:
    - {id: pad, rect: {min: [40, 45], max: [60, 55]}, initially: absent}
    - {id: fence, rect: {min: [70, 40], max: [72, 60]}}
    - {id: hoarding, rect: {min: [20, 40], max: [22, 60]}, initially: absent}
resources: {loader: {capacity: 1}}
fleets:
  - {id: trucks, count: 2, radius: 1, speed: 5, start_at: west, cycle: [{use: loader, duration: 60}, {travel: [west, east, west]}]}
activities:
  - {id: prep, duration: {exponential: {mean: 1h}}, layout: {remove: [fence]}}
  - {id: haul, after: [prep], work: {fleet: trucks, cycles: 10}, on_finish: {add: [pad]}}
  - {id: fit-out, after: [haul], duration: 1d, layout: {add: [hoarding]}}
)";
  const LoadResult r = load_scenario_text(text, "ordered.yaml");
  EXPECT_TRUE(r.scenario) << dump(r);
  EXPECT_TRUE(errors(r).empty()) << dump(r);
}

TEST(RouteLayout, FleetWithoutOrderingIsCheckedConservatively) {
  // (Removed at t = 0 by an activity without predecessors it would be gone
  // before any unit drives: that case is cleared, see the random oracle.)
  // The same fence removed by an activity the haul does not wait for, after a survey of unbounded length.
  const std::string text = R"(sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {west: [5, 50], east: [95, 50]}
  obstacles:
    - {id: fence, rect: {min: [70, 40], max: [72, 60]}}
resources: {loader: {capacity: 1}}
fleets:
  - {id: trucks, count: 1, radius: 1, speed: 5, start_at: west, cycle: [{use: loader, duration: 60}, {travel: [west, east, west]}]}
activities:
  - {id: survey, duration: {exponential: {mean: 1h}}}
  - {id: prep, after: [survey], duration: 1h, layout: {remove: [fence]}}
  - {id: haul, work: {fleet: trucks, cycles: 10}}
)";
  const LoadResult r = load_scenario_text(text, "unordered.yaml");
  const auto e = errors(r);
  ASSERT_EQ(e.size(), 2u) << dump(r);  // there and back
  EXPECT_NE(e[0].message.find("present from the start"), std::string::npos) << e[0].message;
  EXPECT_EQ(e[0].path, "fleets[0].cycle[1].travel[0]");
  EXPECT_EQ(e[1].path, "fleets[0].cycle[1].travel[1]");
}

TEST(RouteLayout, TheDriveToAFleetRoutesFirstPointIsChecked) {
  // start_at is south of the hut, the route north of it: the first drive crosses it.
  const std::string text = R"(sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {yard: [50, 10], a: [10, 90], b: [90, 90]}
  obstacles:
    - {id: hut, rect: {min: [30, 30], max: [70, 60]}}
fleets:
  - {id: trucks, count: 1, radius: 1, speed: 5, start_at: yard, cycle: [{travel: [[50, 90], b, a]}]}
activities:
  - {id: haul, work: {fleet: trucks, cycles: 3}}
)";
  const LoadResult r = load_scenario_text(text, "approach.yaml");
  const auto e = errors(r);
  ASSERT_EQ(e.size(), 1u) << dump(r);
  EXPECT_EQ(e[0].path, "fleets[0].cycle[0].travel[0]");
  EXPECT_NE(e[0].message.find(
                "the drive from start_at to the route's first point crosses obstacle 'hut'"),
            std::string::npos)
      << e[0].message;
}

TEST(RouteLayout, ScriptedEquipmentDoneBeforeTheObstacleComesIsFine) {
  // 90 m at 1 m/s from t = 0: done at 90 s; the pad comes at 100 s (fixed), or from 80 s (uniform).
  auto scenario = [&](const std::string& wait) {
    return kSite + "equipment:\n  - {id: roller, radius: 1, speed: 1, route: [west, east]}\n" +
           "activities:\n  - {id: wait, duration: " + wait + "}\n" +
           "  - {id: pump, after: [wait], duration: 1h, layout: {add: [pad]}}\n";
  };
  EXPECT_TRUE(load_scenario_text(scenario("100"), "late.yaml").scenario);
  const LoadResult r = load_scenario_text(scenario("{uniform: {min: 80, max: 200}}"), "early.yaml");
  const auto e = errors(r);
  ASSERT_EQ(e.size(), 1u) << dump(r);
  EXPECT_EQ(e[0].path, "equipment[0].route[0]");
  EXPECT_EQ(e[0].line, 8);
}

TEST(RouteLayout, ObstacleRemovedBeforeTheEquipmentStartsIsFine) {
  // The fence comes down when `strip` starts, at 100 s; the roller crosses it 40 s after its start.
  const std::string base = R"(sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  obstacles:
    - {id: fence, rect: {min: [48, 20], max: [52, 80]}}
equipment:
  - {id: roller, radius: 1, speed: 1, route: [[10, 50], [90, 50]], start: START}
activities:
  - {id: wait, duration: 100}
  - {id: strip, after: [wait], duration: 100, layout: {remove: [fence]}}
)";
  auto with = [&](const std::string& start) {
    std::string t = base;
    t.replace(t.find("START"), 5, start);
    return load_scenario_text(t, "strip.yaml");
  };
  const LoadResult early = with("50");
  ASSERT_EQ(errors(early).size(), 1u) << dump(early);
  EXPECT_NE(errors(early)[0].message.find("present from the start"), std::string::npos);
  EXPECT_TRUE(errors(with("100")).empty()) << dump(with("100"));
  EXPECT_TRUE(with("150").scenario) << dump(with("150"));
}

TEST(RouteLayout, LoopClosingLegAndRepeatingPatternsCountForTheWholeRun) {
  const std::string text = kSite + R"(equipment:
  - {id: sweeper, radius: 1, speed: 2, pattern: loop, route: [[30, 20], [70, 20], [50, 50]]}
activities:
  - {id: wait, duration: 1d}
  - {id: pump, after: [wait], duration: 1h, layout: {add: [pad]}}
)";
  const LoadResult r = load_scenario_text(text, "loop.yaml");
  const auto e = errors(r);
  ASSERT_EQ(e.size(), 2u) << dump(r);  // [70,20] -> [50,50] and the closing leg [50,50] -> [30,20]
  EXPECT_NE(e[0].message.find("leg 1 of the route"), std::string::npos);
  EXPECT_NE(e[1].message.find("leg 2 of the route"), std::string::npos);
  EXPECT_EQ(e[1].path, "equipment[0].route[2]");
}

TEST(RouteLayout, OnlyTheCentrelineCountsNotTheFootprint) {
  // The lane runs 2 below the hut: a radius of 3 reaches over its edge, which
  // is allowed (as in the paper's case study); along the edge is allowed too.
  for (const std::string y : {"50", "52"}) {
    const std::string text = std::string(R"(sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  obstacles:
    - {id: hut, rect: {min: [40, 52], max: [60, 70]}}
equipment:
  - {id: roller, radius: 3, speed: 1, route: [[10, Y], [90, Y]]}
)");
    std::string t = text;
    for (std::size_t at; (at = t.find('Y')) != std::string::npos;) t.replace(at, 1, y);
    const LoadResult r = load_scenario_text(t, "edge.yaml");
    EXPECT_TRUE(r.scenario) << dump(r);
    EXPECT_TRUE(r.diagnostics.empty()) << dump(r);
  }
}

// Random layouts: obstacle k (a rectangle) is put up by activity a_k from
// D_k to D_k + E_k (fixed durations, so exact), and one scripted body drives a
// random route once from `start`. The oracle: leg i x obstacle k is an error
// exactly when the centreline enters the rectangle (a brute-force scan of
// its edges) while [t_i, t_i + len_i / v] meets (D_k, D_k + E_k), or the
// obstacle is present from the start.
TEST(RouteLayout, RandomLayoutsAgreeWithABruteForceOracle) {
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int flagged_total = 0;
  for (int c = 0; c < 60; ++c) {
    const int n_obs = 1 + static_cast<int>(u(rng) * 6);
    std::vector<planning::Polygon> rects;
    std::vector<double> begin, end;
    std::vector<bool> initial;
    std::ostringstream y;
    y << "sitesim: 1\nsite:\n  boundary: [[0, 0], [1000, 0], [1000, 1000], [0, 1000]]\n  "
         "obstacles:\n";
    for (int k = 0; k < n_obs; ++k) {
      // Columns of width 60 at x = 100 + 140 k: disjoint, so never overlapping.
      const double x0 = 100 + 140 * k + 10 * u(rng), y0 = 100 + 500 * u(rng),
                   y1 = y0 + 50 + 300 * u(rng);
      rects.push_back({{x0, y0}, {x0 + 50, y0}, {x0 + 50, y1}, {x0, y1}});
      initial.push_back(u(rng) < 0.2);
      y << "    - {id: o" << k << ", rect: {min: [" << x0 << ", " << y0 << "], max: [" << x0 + 50
        << ", " << y1 << "]}" << (initial.back() ? "" : ", initially: absent") << "}\n";
    }
    // Route points in the free gaps between the columns (x = 100 + 140 k - 20).
    const int n_pts = 2 + static_cast<int>(u(rng) * 5);
    std::vector<Vec2> pts;
    for (int i = 0; i < n_pts; ++i) {
      const int gap = static_cast<int>(u(rng) * (n_obs + 1));
      pts.emplace_back(100 + 140 * gap - 25 + 10 * u(rng), 20 + 960 * u(rng));
    }
    const double speed = 1 + 9 * u(rng), start = 300 * u(rng);
    y << "equipment:\n  - {id: body, radius: 0.5, speed: " << speed << ", start: " << start
      << ", route: [";
    for (int i = 0; i < n_pts; ++i)
      y << (i ? ", " : "") << "[" << pts[i].x() << ", " << pts[i].y() << "]";
    y << "]}\nactivities:\n";
    for (int k = 0; k < n_obs; ++k) {
      begin.push_back(1 + 600 * u(rng));
      end.push_back(begin.back() + 1 + 600 * u(rng));
      y << "  - {id: w" << k << ", duration: " << begin.back() << "}\n";
      y << "  - {id: a" << k << ", after: [w" << k << "], duration: " << end.back() - begin.back();
      if (!initial[static_cast<std::size_t>(k)])
        y << ", layout: {add: [o" << k << "]}, on_finish: {remove: [o" << k << "]}";
      y << "}\n";
    }
    int expected = 0;
    double t = start;
    for (int i = 0; i + 1 < n_pts; ++i) {
      const planning::Segment leg{pts[i], pts[i + 1]};
      const double t1 = t + (pts[i + 1] - pts[i]).norm() / speed;
      for (int k = 0; k < n_obs; ++k) {
        const bool crosses = planning::crosses_interior(leg, rects[static_cast<std::size_t>(k)]);
        const bool meets = initial[static_cast<std::size_t>(k)] || (t1 > begin[k] && t < end[k]);
        expected += crosses && meets ? 1 : 0;
      }
      t = t1;
    }
    const LoadResult r = load_scenario_text(y.str(), "random.yaml");
    int got = 0;
    for (const auto& d : errors(r))
      got += d.message.find("crosses obstacle") != std::string::npos ? 1 : 0;
    EXPECT_EQ(got, expected) << "case " << c << "\n" << y.str() << dump(r);
    EXPECT_EQ(errors(r).size(), static_cast<std::size_t>(got)) << dump(r);  // no other error
    flagged_total += expected;
  }
  EXPECT_GT(flagged_total, 10);  // the cases do exercise crossings
}

}  // namespace
}  // namespace sitesim::activities
