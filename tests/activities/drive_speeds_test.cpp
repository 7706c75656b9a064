// Per-step speeds, speed-limit zones, acceleration and turn rates of fleets
// and equipment (docs/scenario-format.md, sections 4.3, 5 and 7): loaded
// values, and cycle times against hand-computed sums of legs at their speeds
// and closed-form trapezoids; reversing steps with them.
#include "sitesim/activities/bodies.h"
#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace sitesim::activities {
namespace {

// One truck between pit (10, 50) and dump (110, 50); a zone x in [50, 70]
// limited to 2; the haul at 4 (its own step speed), the return at the
// fleet's 10; a 30 s dump; `extra` adds fleet keys.
Scenario haul(const std::string& extra, int cycles) {
  const std::string y =
      "sitesim: 1\nsite:\n  boundary: [[0, 0], [120, 0], [120, 100], [0, 100]]\n"
      "  points: {pit: [10, 50], dump: [110, 50]}\n"
      "  zones:\n    - {id: office, polygon: [[50, 0], [70, 0], [70, 100], [50, 100]], "
      "speed_limit: 2}\n"
      "fleets:\n  - {id: t, count: 1, radius: 1, speed: 10, start_at: pit" +
      extra +
      ",\n"
      "     cycle: [{travel: [pit, dump], speed: 4}, {delay: 30}, {travel: [dump, pit]}]}\n"
      "activities:\n  - {id: haul, work: {fleet: t, cycles: " +
      std::to_string(cycles) +
      "}}\n"
      "run: {seed: 1, replications: 1, horizon: 1d}\n";
  LoadResult r = load_scenario_text(y, "haul.yaml");
  EXPECT_TRUE(r.scenario) << (r.diagnostics.empty() ? "" : r.diagnostics[0].to_string());
  return *r.scenario;
}

TEST(DriveKeys, LoadedAsWritten) {
  const Scenario sc = haul(", accel: 1.5, decel: 2, turn_rate: 45", 1);
  ASSERT_EQ(sc.site.zones.size(), 1u);
  EXPECT_EQ(sc.site.zones[0].id, "office");
  EXPECT_EQ(sc.site.zones[0].speed_limit, 2.0);
  const Fleet& f = sc.fleets.at(0);
  EXPECT_EQ(f.dynamics.accel, 1.5);
  EXPECT_EQ(f.dynamics.decel, 2.0);
  EXPECT_NEAR(f.dynamics.turn_rate, std::numbers::pi / 4.0, 1e-15);  // deg/s in the file
  ASSERT_TRUE(f.cycle[0].speed);
  EXPECT_EQ(*f.cycle[0].speed, 4.0);
  EXPECT_FALSE(f.cycle[2].speed);
}

// Constant speed: haul 40/4 + 20/2 + 40/4 = 30 s, return 40/10 + 20/2 +
// 40/10 = 18 s, dump 30 s: 78 s a cycle, 5 cycles 390 s.
TEST(FleetSpeeds, CycleTimeIsTheSumOfLegsAtTheirSpeeds) {
  const RunResult r = run_scenario(haul("", 5), {});
  ASSERT_EQ(r.replications.size(), 1u);
  EXPECT_NEAR(r.replications[0].makespan, 5 * 78.0, 1e-9);
}

// With accel 1: the haul (limit 4, zone 2) enters and leaves the zone at
// 2 m/s: [0, 40] 0 -> 4 -> 2 (4 s up over 8 m, 2 s down over 6 m, 26 m at
// 4: 12.5 s), 10 s in the zone, 12.5 s out: 35 s. The return (limit 10)
// never reaches 10 on [0, 40]: a triangle 0 -> sqrt(42) -> 2 (2 sqrt(42) -
// 2 s), 10 s, and the mirror: 2 (2 sqrt(42) - 2) + 10.
TEST(FleetSpeeds, AcceleratingCycleFollowsTheTrapezoids) {
  const RunResult r = run_scenario(haul(", accel: 1", 5), {});
  const double ret = 2.0 * (2.0 * std::sqrt(42.0) - 2.0) + 10.0;
  EXPECT_NEAR(r.replications[0].makespan, 5 * (35.0 + 30.0 + ret), 1e-6);
}

// A box truck turning at 90 deg/s: no zone, no step speed; a half turn (2 s)
// before each travel after the first: 3 cycles of 2 x 10 s travel + 5 turns.
TEST(FleetSpeeds, TurnRateAddsTheHalfTurns) {
  const std::string y =
      "sitesim: 1\nsite:\n  boundary: [[0, 0], [120, 0], [120, 100], [0, 100]]\n"
      "  points: {pit: [10, 50], dump: [110, 50]}\n"
      "fleets:\n  - {id: t, count: 1, footprint: {length: 8, width: 3}, speed: 10, start_at: pit, "
      "turn_rate: 90,\n"
      "     cycle: [{travel: [pit, dump]}, {travel: [dump, pit]}]}\n"
      "activities:\n  - {id: haul, work: {fleet: t, cycles: 3}}\n"
      "run: {seed: 1, replications: 1, horizon: 1d}\n";
  LoadResult lr = load_scenario_text(y, "turn.yaml");
  ASSERT_TRUE(lr.scenario);
  const RunResult r = run_scenario(*lr.scenario, {});
  EXPECT_NEAR(r.replications[0].makespan, 60.0 + 5 * 2.0, 1e-9);
}

// Accelerations and turn rates with units (docs/scenario-format.md section
// 2.2) drive the same cycles as the plain numbers they convert to: 1 m/s^2
// is 3.28083989501312 ft/s^2, 3.2808 ft/s^2 is 0.99998784 m/s^2 (the cycle
// 1.2e-5 of it longer at most: every phase time scales as 1 / sqrt(a) or
// less); 90 deg/s is pi / 2 rad/s.
TEST(FleetSpeeds, AccelWithUnitsDrivesAsThePlainNumber) {
  const double plain = run_scenario(haul(", accel: 1", 5), {}).replications[0].makespan;
  const double exact =
      run_scenario(haul(", accel: 3.280839895013123 ft/s^2", 5), {}).replications[0].makespan;
  EXPECT_NEAR(exact, plain, 1e-9 * plain);
  const double feet = run_scenario(haul(", accel: 3.2808 ft/s^2", 5), {}).replications[0].makespan;
  EXPECT_NEAR(feet, plain, 1e-5 * plain);
  EXPECT_GE(feet, plain);  // 0.99998784 m/s^2 is a little slower
  const double si =
      run_scenario(haul(", accel: 1 m/s^2, decel: 1m/s^2", 5), {}).replications[0].makespan;
  EXPECT_EQ(si, plain);
  const double ret = 2.0 * (2.0 * std::sqrt(42.0) - 2.0) + 10.0;  // as the trapezoid test above
  EXPECT_NEAR(feet, 5 * (35.0 + 30.0 + ret), 1e-4 * feet);
}

TEST(FleetSpeeds, TurnRateWithUnitsTurnsAsThePlainNumber) {
  auto makespan = [](const std::string& rate) {
    const std::string y =
        "sitesim: 1\nsite:\n  boundary: [[0, 0], [120, 0], [120, 100], [0, 100]]\n"
        "  points: {pit: [10, 50], dump: [110, 50]}\n"
        "fleets:\n  - {id: t, count: 1, footprint: {length: 8, width: 3}, speed: 10, start_at: "
        "pit, turn_rate: " +
        rate +
        ",\n     cycle: [{travel: [pit, dump]}, {travel: [dump, pit]}]}\n"
        "activities:\n  - {id: haul, work: {fleet: t, cycles: 3}}\n"
        "run: {seed: 1, replications: 1, horizon: 1d}\n";
    LoadResult lr = load_scenario_text(y, "turn.yaml");
    EXPECT_TRUE(lr.scenario) << (lr.diagnostics.empty() ? "" : lr.diagnostics[0].to_string());
    return lr.scenario ? run_scenario(*lr.scenario, {}).replications[0].makespan : -1.0;
  };
  // 5 half turns of 2 s at 90 deg/s (the test above), 4 s at 45 deg/s.
  EXPECT_NEAR(makespan("90 deg/s"), 60.0 + 5 * 2.0, 1e-9);
  EXPECT_NEAR(makespan("1.5707963267948966 rad/s"), 60.0 + 5 * 2.0, 1e-9);
  EXPECT_NEAR(makespan("0.7853981633974483rad/s"), 60.0 + 5 * 4.0, 1e-9);
  EXPECT_EQ(makespan("90 deg/s"), makespan("90"));
}

// Scripted equipment with accel 1 on a 100 m leg at 10: a triangle that just
// reaches 10 m/s, 20 s; every knot on x = 10 + t^2 / 2 while speeding up.
TEST(EquipmentAccel, OnceRouteIsATriangleWithKnotsOnTheParabola) {
  const std::string y =
      "sitesim: 1\nsite:\n  boundary: [[0, 0], [120, 0], [120, 100], [0, 100]]\n"
      "equipment:\n  - {id: e, radius: 1, speed: 10, accel: 1, route: [[10, 50], [110, 50]], "
      "start: 5}\n"
      "run: {seed: 1, replications: 1, horizon: 1h}\n";
  LoadResult lr = load_scenario_text(y, "eq.yaml");
  ASSERT_TRUE(lr.scenario);
  const auto bodies = scripted_bodies(*lr.scenario, 3600.0);
  ASSERT_EQ(bodies.size(), 1u);
  EXPECT_EQ(bodies[0].slack, planning::kChordSlack);
  const auto& k = bodies[0].trajectory.knots;
  EXPECT_NEAR(k.back().t, 25.0, 1e-9);
  for (const auto& q : k)
    if (q.t >= 5.0 && q.t <= 15.0) {
      EXPECT_NEAR(q.p.x(), 10.0 + 0.5 * (q.t - 5.0) * (q.t - 5.0), 1e-9);
    }
}

}  // namespace
}  // namespace sitesim::activities

namespace sitesim::activities {
namespace {

// A once route of 100 m at 10 m/s ends at 10 s at constant speed, at 20 s
// with accel 1 (a triangle). An obstacle put up across it at 15 s is past
// the constant-speed drive, but the accelerating truck is still on the leg:
// the layout check must then count the leg as driven (an error).
TEST(DriveLayout, AnAcceleratingLegIsCheckedUntilItReallyEnds) {
  auto load = [](const std::string& extra) {
    const std::string y =
        "sitesim: 1\nsite:\n  boundary: [[0, 0], [120, 0], [120, 100], [0, 100]]\n"
        "  obstacles:\n    - {id: pump, rect: {min: [90, 45], max: [100, 55]}, initially: absent}\n"
        "equipment:\n  - {id: e, radius: 1, speed: 10" +
        extra +
        ", route: [[10, 50], [110, 50]]}\n"
        "activities:\n  - {id: setup, duration: 15, on_finish: {add: [pump]}}\n";
    return load_scenario_text(y, "lay.yaml");
  };
  const LoadResult plain = load("");
  EXPECT_TRUE(plain.scenario) << (plain.diagnostics.empty() ? ""
                                                            : plain.diagnostics[0].to_string());
  const LoadResult accel = load(", accel: 1");
  ASSERT_FALSE(accel.scenario);
  ASSERT_FALSE(accel.diagnostics.empty());
  EXPECT_NE(accel.diagnostics[0].to_string().find("crosses obstacle 'pump'"), std::string::npos)
      << accel.diagnostics[0].to_string();
}

// A box truck at 10 m/s on pit (10, 50) -> dump (110, 50), turning at 90
// deg/s. `cycle` is its cycle; `extra` more fleet keys.
Scenario reversing_truck(const std::string& cycle, const std::string& extra, int cycles) {
  const std::string y =
      "sitesim: 1\nsite:\n  boundary: [[0, 0], [120, 0], [120, 100], [0, 100]]\n"
      "  points: {pit: [10, 50], dump: [110, 50]}\n"
      "fleets:\n  - {id: t, count: 1, footprint: {length: 8, width: 3}, speed: 10, start_at: pit, "
      "turn_rate: 90,"
      " reversing_zone: 5" +
      extra + ",\n     cycle: " + cycle +
      "}\n"
      "activities:\n  - {id: haul, work: {fleet: t, cycles: " +
      std::to_string(cycles) +
      "}}\n"
      "run: {seed: 1, replications: 1, horizon: 1d}\n";
  LoadResult r = load_scenario_text(y, "reverse.yaml");
  EXPECT_TRUE(r.scenario) << (r.diagnostics.empty() ? "" : r.diagnostics[0].to_string());
  return *r.scenario;
}

// Driving out forwards and reversing back, the truck faces +x throughout:
// no half turns (3 cycles of 2 x 10 s, where travelling back forwards adds
// 5 turns of 2 s: TurnRateAddsTheHalfTurns), and every knot's heading is 0
// (equipment.csv: where it faces).
TEST(FleetReverse, ReversingBackNeedsNoTurnAndFacesTheSameWay) {
  const Scenario sc = reversing_truck("[{travel: [pit, dump]}, {reverse: [dump, pit]}]", "", 3);
  RunOptions o;
  o.body_knots = true;
  const RunResult r = run_scenario(sc, o);
  EXPECT_NEAR(r.replications[0].makespan, 60.0, 1e-9);
  ASSERT_EQ(r.replications[0].body_knots.size(), 1u);
  for (const BodyKnot& k : r.replications[0].body_knots[0].knots) {
    EXPECT_EQ(k.heading, 0.0) << k.t;
    EXPECT_FALSE(std::signbit(k.heading)) << k.t;  // equipment.csv would print -0
  }
}

// With accel 1 each 100 m leg is a triangle to 10 m/s (20 s). A reverse
// step whose first point is not where the unit stands drives there
// forwards first and stops there to change direction: pit -> dump forwards
// (20 s), dump -> pit backwards (20 s), facing +x throughout (no turn), 40 s
// a cycle; one run through the reversal would keep its speed through dump.
TEST(FleetReverse, ADrivenUnitStopsWhereItChangesToReversing) {
  const Scenario sc = reversing_truck("[{reverse: [dump, pit]}]", ", accel: 1", 3);
  RunOptions o;
  o.body_knots = true;
  const RunResult r = run_scenario(sc, o);
  EXPECT_NEAR(r.replications[0].makespan, 3 * 40.0, 1e-6);
  for (const BodyKnot& k : r.replications[0].body_knots[0].knots) {
    EXPECT_EQ(k.heading, 0.0) << k.t;
    EXPECT_FALSE(std::signbit(k.heading)) << k.t;  // equipment.csv would print -0
  }
}

}  // namespace
}  // namespace sitesim::activities
