// Quantities with units (docs/scenario-format.md section 2.2): lengths and
// speeds written with a unit of the closed list convert exactly to
// units.length; plain numbers stay as written.
#include "sitesim/activities/loader.h"

#include <gtest/gtest.h>

#include <sstream>

namespace sitesim::activities {
namespace {

Scenario load(const std::string& unit, const std::string& radius, const std::string& speed,
              const std::string& planning = "") {
  std::ostringstream y;
  y << "sitesim: 1\nunits: {length: " << unit << "}\n"
    << "site:\n  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]\n  points: {A: [10, 10], B: [90, 90]}\n"
    << "equipment:\n  - {id: roller, radius: " << radius << ", speed: " << speed << ", route: [A, B]}\n"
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
  const Scenario sc = load("m", "1", "1", "planning: {sample_spacing: 2 ft, margin: 0.5 m, safety_buffer: 3 ft}\n");
  EXPECT_DOUBLE_EQ(sc.planning.sample_spacing, 0.6096);
  EXPECT_EQ(sc.planning.margin, 0.5);
  EXPECT_DOUBLE_EQ(sc.planning.safety_buffer, 0.9144);
}

// Random values in every unit against the SI factors.
TEST(Units, RandomValuesConvertByTheirFactors) {
  const std::pair<const char*, double> speeds[] = {{"m/s", 1.0}, {"km/h", 1000.0 / 3600.0}, {"mph", 1609.344 / 3600.0}, {"ft/s", 0.3048}};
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
