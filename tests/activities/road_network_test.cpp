// site.roads (docs/scenario-format.md "Roads"): the shortest open lane route
// against a brute force over every simple path of seeded random road graphs
// (with an independent test of which legs an obstacle blocks), and at run
// level a blocked lane forcing the other way, a one-way lane, a unit
// waiting for a lane to open, and one left waiting.
#include "road_network.h"

#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <sstream>

namespace sitesim::activities {
namespace {

using detail::RoadNetwork;

// Does segment ab enter the open box's interior? Clip it to the closed box
// (Liang-Barsky); the chord then meets the interior exactly when its
// midpoint is interior (a convex set: a chord touching the interior has its
// relative interior inside).
bool enters_box(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0.0) {
      if (a[axis] < lo[axis] || a[axis] > hi[axis]) return false;
      continue;
    }
    double u = (lo[axis] - a[axis]) / d[axis], v = (hi[axis] - a[axis]) / d[axis];
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
  }
  if (!(t0 < t1)) return false;
  const Vec2 m = a + d * (0.5 * (t0 + t1));
  const double eps = 1e-9;
  return m.x() > lo.x() + eps && m.x() < hi.x() - eps && m.y() > lo.y() + eps &&
         m.y() < hi.y() - eps;
}

struct Case {
  std::vector<NamedPoint> points;
  std::vector<RoadLane> lanes;
  std::vector<Obstacle> obstacles;
  std::vector<std::pair<Vec2, Vec2>> boxes;
  std::vector<bool> present;
};

Case random_case(std::mt19937& gen) {
  std::uniform_real_distribution<double> coord(0.0, 100.0);
  Case c;
  const int n = std::uniform_int_distribution<int>(2, 7)(gen);
  for (int i = 0; i < n; ++i)
    c.points.push_back({"p" + std::to_string(i), {coord(gen), coord(gen)}});
  std::uniform_int_distribution<int> pick(0, n - 1);
  const int lanes = std::uniform_int_distribution<int>(1, 9)(gen);
  for (int l = 0; l < lanes; ++l) {
    RoadLane lane;
    lane.one_way = std::bernoulli_distribution(0.3)(gen);
    const int len = std::uniform_int_distribution<int>(2, 4)(gen);
    for (int k = 0; k < len; ++k) {
      const auto p = static_cast<std::size_t>(pick(gen));
      if (!lane.points.empty() && lane.points.back() == p) continue;
      lane.points.push_back(p);
    }
    if (lane.points.size() >= 2) c.lanes.push_back(lane);
  }
  const int obstacles = std::uniform_int_distribution<int>(0, 3)(gen);
  for (int k = 0; k < obstacles; ++k) {
    const Vec2 lo{coord(gen), coord(gen)};
    const Vec2 hi = lo + Vec2{std::uniform_real_distribution<double>(2.0, 30.0)(gen),
                              std::uniform_real_distribution<double>(2.0, 30.0)(gen)};
    Obstacle o;
    o.id = "o" + std::to_string(k);
    o.polygon = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
    c.obstacles.push_back(o);
    c.boxes.emplace_back(lo, hi);
    c.present.push_back(std::bernoulli_distribution(0.6)(gen));
  }
  return c;
}

// The least length over every simple directed path from a to b on the open
// lane legs, by depth-first enumeration (infinity: none).
double brute_force(const Case& c, std::size_t a, std::size_t b) {
  struct Arc {
    std::size_t to;
    double length;
  };
  std::vector<std::vector<Arc>> out(c.points.size());
  for (const RoadLane& lane : c.lanes)
    for (std::size_t i = 0; i + 1 < lane.points.size(); ++i) {
      const std::size_t u = lane.points[i], v = lane.points[i + 1];
      const Vec2 &pu = c.points[u].xy, &pv = c.points[v].xy;
      bool open = true;
      for (std::size_t k = 0; k < c.boxes.size(); ++k)
        if (c.present[k] && enters_box(pu, pv, c.boxes[k].first, c.boxes[k].second)) open = false;
      if (!open) continue;
      out[u].push_back({v, (pv - pu).norm()});
      if (!lane.one_way) out[v].push_back({u, (pv - pu).norm()});
    }
  double best = std::numeric_limits<double>::infinity();
  std::vector<bool> on(c.points.size(), false);
  std::function<void(std::size_t, double)> walk = [&](std::size_t v, double len) {
    if (v == b) {
      best = std::min(best, len);
      return;
    }
    on[v] = true;
    for (const Arc& e : out[v])
      if (!on[e.to]) walk(e.to, len + e.length);
    on[v] = false;
  };
  walk(a, 0.0);
  return best;
}

TEST(RoadNetwork, ShortestOpenLaneRouteMatchesBruteForceOverSimplePaths) {
  std::mt19937 gen(15);
  int routed = 0, none = 0, cases = 0;
  for (int round = 0; round < 400; ++round) {
    const Case c = random_case(gen);
    const RoadNetwork net(c.points, c.lanes, c.obstacles);
    // Every arc's blocking obstacles as the independent clip test sees them.
    for (const auto& arc : net.arcs())
      for (std::size_t k = 0; k < c.boxes.size(); ++k) {
        const bool blocked =
            std::find(arc.blocked_by.begin(), arc.blocked_by.end(), k) != arc.blocked_by.end();
        ASSERT_EQ(blocked,
                  enters_box(net.at(arc.from), net.at(arc.to), c.boxes[k].first, c.boxes[k].second))
            << "round " << round << " obstacle " << k;
      }
    const std::size_t a = std::uniform_int_distribution<std::size_t>(0, c.points.size() - 1)(gen);
    std::size_t b = std::uniform_int_distribution<std::size_t>(0, c.points.size() - 1)(gen);
    if (a == b) b = (b + 1) % c.points.size();
    ++cases;
    const double expected = brute_force(c, a, b);
    const auto route = net.route(a, b, c.present);
    if (!std::isfinite(expected)) {
      EXPECT_FALSE(route) << "round " << round;
      ++none;
      continue;
    }
    ASSERT_TRUE(route) << "round " << round;
    ASSERT_EQ(route->front(), a);
    ASSERT_EQ(route->back(), b);
    // The route is made of open arcs, and its length is the least.
    double length = 0.0;
    for (std::size_t i = 0; i + 1 < route->size(); ++i) {
      const std::size_t u = (*route)[i], v = (*route)[i + 1];
      const bool open_arc = std::any_of(net.arcs().begin(), net.arcs().end(), [&](const auto& e) {
        return e.from == u && e.to == v &&
               std::none_of(e.blocked_by.begin(), e.blocked_by.end(),
                            [&](std::size_t k) { return c.present[k]; });
      });
      EXPECT_TRUE(open_arc) << "round " << round << " leg " << i;
      length += (net.at(v) - net.at(u)).norm();
    }
    EXPECT_NEAR(length, expected, 1e-9 * (1.0 + expected)) << "round " << round;
    ++routed;
  }
  EXPECT_GE(cases, 300);
  EXPECT_GE(routed, 100);  // both outcomes are exercised
  EXPECT_GE(none, 20);
}

TEST(RoadNetwork, EqualLengthRoutesAreChosenTheSameWayEveryTime) {
  // A square: two routes of equal length from a to c.
  const std::vector<NamedPoint> pts{{"a", {0, 0}}, {"b", {10, 0}}, {"c", {10, 10}}, {"d", {0, 10}}};
  const std::vector<RoadLane> lanes{{{0, 1, 2}, false, {}}, {{0, 3, 2}, false, {}}};
  const RoadNetwork net(pts, lanes, {});
  const auto first = net.route(0, 2, {});
  ASSERT_TRUE(first);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(net.route(0, 2, {}), first);
  EXPECT_EQ(first->size(), 3u);
}

TEST(RoadNetwork, OneWayLaneIsDrivenForwardsOnly) {
  const std::vector<NamedPoint> pts{{"a", {0, 0}}, {"b", {10, 0}}};
  const RoadNetwork net(pts, {{{0, 1}, true, {}}}, {});
  EXPECT_TRUE(net.route(0, 1, {}));
  EXPECT_FALSE(net.route(1, 0, {}));
}

// The haul of docs/scenario-format.md "Roads" with `pump` present over
// [add, remove) (add 0: from the start), `cycles` cycles.
std::string haul(double add, double remove, int cycles) {
  std::ostringstream y;
  y << "sitesim: 1\nsite:\n  boundary: [[0, 0], [300, 0], [300, 200], [0, 200]]\n"
    << "  obstacles:\n    - {id: pump, rect: {min: [140, 95], max: [160, 105]}, initially: "
    << (add > 0.0 ? "absent" : "present") << "}\n"
    << "  roads:\n    points: {gate: [10, 100], pit: [290, 100], n1: [10, 160], n2: [290, 160],"
    << " s1: [10, 30], s2: [290, 30]}\n"
    << "    lanes:\n      - [gate, pit]\n      - {points: [gate, n1, n2, pit], one_way: true}\n"
    << "      - {points: [pit, s2, s1, gate], one_way: true}\n"
    << "fleets:\n  - {id: trucks, count: 1, radius: 2, speed: 10, start_at: gate,\n"
    << "     cycle: [{travel: [gate, pit]}, {delay: 60}, {travel: [pit, gate]}, {delay: 60}]}\n"
    << "activities:\n  - {id: haul, work: {fleet: trucks, cycles: " << cycles << "}}\n";
  if (add > 0.0)
    y << "  - {id: survey, duration: " << add << "}\n"
      << "  - {id: pump-in, after: [survey], duration: " << remove - add
      << ", layout: {add: [pump]}, on_finish: {remove: [pump]}}\n";
  else
    y << "  - {id: pump-in, duration: " << remove << ", on_finish: {remove: [pump]}}\n";
  y << "run: {horizon: 1d}\n";
  return y.str();
}

Scenario load(const std::string& text) {
  LoadResult r = load_scenario_text(text, "roads.yaml");
  EXPECT_TRUE(r.scenario) << (r.diagnostics.empty() ? "" : r.diagnostics[0].to_string());
  return r.scenario ? *r.scenario : Scenario{};
}

double finish_of(const RunResult& r, const std::string& id) {
  for (const auto& a : r.replications.at(0).activities)
    if (a.id == id && a.finished) return a.finish;
  return -1.0;
}

TEST(RoadRuns, ABlockedLaneForcesTheOtherWayWhileTheObstacleIsPresent) {
  // Closed form: a leg starting while the pump is there (add <= t < remove)
  // goes round (out north 40 s, back south 42 s), else direct (28 s); 60 s
  // stand after each leg.
  std::mt19937 gen(3);
  for (int c = 0; c < 12; ++c) {
    const double add = std::uniform_real_distribution<double>(1.0, 600.0)(gen);
    const double remove = add + std::uniform_real_distribution<double>(50.0, 700.0)(gen);
    const int cycles = std::uniform_int_distribution<int>(2, 8)(gen);
    const RunResult r = run_scenario(load(haul(add, remove, cycles)), RunOptions{});
    double t = 0.0;
    for (int k = 0; k < cycles; ++k)
      for (double round : {40.0, 42.0}) t += (t >= add && t < remove ? round : 28.0) + 60.0;
    EXPECT_NEAR(finish_of(r, "haul"), t, 1e-6) << "case " << c;
  }
}

TEST(RoadRuns, TheShippedDetourTakesItsHandDerivedTime) {
  const RunResult r = run_scenario(load(haul(130.0, 530.0, 4)), RunOptions{});
  EXPECT_NEAR(finish_of(r, "haul"), 756.0, 1e-9);
  EXPECT_TRUE(r.lane_waiting.empty());
}

TEST(RoadRuns, AOneWayLaneIsNeverDrivenBackwards) {
  // The pump stands from the start to 10000 s: out round the north, back
  // round the south, never the other way round.
  const RunResult r = run_scenario(load(haul(0.0, 10000.0, 3)), RunOptions{});
  EXPECT_NEAR(finish_of(r, "haul"), 3 * (40.0 + 42.0 + 120.0), 1e-6);
}

// Only the direct lane: a unit whose lane is blocked stands until it opens.
std::string single_lane(bool removed) {
  std::ostringstream y;
  y << "sitesim: 1\nsite:\n  boundary: [[0, 0], [300, 0], [300, 200], [0, 200]]\n"
    << "  obstacles:\n    - {id: pump, rect: {min: [140, 95], max: [160, 105]}, initially: "
       "absent}\n"
    << "  roads:\n    points: {gate: [10, 100], pit: [290, 100]}\n    lanes: [[gate, pit]]\n"
    << "fleets:\n  - {id: trucks, count: 1, radius: 2, speed: 10, start_at: gate,\n"
    << "     cycle: [{travel: [gate, pit]}, {delay: 60}, {travel: [pit, gate]}, {delay: 60}]}\n"
    << "activities:\n  - {id: haul, work: {fleet: trucks, cycles: 2}}\n"
    << "  - {id: survey, duration: 100}\n"
    << "  - {id: pump-in, after: [survey], duration: 500, layout: {add: [pump]}"
    << (removed ? ", on_finish: {remove: [pump]}" : "") << "}\n"
    << "run: {horizon: 1d}\n";
  return y.str();
}

TEST(RoadRuns, AUnitWaitsForALaneToOpen) {
  // Out 0-28, pit 88, back 88-116, gate 176; then blocked until 600:
  // 600 + 28 + 60 + 28 + 60 = 776.
  const RunResult r = run_scenario(load(single_lane(true)), RunOptions{});
  EXPECT_NEAR(finish_of(r, "haul"), 776.0, 1e-9);
  EXPECT_TRUE(r.lane_waiting.empty());
}

TEST(RoadRuns, AUnitLeftWaitingIsReported) {
  const RunResult r = run_scenario(load(single_lane(false)), RunOptions{});
  EXPECT_FALSE(r.finished);
  EXPECT_LT(finish_of(r, "haul"), 0.0);
  ASSERT_EQ(r.lane_waiting.count("trucks"), 1u);
  EXPECT_EQ(r.lane_waiting.at("trucks"), 1);
  EXPECT_EQ(r.replications.at(0).fleets.at(0).lane_waiting, 1);
}

}  // namespace
}  // namespace sitesim::activities
