// Time in conflict (conflict_time.h; docs/spacetime.md, "Time in conflict"):
// the union's length against a brute-force sampled measure on seeded random
// interval sets, the per-body sum against sampling per id, and hand cases
// where one body's parts meet the worker over overlapping times (a reversing
// truck's footprint and zone, an excavator's tail and boom).
#include "sitesim/planning/conflict_time.h"
#include "sitesim/planning/machine.h"
#include "sitesim/planning/safety.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace sitesim::planning {
namespace {

using Spans = std::vector<std::pair<double, double>>;

/// The measure of the union by sampling: midpoints of n equal cells of
/// [lo, hi], a cell counting when its midpoint is inside a span. Each span
/// end misplaces at most one cell, so the error is at most 2 k (hi - lo) / n.
double sampled_measure(const Spans& spans, double lo, double hi, int n) {
  const double dx = (hi - lo) / n;
  int inside = 0;
  for (int i = 0; i < n; ++i) {
    const double x = lo + (i + 0.5) * dx;
    for (const auto& [b, e] : spans) {
      if (b < x && x < e) {
        ++inside;
        break;
      }
    }
  }
  return inside * dx;
}

/// 1 to 8 spans in [0, 100], often overlapping, some nested, some repeated,
/// some empty (end <= begin).
Spans random_spans(std::mt19937_64& g) {
  std::uniform_real_distribution<double> at(0.0, 100.0), len(0.0, 30.0), coin(0.0, 1.0);
  std::uniform_int_distribution<int> count(1, 8);
  Spans out;
  const int k = count(g);
  for (int i = 0; i < k; ++i) {
    if (!out.empty() && coin(g) < 0.1) {
      out.push_back(out[static_cast<std::size_t>(i - 1)]);  // a repeat
      continue;
    }
    const double b = at(g);
    out.emplace_back(b, coin(g) < 0.1 ? b - len(g) : std::min(100.0, b + len(g)));
  }
  return out;
}

constexpr int kCells = 20000;

TEST(ConflictTime, UnionLengthMatchesTheSampledMeasure) {
  std::mt19937_64 g(20261222);
  for (int n = 0; n < 300; ++n) {
    const Spans spans = random_spans(g);
    const double bound = 2.0 * static_cast<double>(spans.size()) * 100.0 / kCells + 1e-9;
    EXPECT_NEAR(union_length(spans), sampled_measure(spans, 0.0, 100.0, kCells), bound)
        << "case " << n;
  }
}

TEST(ConflictTime, UnionLengthHandCases) {
  EXPECT_EQ(union_length({}), 0.0);
  EXPECT_DOUBLE_EQ(union_length({{0, 10}, {20, 25}}), 15.0);        // disjoint: the sum
  EXPECT_DOUBLE_EQ(union_length({{0, 10}, {5, 15}}), 15.0);         // overlapping
  EXPECT_DOUBLE_EQ(union_length({{0, 10}, {2, 3}, {4, 9}}), 10.0);  // nested
  EXPECT_DOUBLE_EQ(union_length({{10, 20}, {0, 10}}), 20.0);        // touching, any order
  EXPECT_DOUBLE_EQ(union_length({{3, 7}, {3, 7}, {3, 7}}), 4.0);    // repeated
  EXPECT_DOUBLE_EQ(union_length({{5, 2}, {1, 2}}), 1.0);            // an empty span adds nothing
}

// Bodies with ids drawn from a few, so that several bodies (a machine's
// parts) share one: per id the sampled measure of its conflicts' union,
// summed over ids.
TEST(ConflictTime, PerBodyUnionsSummedMatchSampling) {
  std::mt19937_64 g(7741);
  std::uniform_int_distribution<int> nbodies(1, 6), nids(1, 4);
  for (int n = 0; n < 300; ++n) {
    std::vector<MovingBody> bodies(static_cast<std::size_t>(nbodies(g)));
    const int ids = nids(g);
    std::uniform_int_distribution<int> pick(0, ids - 1);
    for (MovingBody& b : bodies) b.id = "b" + std::to_string(pick(g));
    std::uniform_int_distribution<std::size_t> which(0, bodies.size() - 1);
    std::vector<Conflict> conflicts;
    std::vector<Spans> per_id(static_cast<std::size_t>(ids));
    for (const auto& [lo, hi] : random_spans(g)) {
      Conflict c;
      c.body = which(g);
      c.begin = lo;
      c.end = hi;
      conflicts.push_back(c);
      per_id[static_cast<std::size_t>(std::stoi(bodies[c.body].id.substr(1)))].emplace_back(lo, hi);
    }
    double truth = 0.0;
    for (const Spans& s : per_id) truth += sampled_measure(s, 0.0, 100.0, kCells);
    const double bound = 2.0 * static_cast<double>(conflicts.size()) * 100.0 / kCells + 1e-9;
    EXPECT_NEAR(conflict_time(conflicts, bodies), truth, bound) << "case " << n;
    // The sum does not depend on the conflicts' order.
    std::vector<Conflict> reversed(conflicts.rbegin(), conflicts.rend());
    EXPECT_EQ(conflict_time(reversed, bodies), conflict_time(conflicts, bodies)) << "case " << n;
  }
}

TEST(ConflictTime, BodyGroupsNameTheFirstBodyOfEachId) {
  std::vector<MovingBody> bodies(5);
  const char* ids[] = {"exc", "truck", "exc", "fence", "truck"};
  for (std::size_t i = 0; i < 5; ++i) bodies[i].id = ids[i];
  EXPECT_EQ(body_groups(bodies), (std::vector<std::size_t>{0, 1, 0, 3, 1}));
}

// A 10 x 3 truck reversing along -x at 2 m/s (facing +x: its 4 m zone is on
// the -x side, ahead of the motion) over a worker (r = 0.5) standing at the
// origin: the reference point is at c(t) = 50 - 2t. The footprint is within
// r while c is in (-L/2 - r, L/2 + r) = (-5.5, 5.5): t in (22.25, 27.75); the
// zone [c - L/2 - D, c - L/2] while c is in (L/2 - r, L/2 + D + r) = (4.5,
// 9.5): t in (20.25, 22.75). In conflict with the truck: t in (20.25, 27.75),
// 7.5 s, not the 8 s of the two conflicts summed.
TEST(ConflictTime, AReversingTrucksFootprintAndZoneCountOnce) {
  MovingBody truck{"truck", 0.0, {{{0.0, Vec2(50, 0), true}, {100.0, Vec2(-150, 0)}}}};
  truck.box = BoxFootprint{10.0, 3.0};
  truck.reversing_zone = 4.0;
  Trajectory worker;
  worker.knots = {{0.0, Vec2(0, 0)}, {100.0, Vec2(0, 0)}};
  for (const SafetyReport& r : {evaluate_safety(worker, 0.5, {truck}, 0.0),
                                evaluate_conflicts(worker, 0.5, {truck}, 0.0)}) {
    ASSERT_EQ(r.conflicts.size(), 2u);
    double summed = 0.0;
    for (const Conflict& c : r.conflicts) {
      const bool zone = c.part == BodyPart::reversing_zone;
      EXPECT_NEAR(c.begin, zone ? 20.25 : 22.25, 1e-6);
      EXPECT_NEAR(c.end, zone ? 22.75 : 27.75, 1e-6);
      summed += c.end - c.begin;
    }
    EXPECT_NEAR(summed, 8.0, 1e-6);
    EXPECT_NEAR(r.exposure, 7.5, 1e-6);
    EXPECT_NEAR(conflict_time(r.conflicts, {truck}), 7.5, 1e-6);
  }
}

// A worker standing at an excavator's base from 0 to 50 s is within the
// tail (the rectangle from the base back) and the boom (from the base out)
// the whole time: two parts, two bodies of one id, 50 s in conflict (the
// parts' summaries 50 s each).
TEST(ConflictTime, AnExcavatorsTailAndBoomCountOnce) {
  ExcavatorSpec e;
  e.base = Vec2(10, 10);
  e.dig = 0.0;
  e.dump = 1.5;
  e.swing_rate = 0.5;
  e.dwell_dig = 2.0;
  e.dwell_dump = 1.0;
  const auto m = std::make_shared<Machine>(e, CycleSchedule{0.0, std::nullopt, {}}, 0.25);
  const std::vector<MovingBody> bodies = machine_bodies("exc", m, 0.0, 60.0);
  ASSERT_EQ(bodies.size(), 2u);
  Trajectory worker;
  worker.knots = {{0.0, e.base}, {50.0, e.base}};
  const SafetyReport r = evaluate_safety(worker, 0.5, bodies, 0.0);
  ASSERT_EQ(r.bodies.size(), 2u);
  for (const BodySafety& s : r.bodies) EXPECT_NEAR(s.exposure, 50.0, 1e-9);
  EXPECT_NEAR(r.exposure, 50.0, 1e-9);
  EXPECT_NEAR(evaluate_conflicts(worker, 0.5, bodies, 0.0).exposure, 50.0, 1e-9);
}

}  // namespace
}  // namespace sitesim::planning
