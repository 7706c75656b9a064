// Breakdowns of scripted equipment (docs/scenario-format.md, equipment
// `breakdowns`) against closed forms: deterministic failures on a straight
// route give exact knots and end times; sampled failures on a loop never move
// the body while it is in repair (its standing time is exactly the repair
// time, and it moves at its speed otherwise); other random streams keep
// their draws.
#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace sitesim::activities {
namespace {

// A straight road from [10, 50] to [110, 50]: 100 units at speed 10.
Scenario scenario(const std::string& equipment, const std::string& extra, double horizon,
                  int reps = 1) {
  std::ostringstream y;
  y << "sitesim: 1\nsite:\n  boundary: [[0, 0], [120, 0], [120, 100], [0, 100]]\n"
    << "  points: {pit: [10, 50], dump: [110, 50]}\n"
    << "equipment:\n  - {id: crane, radius: 2, speed: 10, " << equipment << "}\n"
    << extra << "run: {seed: 5, replications: " << reps << ", horizon: " << horizon << "}\n";
  LoadResult r = load_scenario_text(y.str(), "equipment-breakdowns.yaml");
  EXPECT_TRUE(r.scenario) << (r.diagnostics.empty() ? "" : r.diagnostics[0].to_string());
  return *r.scenario;
}

const std::vector<BodyKnot>& crane_knots(const RunResult& r, int rep = 0) {
  return r.replications.at(static_cast<std::size_t>(rep)).body_knots.at(0).knots;
}

RunResult run_with_knots(const Scenario& sc) {
  RunOptions o;
  o.body_knots = true;
  return run_scenario(sc, o);
}

// Failing every 4 s of operating time for 3 s on the 10 s leg: failures at
// operating times 4 and 8 (12 is past the end of the leg). At clock 4 it
// stands at [50, 50] until 7; at operating time 8 (clock 8 + 3 = 11) at
// [90, 50] until 14; it arrives at 10 + 6 = 16 and stands there.
TEST(EquipmentBreakdowns, DeterministicFailuresGiveExactKnots) {
  const RunResult r =
      run_with_knots(scenario("route: [pit, dump], breakdowns: {every: 4, repair: 3}", "", 100));
  const ReplicationResult& rep = r.replications.at(0);
  ASSERT_EQ(rep.equipment.size(), 1u);
  EXPECT_EQ(rep.equipment[0].id, "crane");
  EXPECT_EQ(rep.equipment[0].breakdowns, 2);
  EXPECT_DOUBLE_EQ(rep.equipment[0].repair_time, 6.0);
  const auto& k = crane_knots(r);
  const std::vector<std::pair<double, Vec2>> expected{{0.0, {10.0, 50.0}},  {4.0, {50.0, 50.0}},
                                                      {7.0, {50.0, 50.0}},  {11.0, {90.0, 50.0}},
                                                      {14.0, {90.0, 50.0}}, {16.0, {110.0, 50.0}}};
  ASSERT_GE(k.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_DOUBLE_EQ(k[i].t, expected[i].first) << "knot " << i;
    EXPECT_EQ(k[i].p, expected[i].second) << "knot " << i;
  }
  // Then it stands at the dump until the horizon.
  for (std::size_t i = expected.size(); i < k.size(); ++i) EXPECT_EQ(k[i].p, Vec2(110.0, 50.0));
  EXPECT_LE(k.back().t, 100.0);
}

// Via a waypoint with a 2 s dwell: it drives 0-5, dwells 5-7, drives 7-12.
// Dwelling is operating time: the failure at operating time 6 falls in the
// dwell, so the dwell ends at 8 and the arrival is at 13; the next failure
// (12) would be at the end of the last leg, where it stops operating.
TEST(EquipmentBreakdowns, DwellsAreOperatingTime) {
  const RunResult r = run_with_knots(scenario(
      "route: [pit, [60, 50], dump], dwell: 2, breakdowns: {every: 6, repair: 1}", "", 100));
  const ReplicationResult& rep = r.replications.at(0);
  EXPECT_EQ(rep.equipment.at(0).breakdowns, 1);
  EXPECT_DOUBLE_EQ(rep.equipment.at(0).repair_time, 1.0);
  planning::Trajectory tr;
  for (const BodyKnot& b : crane_knots(r)) tr.knots.push_back({b.t, b.p});
  EXPECT_EQ(tr.position(7.5), Vec2(60.0, 50.0));
  EXPECT_EQ(tr.position(8.0), Vec2(60.0, 50.0));
  EXPECT_DOUBLE_EQ(tr.position(12.0).x(), 100.0);
  EXPECT_EQ(tr.position(13.0), Vec2(110.0, 50.0));
}

// `until` is a clock time: at 9 the body has operated 6 s (4, then 3 s of
// repair, then 2 more), so it stops at [70, 50]; the failure due at
// operating time 8 (clock 11) never happens.
TEST(EquipmentBreakdowns, UntilStopsTheShiftedMotion) {
  const RunResult r = run_with_knots(
      scenario("route: [pit, dump], until: 9, breakdowns: {every: 4, repair: 3}", "", 100));
  const ReplicationResult& rep = r.replications.at(0);
  EXPECT_EQ(rep.equipment.at(0).breakdowns, 1);
  EXPECT_DOUBLE_EQ(rep.equipment.at(0).repair_time, 3.0);
  const auto& k = crane_knots(r);
  EXPECT_DOUBLE_EQ(k.back().t, 9.0);
  EXPECT_EQ(k.back().p, Vec2(70.0, 50.0));
}

// A repair running at the end of the motion counts up to it: until 5.5 cuts
// the 4-7 repair after 1.5 s.
TEST(EquipmentBreakdowns, ARepairCutAtTheEndCountsUpToIt) {
  const RunResult r = run_with_knots(
      scenario("route: [pit, dump], until: 5.5, breakdowns: {every: 4, repair: 3}", "", 100));
  EXPECT_EQ(r.replications.at(0).equipment.at(0).breakdowns, 1);
  EXPECT_DOUBLE_EQ(r.replications.at(0).equipment.at(0).repair_time, 1.5);
  EXPECT_EQ(crane_knots(r).back().p, Vec2(50.0, 50.0));
  EXPECT_DOUBLE_EQ(crane_knots(r).back().t, 5.5);
}

// Sampled failures on a loop from start 50 to the horizon 5000: on every
// piece the body either stands or moves at exactly its speed, the standing
// time after the start is the repair time, and the distance driven is
// speed x (operating time) — it never moves while in repair and resumes
// where it stopped.
TEST(EquipmentBreakdowns, SampledRepairsNeverMoveTheBody) {
  const double start = 50.0, horizon = 5000.0;
  const RunResult r = run_with_knots(
      scenario("route: [pit, dump, [110, 90], [10, 90]], pattern: loop, start: 50, "
               "breakdowns: {every: {exponential: {mean: 120}}, repair: {exponential: {mean: 30}}}",
               "", horizon, 20));
  std::int64_t failures = 0;
  for (int rep = 0; rep < 20; ++rep) {
    const EquipmentRecord& e = r.replications.at(static_cast<std::size_t>(rep)).equipment.at(0);
    const auto& k = crane_knots(r, rep);
    double standing = 0.0, driven = 0.0;
    int stands = 0;
    for (std::size_t i = 0; i + 1 < k.size(); ++i) {
      const double dt = k[i + 1].t - k[i].t;
      const double d = (k[i + 1].p - k[i].p).norm();
      if (k[i].t < start) continue;
      if (d == 0.0) {
        standing += dt;
        ++stands;
      } else {
        EXPECT_NEAR(d / dt, 10.0, 1e-6) << "rep " << rep << " piece " << i;
        driven += d;
      }
    }
    EXPECT_NEAR(standing, e.repair_time, 1e-6) << "rep " << rep;
    EXPECT_EQ(stands, e.breakdowns) << "rep " << rep;
    EXPECT_NEAR(driven, 10.0 * (horizon - start - e.repair_time), 1e-6) << "rep " << rep;
    EXPECT_DOUBLE_EQ(k.back().t, horizon);
    failures += e.breakdowns;
  }
  // Renewal count: about (horizon - start) / (MTBF + MTTR) = 33 per replication.
  EXPECT_GT(failures, 20 * 25);
  EXPECT_LT(failures, 20 * 42);
}

// The equipment's stream is its own: a fleet's figures and knots are the
// same with and without the equipment's breakdowns.
TEST(EquipmentBreakdowns, OtherStreamsKeepTheirDraws) {
  const std::string fleet =
      "fleets:\n  - id: trucks\n    count: 2\n    radius: 2\n    speed: 10\n    start_at: pit\n"
      "    cycle:\n      - {delay: {exponential: {mean: 30}}}\n      - {travel: [pit, dump]}\n"
      "      - {travel: [dump, pit]}\n"
      "activities:\n  - {id: haul, work: {fleet: trucks, cycles: 20}}\n";
  const RunResult a = run_with_knots(scenario("route: [[10, 10], [110, 10]]", fleet, 1e6, 3));
  const RunResult b = run_with_knots(scenario(
      "route: [[10, 10], [110, 10]], breakdowns: {every: {exponential: {mean: 3}}, repair: 2}",
      fleet, 1e6, 3));
  for (std::size_t rep = 0; rep < 3; ++rep) {
    EXPECT_TRUE(a.replications[rep].equipment.empty());
    EXPECT_GT(b.replications[rep].equipment.at(0).breakdowns, 0);
    EXPECT_EQ(a.replications[rep].makespan, b.replications[rep].makespan);
    ASSERT_EQ(a.replications[rep].body_knots.size(), b.replications[rep].body_knots.size());
    for (std::size_t u = 1; u < a.replications[rep].body_knots.size(); ++u) {
      const auto& ka = a.replications[rep].body_knots[u].knots;
      const auto& kb = b.replications[rep].body_knots[u].knots;
      ASSERT_EQ(ka.size(), kb.size());
      for (std::size_t i = 0; i < ka.size(); ++i) EXPECT_EQ(ka[i].t, kb[i].t);
    }
  }
}

}  // namespace
}  // namespace sitesim::activities
