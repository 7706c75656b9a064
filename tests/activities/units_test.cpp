// Quantities with units (docs/scenario-format.md section 2.2): lengths,
// speeds, accelerations and turning rates written with a unit of the closed
// list convert exactly to units.length (deg/s for rates); plain numbers stay
// as written.
#include "sitesim/activities/loader.h"

#include <gtest/gtest.h>

#include <numbers>
#include <sstream>

namespace sitesim::activities {
namespace {

Scenario load(const std::string& unit, const std::string& radius, const std::string& speed,
              const std::string& planning = "") {
  std::ostringstream y;
  y << "sitesim: 1\nunits: {length: " << unit << "}\n"
    << "site:\n  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]\n  points: {A: [10, 10], B: "
       "[90, 90]}\n"
    << "equipment:\n  - {id: roller, radius: " << radius << ", speed: " << speed
    << ", route: [A, B]}\n"
    << "workers:\n  - {id: w, radius: 0.5, speed: 1}\n"
    << planning;
  LoadResult r = load_scenario_text(y.str(), "units.yaml");
  EXPECT_TRUE(r.scenario) << (r.diagnostics.empty() ? "" : r.diagnostics[0].to_string());
  return r.scenario ? *r.scenario : Scenario{};
}

TEST(Units, SpeedsConvertToMetresPerSecond) {
  // 7 km/h = 7000 m / 3600 s = 1.9444... m/s.
  EXPECT_DOUBLE_EQ(load("m", "1", "7 km/h").equipment.at(0).speed, 7000.0 / 3600.0);
  EXPECT_DOUBLE_EQ(load("m", "1", "7km/h").equipment.at(0).speed, 1.9444444444444444);
  EXPECT_DOUBLE_EQ(load("m", "1", "10 mph").equipment.at(0).speed, 16093.44 / 3600.0);
  EXPECT_DOUBLE_EQ(load("m", "1", "10 ft/s").equipment.at(0).speed, 3.048);
  EXPECT_EQ(load("m", "1", "2.5 m/s").equipment.at(0).speed, 2.5);
  EXPECT_EQ(load("m", "1", "2.5").equipment.at(0).speed, 2.5);
}

TEST(Units, LengthsConvertToTheFileUnit) {
  EXPECT_DOUBLE_EQ(load("m", "1 ft", "1").equipment.at(0).radius, 0.3048);
  EXPECT_EQ(load("m", "1.5 m", "1").equipment.at(0).radius, 1.5);
  // In a file in feet: 0.3048 m is 1 ft, a plain number is feet.
  EXPECT_DOUBLE_EQ(load("ft", "0.3048 m", "1").equipment.at(0).radius, 1.0);
  EXPECT_EQ(load("ft", "2 ft", "1").equipment.at(0).radius, 2.0);
  EXPECT_EQ(load("ft", "2", "1").equipment.at(0).radius, 2.0);
  // 3 mph = 4.4 ft/s exactly; 1 m/s = 1 / 0.3048 ft/s.
  EXPECT_DOUBLE_EQ(load("ft", "1", "3 mph").equipment.at(0).speed, 4.4);
  EXPECT_DOUBLE_EQ(load("ft", "1", "1 m/s").equipment.at(0).speed, 1.0 / 0.3048);
  EXPECT_EQ(load("ft", "1", "5 ft/s").equipment.at(0).speed, 5.0);
}

TEST(Units, PlanningLengthsTakeUnits) {
  const Scenario sc =
      load("m", "1", "1", "planning: {sample_spacing: 2 ft, margin: 0.5 m, safety_buffer: 3 ft}\n");
  EXPECT_DOUBLE_EQ(sc.planning.sample_spacing, 0.6096);
  EXPECT_EQ(sc.planning.margin, 0.5);
  EXPECT_DOUBLE_EQ(sc.planning.safety_buffer, 0.9144);
}

// A queue line, an excavator and a crane with every length written as `len`
// (a unit or none) and the crane's trolley speed as `trolley`.
LoadResult load_machines(const std::string& spacing, const std::string& len,
                         const std::string& trolley, const std::string& swing = "30") {
  std::ostringstream y;
  y << "sitesim: 1\nsite:\n  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]\n  points: {A: "
       "[90, 50], B: [60, 50]}\n"
    << "resources:\n  loader: {at: [20, 50], approach: [-1, 0], spacing: " << spacing << "}\n"
    << "fleets:\n  - {id: t, count: 2, footprint: {length: 6, width: 2}, speed: 5, start_at: A,\n"
    << "     cycle: [{travel: [A, B]}, {use: loader, duration: 60}, {travel: [[20, 50], [20, 80], "
       "[90, 80], A]}]}\n"
    << "machines:\n  - id: exc\n    slice_bound: " << len << "\n"
    << "    excavator: {base: [50, 20], dig: 0, dump: 90, swing_rate: " << swing
    << ", tail_radius: " << len << ", house_width: " << len << ", reach: " << len
    << ", boom_width: " << len << "}\n"
    << "  - id: crane\n    crane: {mast: [80, 20], jib: 30, pick: [70, 20], place: [80, 25], "
       "slew_rate: 6, trolley_speed: "
    << trolley << ", load: {length: " << len << ", width: " << len << "}, drop_radius: 3}\n"
    << "activities:\n  - {id: haul, work: {fleet: t, cycles: 2}}\n";
  return load_scenario_text(y.str(), "machines.yaml");
}

TEST(Units, QueueSpacingAndMachineLengthsTakeUnits) {
  // 30 ft = 9.144 m; 1 ft = 0.3048 m; 3.6 km/h = 1 m/s.
  const LoadResult feet = load_machines("30 ft", "1 ft", "3.6 km/h");
  const LoadResult metres = load_machines("9.144", "0.3048", "1");
  ASSERT_TRUE(feet.scenario) << feet.diagnostics.at(0).to_string();
  ASSERT_TRUE(metres.scenario) << metres.diagnostics.at(0).to_string();
  const Scenario& f = *feet.scenario;
  const Scenario& m = *metres.scenario;
  EXPECT_DOUBLE_EQ(f.resources.at(0).place->spacing, 9.144);
  EXPECT_DOUBLE_EQ(f.resources.at(0).place->spacing, m.resources.at(0).place->spacing);
  ASSERT_EQ(f.machines.size(), 2u);
  const auto& x = f.machines.at(0).excavator;
  for (double v :
       {x.tail_radius, x.house_width, x.reach, x.boom_width, f.machines.at(0).slice_bound})
    EXPECT_DOUBLE_EQ(v, 0.3048);
  const auto& c = f.machines.at(1).tower;
  EXPECT_DOUBLE_EQ(c.load_length, 0.3048);
  EXPECT_DOUBLE_EQ(c.load_width, 0.3048);
  EXPECT_DOUBLE_EQ(c.trolley_speed, 1.0);
  EXPECT_DOUBLE_EQ(c.trolley_speed, m.machines.at(1).tower.trolley_speed);
  // The swing rate stays a plain number of degrees per second.
  EXPECT_DOUBLE_EQ(x.swing_rate, f.machines.at(0).excavator.swing_rate);
  EXPECT_DOUBLE_EQ(x.swing_rate, m.machines.at(0).excavator.swing_rate);
}

TEST(Units, RatesAndSpeedsRefuseLengths) {
  const LoadResult swing = load_machines("9.144", "1", "1", "30 m");
  ASSERT_FALSE(swing.scenario);
  EXPECT_NE(swing.diagnostics.at(0).to_string().find("machines[0].excavator.swing_rate"),
            std::string::npos)
      << swing.diagnostics.at(0).to_string();
  const LoadResult trolley = load_machines("9.144", "1", "2 m");
  ASSERT_FALSE(trolley.scenario);
  EXPECT_NE(trolley.diagnostics.at(0).to_string().find("expected a speed"), std::string::npos)
      << trolley.diagnostics.at(0).to_string();
  const LoadResult spacing = load_machines("9 s", "1", "1");
  ASSERT_FALSE(spacing.scenario);
  EXPECT_NE(
      spacing.diagnostics.at(0).to_string().find("resources.loader.spacing: expected a length"),
      std::string::npos)
      << spacing.diagnostics.at(0).to_string();
}

// Equipment with `keys` (accel, decel, turn_rate) in a file in `unit`.
Equipment dynamics(const std::string& unit, const std::string& keys) {
  std::ostringstream y;
  y << "sitesim: 1\nunits: {length: " << unit << "}\n"
    << "site:\n  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]\n"
    << "equipment:\n  - {id: e, footprint: {length: 4, width: 2}, speed: 5, route: [[10, 10], "
       "[90, 10], [90, 90]], "
    << keys << "}\n";
  LoadResult r = load_scenario_text(y.str(), "dynamics.yaml");
  EXPECT_TRUE(r.scenario) << (r.diagnostics.empty() ? "" : r.diagnostics[0].to_string());
  return r.scenario ? r.scenario->equipment.at(0) : Equipment{};
}

TEST(Units, AccelerationsConvertToTheFileUnitPerSecondSquared) {
  EXPECT_EQ(dynamics("m", "accel: 1.5").dynamics.accel, 1.5);
  EXPECT_EQ(dynamics("m", "accel: 1.5 m/s^2").dynamics.accel, 1.5);
  EXPECT_DOUBLE_EQ(dynamics("m", "accel: 3.2808 ft/s^2").dynamics.accel, 3.2808 * 0.3048);
  const Equipment both = dynamics("m", "accel: 10 ft/s^2, decel: 2m/s^2");
  EXPECT_DOUBLE_EQ(both.dynamics.accel, 3.048);
  EXPECT_EQ(both.dynamics.decel, 2.0);
  // In a file in feet a plain number is ft/s^2; 1 m/s^2 = 1 / 0.3048 ft/s^2.
  EXPECT_EQ(dynamics("ft", "accel: 4").dynamics.accel, 4.0);
  EXPECT_EQ(dynamics("ft", "accel: 4 ft/s^2").dynamics.accel, 4.0);
  EXPECT_DOUBLE_EQ(dynamics("ft", "accel: 1 m/s^2").dynamics.accel, 1.0 / 0.3048);
}

TEST(Units, TurnRatesAreDegreesOrRadiansPerSecond) {
  // The loaded turn rate is in rad/s (docs/spacetime.md); the file's plain number in deg/s.
  EXPECT_DOUBLE_EQ(dynamics("m", "turn_rate: 30").dynamics.turn_rate, std::numbers::pi / 6.0);
  EXPECT_EQ(dynamics("m", "turn_rate: 30 deg/s").dynamics.turn_rate,
            dynamics("m", "turn_rate: 30").dynamics.turn_rate);
  EXPECT_DOUBLE_EQ(dynamics("m", "turn_rate: 0.5 rad/s").dynamics.turn_rate, 0.5);
  EXPECT_DOUBLE_EQ(dynamics("ft", "turn_rate: 2rad/s").dynamics.turn_rate, 2.0);
  // Machines' swing and slew rates take the same units (stored in rad/s).
  const LoadResult plain = load_machines("9.144", "1", "1", "30");
  const LoadResult rad = load_machines("9.144", "1", "1", "0.5235987755982988 rad/s");
  const LoadResult deg = load_machines("9.144", "1", "1", "30 deg/s");
  ASSERT_TRUE(plain.scenario && rad.scenario && deg.scenario);
  const double want = plain.scenario->machines.at(0).excavator.swing_rate;
  EXPECT_DOUBLE_EQ(want, std::numbers::pi / 6.0);
  EXPECT_DOUBLE_EQ(rad.scenario->machines.at(0).excavator.swing_rate, want);
  EXPECT_EQ(deg.scenario->machines.at(0).excavator.swing_rate, want);
}

TEST(Units, AccelerationsAndRatesRefuseOtherDimensions) {
  for (const char* keys : {"accel: 2 m", "accel: 1 m/s", "decel: 1 s, accel: 1", "accel: 3 deg/s",
                           "turn_rate: 5 m/s", "turn_rate: 1 m/s^2", "turn_rate: 1 h"}) {
    std::ostringstream y;
    y << "sitesim: 1\nsite:\n  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]\n"
      << "equipment:\n  - {id: e, radius: 1, speed: 5, route: [[10, 10], [90, 10]], " << keys
      << "}\n";
    const LoadResult r = load_scenario_text(y.str(), "wrong.yaml");
    ASSERT_FALSE(r.scenario) << keys;
    const std::string msg = r.diagnostics.at(0).to_string();
    const bool rate = std::string(keys).starts_with("turn_rate");
    EXPECT_NE(msg.find(rate ? "expected a turning rate" : "expected an acceleration"),
              std::string::npos)
        << msg;
    EXPECT_NE(msg.find(", found a"), std::string::npos) << msg;  // names the dimension it got
  }
}

// Random values in every acceleration and turning-rate unit against the SI factors.
TEST(Units, RandomAccelerationsAndRatesConvertByTheirFactors) {
  std::uint64_t x = 987654321;
  for (int i = 0; i < 30; ++i) {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    const double v = 0.1 + static_cast<double>(x >> 40) / static_cast<double>(1 << 24) * 5.0;
    std::ostringstream text;
    text.precision(17);
    text << v;
    const std::string t = text.str();
    EXPECT_NEAR(dynamics("m", "accel: " + t + " ft/s^2").dynamics.accel, v * 0.3048, 1e-12 * v);
    EXPECT_NEAR(dynamics("ft", "accel: " + t + " m/s^2").dynamics.accel, v / 0.3048, 1e-12 * v);
    EXPECT_NEAR(dynamics("m", "turn_rate: " + t + " rad/s").dynamics.turn_rate, v, 1e-12 * v);
    EXPECT_NEAR(dynamics("m", "turn_rate: " + t + " deg/s").dynamics.turn_rate,
                v * std::numbers::pi / 180.0, 1e-12 * v);
  }
}

// Random values in every unit against the SI factors.
TEST(Units, RandomValuesConvertByTheirFactors) {
  const std::pair<const char*, double> speeds[] = {
      {"m/s", 1.0}, {"km/h", 1000.0 / 3600.0}, {"mph", 1609.344 / 3600.0}, {"ft/s", 0.3048}};
  std::uint64_t x = 12345;
  for (int i = 0; i < 40; ++i) {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    const double v = 0.5 + static_cast<double>(x >> 40) / static_cast<double>(1 << 24) * 20.0;
    std::ostringstream text;
    text.precision(17);
    text << v;
    for (const auto& [unit, mps] : speeds) {
      const double got = load("m", "1", text.str() + " " + unit).equipment.at(0).speed;
      EXPECT_NEAR(got, v * mps, 1e-12 * v) << text.str() << " " << unit;
    }
  }
}

}  // namespace
}  // namespace sitesim::activities
