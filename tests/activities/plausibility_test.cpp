// Plausibility warnings (docs/scenario-format.md section 14.2): located
// warnings that leave the scenario loadable, at the thresholds (a worker over
// 3 m/s, equipment over 40 m/s, converted from units.length) and not below.
#include "sitesim/activities/loader.h"

#include <gtest/gtest.h>

namespace sitesim::activities {
namespace {

std::vector<Diagnostic> warnings_of(const std::string& text) {
  const LoadResult r = load_scenario_text(text, "p.yaml");
  EXPECT_TRUE(r.scenario);
  std::vector<Diagnostic> out;
  for (const auto& d : r.diagnostics) {
    EXPECT_EQ(d.severity, Diagnostic::Severity::warning) << d.to_string();
    out.push_back(d);
  }
  return out;
}

std::string scenario(const std::string& unit, double worker, double equipment, double fleet,
                     const std::string& to = "B") {
  return "sitesim: 1\nunits: {length: " + unit +
         "}\nsite:\n  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]\n  points: {A: [10, 10], "
         "B: [90, 90]}\n"
         "equipment:\n  - {id: roller, radius: 1, speed: " +
         std::to_string(equipment) +
         ", route: [A, B]}\n"
         "fleets:\n  - {id: trucks, count: 1, radius: 1, speed: " +
         std::to_string(fleet) +
         ", start_at: A, cycle: [{travel: [A, B, A]}]}\n"
         "workers:\n  - id: rigger\n    radius: 0.3\n    speed: " +
         std::to_string(worker) + "\n    trips:\n      - {from: A, to: " + to + ", depart: 10}\n";
}

TEST(Plausibility, PlausibleSpeedsAndTripsGiveNoWarning) {
  EXPECT_TRUE(warnings_of(scenario("m", 3.0, 40.0, 39.0)).empty());
  EXPECT_TRUE(warnings_of(scenario("ft", 9.8, 100.0, 100.0)).empty());  // 2.99 m/s, 30.5 m/s
}

TEST(Plausibility, AFastWorkerIsAWarningAtItsSpeed) {
  const auto w = warnings_of(scenario("m", 12.0, 10.0, 10.0));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].path, "workers[0].speed");
  EXPECT_EQ(w[0].line, 13);
  EXPECT_EQ(w[0].column, 12);
  EXPECT_NE(w[0].message.find("12 m/s is faster than a worker walks (more than 3 m/s)"),
            std::string::npos)
      << w[0].message;
}

TEST(Plausibility, SpeedsAreJudgedInMetresPerSecond) {
  const auto w = warnings_of(scenario("ft", 10.0, 10.0, 10.0));  // 3.048 m/s
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].message.find("10 ft/s (3.048 m/s)"), std::string::npos) << w[0].message;
  // A speed written with its unit is judged in m/s whatever units.length is.
  const auto kmh = warnings_of(
      "sitesim: 1\nunits: {length: ft}\nsite:\n  boundary: [[0, 0], [100, 0], [100, 100], [0, "
      "100]]\n"
      "workers:\n  - {id: rigger, radius: 0.3, speed: 12 km/h}\n");
  ASSERT_EQ(kmh.size(), 1u);
  EXPECT_NE(kmh[0].message.find("(3.333 m/s)"), std::string::npos) << kmh[0].message;
}

TEST(Plausibility, FastEquipmentAndFleetsAreWarnings) {
  const auto w = warnings_of(scenario("m", 1.0, 40.5, 55.0));
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].path, "equipment[0].speed");
  EXPECT_EQ(w[1].path, "fleets[0].speed");
  EXPECT_NE(w[1].message.find("55 m/s is faster than site equipment drives (more than 40 m/s)"),
            std::string::npos)
      << w[1].message;
}

TEST(Plausibility, ATripWhoseEndsCoincideIsAWarning) {
  const auto w = warnings_of(scenario("m", 1.0, 10.0, 10.0, "A"));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].path, "workers[0].trips[0]");
  EXPECT_EQ(w[0].line, 15);
  EXPECT_NE(w[0].message.find("starts and ends at the same point ('A')"), std::string::npos)
      << w[0].message;
  // The same place written once by name and once as coordinates.
  const auto xy = warnings_of(scenario("m", 1.0, 10.0, 10.0, "[10, 10]"));
  ASSERT_EQ(xy.size(), 1u);
}

}  // namespace
}  // namespace sitesim::activities
