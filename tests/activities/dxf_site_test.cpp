// site.dxf: DXF files written here by hand (group code / value lines, the
// format's own text form), loaded through the public loader; expected figures
// are worked out by hand from the DXF reference (bulge = tan(angle / 4), INSERT =
// scale, rotate, translate).
#include "sitesim/activities/loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <algorithm>

namespace sitesim::activities {
namespace {

namespace fs = std::filesystem;

std::string group(int code, const std::string& value) {
  return std::to_string(code) + "\n" + value + "\n";
}

// An LWPOLYLINE: points as "x y [bulge]" strings.
std::string lwpolyline(const std::string& handle, const std::string& layer,
                       const std::vector<std::string>& pts, bool closed = true) {
  std::string s = group(0, "LWPOLYLINE") + group(5, handle) + group(8, layer) +
                  group(90, std::to_string(pts.size())) + group(70, closed ? "1" : "0");
  for (const auto& p : pts) {
    std::istringstream in(p);
    std::string x, y, b;
    in >> x >> y >> b;
    s += group(10, x) + group(20, y);
    if (!b.empty()) s += group(42, b);
  }
  return s;
}

std::string text(const std::string& handle, const std::string& layer, double x, double y,
                 const std::string& t, const char* type = "TEXT") {
  std::ostringstream xs, ys;
  xs << x;
  ys << y;
  return group(0, type) + group(5, handle) + group(8, layer) + group(10, xs.str()) +
         group(20, ys.str()) + group(40, "1") + group(1, t);
}

// A drawing with the layer table SITE, OBST, PTS.
std::string dxf(const std::string& entities, const std::string& blocks = "",
                const std::string& header = "") {
  std::string s;
  if (!header.empty()) s += group(0, "SECTION") + group(2, "HEADER") + header + group(0, "ENDSEC");
  s += group(0, "SECTION") + group(2, "TABLES") + group(0, "TABLE") + group(2, "LAYER");
  for (const char* layer : {"SITE", "OBST", "PTS"})
    s += group(0, "LAYER") + group(2, layer) + group(70, "0");
  s += group(0, "ENDTAB") + group(0, "ENDSEC");
  if (!blocks.empty()) s += group(0, "SECTION") + group(2, "BLOCKS") + blocks + group(0, "ENDSEC");
  return s + group(0, "SECTION") + group(2, "ENTITIES") + entities + group(0, "ENDSEC") +
         group(0, "EOF");
}

const std::string kSite = lwpolyline("A1", "SITE", {"0 0", "100 0", "100 60", "0 60"});

struct Loaded {
  LoadResult result;
  std::string errors;  ///< every diagnostic, one a line
};

Loaded load(const std::string& drawing, const std::string& site_extra = "",
            const std::string& rest = "") {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(SITESIM_BINARY_DIR) / "test-scratch" / "dxf_site" / info->name();
  fs::create_directories(dir);
  std::ofstream(dir / "plan.dxf", std::ios::binary) << drawing;
  std::ofstream(dir / "s.yaml") << "sitesim: 1\nsite:\n  dxf: plan.dxf\n  scale: 1\n"
                                   "  layers: {boundary: SITE, obstacles: [OBST], points: PTS}\n"
                                << site_extra << rest;
  Loaded l{load_scenario_file((dir / "s.yaml").string()), {}};
  for (const auto& d : l.result.diagnostics) l.errors += d.to_string() + "\n";
  return l;
}

TEST(DxfSite, PolylinesTextsAndPointsBecomeTheSite) {
  const auto l = load(dxf(kSite + lwpolyline("B2", "OBST", {"10 10", "30 10", "30 20", "10 20"}) +
                          text("C3", "OBST", 15, 15, "hut") +
                          lwpolyline("B3", "obst", {"50 10", "60 10", "60 20"}) +
                          text("D4", "PTS", 5, 5, "gate") +
                          text("D5", "PTS", 95, 55, "{\\fArial|b1;Yard}\\PNorth", "MTEXT")));
  ASSERT_TRUE(l.result.scenario) << l.errors;
  const Site& s = l.result.scenario->site;
  EXPECT_EQ(s.boundary.size(), 4u);
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_EQ(s.obstacles[0].id, "hut");  // the text inside it
  EXPECT_EQ(s.obstacles[1].id, "B3");   // no text: its handle; layer names ignore case
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(s.points[0].name, "gate");
  EXPECT_EQ(s.points[1].name, "Yard North");  // MTEXT codes stripped, \P a space
  EXPECT_EQ(s.points[1].xy, Vec2(95, 55));
}

TEST(DxfSite, BulgesAreFlattenedWithinTheTolerance) {
  // The top edge is a half circle (bulge 1) of radius 5 centred at (20, 20).
  const auto l =
      load(dxf(kSite + lwpolyline("B2", "OBST", {"15 10", "25 10", "25 20 1", "15 20"})));
  ASSERT_TRUE(l.result.scenario) << l.errors;
  const Polygon& p = l.result.scenario->site.obstacles.at(0).polygon;
  // Sagitta r (1 - cos(step / 2)) <= 0.01 gives a step of 2 acos(0.998) = 0.12652: 25 chords over pi.
  EXPECT_EQ(p.size(), 4u + 24u);
  double worst = 0.0;
  for (const Vec2& v : p)
    if (v.y() > 20.0 + 1e-9) worst = std::max(worst, std::abs((v - Vec2(20, 20)).norm() - 5.0));
  EXPECT_LT(worst, 1e-9);  // vertices lie on the arc
  double area = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2& a = p[i];
    const Vec2& b = p[(i + 1) % p.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  const double exact = 100.0 + M_PI * 25.0 / 2.0;
  EXPECT_NEAR(std::abs(area) / 2.0, exact,
              M_PI * 5.0 * 0.01);  // at most arc length x tolerance is cut off
  EXPECT_LT(std::abs(area) / 2.0, exact);
}

TEST(DxfSite, InsertsOnListedLayersAreExplodedOthersIgnored) {
  const std::string block =
      group(0, "BLOCK") + group(8, "0") + group(2, "PAD") + group(70, "0") + group(10, "1") +
      group(20, "1") + lwpolyline("E1", "0", {"1 1", "3 1", "3 2", "1 2"}) + group(0, "ENDBLK");
  const auto insert = [](const std::string& h, const std::string& layer, const char* angle) {
    return group(0, "INSERT") + group(5, h) + group(8, layer) + group(2, "PAD") + group(10, "50") +
           group(20, "30") + group(41, "2") + group(42, "2") + group(50, angle);
  };
  const auto l =
      load(dxf(kSite + insert("F1", "OBST", "90") + insert("F2", "FURNITURE", "0"), block));
  ASSERT_TRUE(l.result.scenario) << l.errors;
  const auto& obs = l.result.scenario->site.obstacles;
  ASSERT_EQ(obs.size(), 1u);
  EXPECT_EQ(obs[0].id, "F1/E1");
  // (x, y) -> (50, 30) + rot90(2 (x - 1, y - 1)): (1,1)->(50,30), (3,1)->(50,34), (3,2)->(48,34), (1,2)->(48,30)
  const Polygon want{{50, 30}, {50, 34}, {48, 34}, {48, 30}};
  ASSERT_EQ(obs[0].polygon.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_LT((obs[0].polygon[i] - want[i]).norm(), 1e-12) << i;
}

TEST(DxfSite, InsunitsConvertsToTheScenarioUnit) {
  const std::string header = group(9, "$INSUNITS") + group(70, "4");  // millimetres
  const std::string drawing =
      dxf(lwpolyline("A1", "SITE", {"0 0", "100000 0", "100000 60000", "0 60000"}), "", header);
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(SITESIM_BINARY_DIR) / "test-scratch" / "dxf_site" / info->name();
  fs::create_directories(dir);
  std::ofstream(dir / "plan.dxf", std::ios::binary) << drawing;
  std::ofstream(dir / "s.yaml")
      << "sitesim: 1\nunits: {length: ft}\nsite:\n  dxf: plan.dxf\n  layers: {boundary: SITE}\n";
  const LoadResult r = load_scenario_file((dir / "s.yaml").string());
  ASSERT_TRUE(r.scenario);
  EXPECT_NEAR(r.scenario->site.boundary[1].x(), 100.0 / 0.3048, 1e-9);
}

TEST(DxfSite, YamlEntriesAddAttributesAndObstacles) {
  const auto l = load(dxf(kSite + lwpolyline("B2", "OBST", {"10 10", "30 10", "30 20", "10 20"})),
                      "  points: {office: [90, 50]}\n"
                      "  obstacles:\n    - {id: B2, initially: absent}\n    - {id: shed, rect: "
                      "{min: [70, 40], max: [80, 50]}}\n");
  ASSERT_TRUE(l.result.scenario) << l.errors;
  const Site& s = l.result.scenario->site;
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_FALSE(s.obstacles[0].initially_present);
  EXPECT_EQ(s.obstacles[1].id, "shed");
  ASSERT_EQ(s.points.size(), 1u);
}

TEST(DxfSite, ErrorsNameTheFileAndTheEntity) {
  EXPECT_NE(load(dxf(kSite + lwpolyline("B7", "OBST", {"10 10", "30 10", "30 20"}, false)))
                .errors.find("site.dxf: plan.dxf: entity B7 (LWPOLYLINE on layer 'OBST', line "),
            std::string::npos);
  const std::string bow =
      dxf(kSite + lwpolyline("B8", "OBST", {"10 10", "30 20", "30 10", "10 20"}));
  const auto line =
      1 + std::count(bow.begin(), bow.begin() + static_cast<long>(bow.find("0\nLWPOLYLINE\n5\nB8")),
                     '\n');
  EXPECT_NE(load(bow).errors.find(
                "entity B8 (LWPOLYLINE on layer 'OBST', line " + std::to_string(line) +
                ") is not a simple polygon: it is self-intersecting: edge 0 crosses edge 2"),
            std::string::npos)
      << load(bow).errors;
  const std::string no_table =
      group(0, "SECTION") + group(2, "ENTITIES") + kSite + group(0, "ENDSEC") + group(0, "EOF");
  const auto missing = load(no_table);
  EXPECT_NE(missing.errors.find(
                "site.layers.obstacles[0]: layer 'OBST' is not in plan.dxf (its layers: SITE)"),
            std::string::npos)
      << missing.errors;
  const std::string whole = dxf(kSite);
  const std::string no_eof = whole.substr(0, whole.size() - 6);  // without "0\nEOF\n"
  EXPECT_NE(load(no_eof).errors.find("plan.dxf: the file ends at line "), std::string::npos)
      << load(no_eof).errors;
  EXPECT_NE(load(no_eof).errors.find("without its closing '0 / EOF' group (truncated?)"),
            std::string::npos);
  const std::string cut =
      whole.substr(0, whole.find("LWPOLYLINE") + 11) + "5\n";  // a code without its value
  EXPECT_NE(
      load(cut).errors.find("the file ends after group code 5 without its value (truncated?)"),
      std::string::npos)
      << load(cut).errors;
}

TEST(DxfSite, HostileCountsAndNestingAreLimited) {
  std::string huge = dxf(kSite + group(0, "LWPOLYLINE") + group(5, "C1") + group(8, "OBST") +
                         group(90, "2000000000"));
  EXPECT_NE(load(huge).errors.find(
                "count '2000000000' (group code 90) is not a whole number from 0 to 1000000"),
            std::string::npos);
  const std::string self = group(0, "BLOCK") + group(2, "LOOP") + group(10, "0") + group(20, "0") +
                           group(0, "INSERT") + group(5, "L2") + group(8, "0") + group(2, "LOOP") +
                           group(10, "1") + group(20, "0") + group(0, "ENDBLK");
  const auto l = load(dxf(kSite + group(0, "INSERT") + group(5, "L1") + group(8, "OBST") +
                              group(2, "LOOP") + group(10, "0") + group(20, "0"),
                          self));
  EXPECT_NE(l.errors.find("blocks nest more than 16 levels deep (block 'LOOP' inserts itself?)"),
            std::string::npos)
      << l.errors;
}

}  // namespace
}  // namespace sitesim::activities
