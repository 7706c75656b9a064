// Validation stays near-linear in the size of the file, and a file with very
// many problems reports the first ones in file order and a count of the rest.
// (No wall-time assertions: the hostile corpus runs such files under a timeout.)
#include "sitesim/activities/loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace sitesim::activities {
namespace {

const std::string kHeader =
    "sitesim: 1\nsite:\n  boundary: [[0, 0], [1000, 0], [1000, 1000], [0, 1000]]\n";

std::string star_obstacle(int n, bool crossing) {
  std::string s = kHeader + "  obstacles:\n    - id: star\n      polygon: [";
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    double r = i % 2 == 0 ? 300.0 : 250.0;
    // Vertex n/2 pushed through the centre and out the far side: its two edges cross the star there.
    if (crossing && i == n / 2) r = -350.0;
    s += (i ? ", [" : "[") + std::to_string(500 + r * std::cos(a)) + ", " +
         std::to_string(500 + r * std::sin(a)) + "]";
  }
  // Walls this long need a coarser roadmap spacing than the default (the sample budget).
  return s + "]\nplanning:\n  sample_spacing: 50\n";
}

TEST(LoaderScaling, TwentyThousandUnknownKeysGiveTheFirstHundredAndACount) {
  std::string text = kHeader;
  for (int i = 0; i < 20000; ++i) text += "k" + std::to_string(i) + ": 1\n";
  const LoadResult r = load_scenario_text(text, "u.yaml");
  EXPECT_FALSE(r.scenario);
  ASSERT_EQ(r.diagnostics.size(), 101u);
  for (std::size_t i = 0; i < 100; ++i) {
    EXPECT_EQ(r.diagnostics[i].line, static_cast<int>(4 + i));  // file order: k0 is on line 4
    EXPECT_EQ(r.diagnostics[i].message,
              "unknown key 'k" + std::to_string(i) +
                  "' (allowed: sitesim, name, "
                  "description, units, site, equipment, machines, resources, fleets, workers, "
                  "activities, schedule, planning, run, expect, "
                  "calendar)");
  }
  EXPECT_EQ(r.diagnostics.back().to_string(),
            "u.yaml: error: ... and 19900 more errors (only the first 100 diagnostics of a file "
            "are reported)");
}

TEST(LoaderScaling, ManyDuplicateKeysAreEachReported) {
  std::string text = kHeader + "planning:\n";
  for (int i = 0; i < 30000; ++i) text += "  margin: 1\n";
  const LoadResult r = load_scenario_text(text, "d.yaml");
  ASSERT_EQ(r.diagnostics.size(), 101u);
  EXPECT_EQ(r.diagnostics.front().message, "duplicate key 'margin'");
  EXPECT_EQ(r.diagnostics.front().line, 6);  // the second one
  EXPECT_NE(r.diagnostics.back().message.find("29899 more errors"), std::string::npos);
}

TEST(LoaderScaling, FiftyThousandNamedPointsLoad) {
  std::string text = kHeader + "  points:\n";
  for (int i = 0; i < 50000; ++i)
    text += "    p" + std::to_string(i) + ": [" + std::to_string(i % 1000) + ".5, " +
            std::to_string(i / 1000) + ".5]\n";
  text += "  obstacles:\n    - {id: o, rect: {min: p0, max: p49999}}\n";
  const LoadResult r = load_scenario_text(text, "p.yaml");
  ASSERT_TRUE(r.scenario) << (r.diagnostics.empty() ? "" : r.diagnostics.front().to_string());
  EXPECT_EQ(r.scenario->site.points.size(), 50000u);
  EXPECT_EQ(r.scenario->site.obstacles.at(0).polygon.at(2), Vec2(999.5, 49.5));
}

TEST(LoaderScaling, ManyEntriesWithUnknownReferencesStayCapped) {
  std::string text = kHeader + "workers:\n";
  for (int i = 0; i < 10000; ++i)
    text += "  - {id: w" + std::to_string(i) + ", radius: 0.5, speed: 1}\n";
  text += "activities:\n";
  for (int i = 0; i < 10000; ++i)
    text += "  - {id: a" + std::to_string(i) + ", duration: 1, after: [x" + std::to_string(i) +
            "], trips: [{worker: v" + std::to_string(i) + ", from: [1, 1], to: [2, 2]}]}\n";
  const LoadResult r = load_scenario_text(text, "r.yaml");
  ASSERT_EQ(r.diagnostics.size(), 101u);
  EXPECT_EQ(r.diagnostics.front().message, "unknown activity 'x0' (did you mean 'a0'?)");
  EXPECT_EQ(r.diagnostics[1].message, "unknown worker 'v0' (did you mean 'w0'?)");
  EXPECT_NE(r.diagnostics.back().message.find("19900 more errors"), std::string::npos);
}

TEST(LoaderScaling, AFiftyThousandVertexObstacleIsCheckedForSimplicity) {
  const LoadResult ok = load_scenario_text(star_obstacle(50000, false), "s.yaml");
  ASSERT_TRUE(ok.scenario) << (ok.diagnostics.empty() ? "" : ok.diagnostics.front().to_string());
  EXPECT_EQ(ok.scenario->site.obstacles.at(0).polygon.size(), 50000u);
  const LoadResult bad = load_scenario_text(star_obstacle(50000, true), "s.yaml");
  ASSERT_FALSE(bad.scenario);
  ASSERT_FALSE(bad.diagnostics.empty());
  const std::string msg = bad.diagnostics.front().to_string();
  EXPECT_NE(msg.find("site.obstacles[0].polygon: expected a simple polygon, but it is "
                     "self-intersecting: edge"),
            std::string::npos)
      << msg;
}

TEST(LoaderScaling, OverlapChecksOfSliversWithOverlappingBoxesStopWithAWarning) {
  std::string text = kHeader + "  obstacles:\n";
  for (int k = 0; k < 800; ++k) {  // 319,600 pairs, all with overlapping boxes, no overlap
    const double x = 50 + k * 0.4;
    text += "    - {id: s" + std::to_string(k) + ", polygon: [[" + std::to_string(x) + ", 50], [" +
            std::to_string(x + 0.2) + ", 50], [" + std::to_string(x + 600.2) + ", 900], [" +
            std::to_string(x + 600) + ", 900]]}\n";
  }
  text += "planning:\n  sample_spacing: 50\n";  // within the roadmap's sample budget
  const LoadResult r = load_scenario_text(text, "o.yaml");
  ASSERT_TRUE(r.scenario) << (r.diagnostics.empty() ? "" : r.diagnostics.front().to_string());
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].to_string(),
            "o.yaml: warning: site.obstacles: stopped checking obstacles for overlaps after 200000 "
            "pairs with "
            "overlapping bounding boxes (overlaps are merged for planning anyway)");
}

TEST(LoaderScaling, OverlapsWithinTheBudgetAreStillWarned) {
  const std::string text = kHeader +
                           "  obstacles:\n    - {id: a, rect: {min: [10, 10], max: [20, 20]}}\n"
                           "    - {id: b, rect: {min: [15, 15], max: [25, 25]}}\n"
                           "    - {id: c, rect: {min: [30, 30], max: [40, 40]}}\n";
  const LoadResult r = load_scenario_text(text, "o.yaml");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].message,
            "obstacles 'a' and 'b' overlap; they are merged for planning");
}

}  // namespace
}  // namespace sitesim::activities
