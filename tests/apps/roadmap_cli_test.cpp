// `sitesim roadmap` against its contract (docs/cli.md):
// JSON fields, exact path ends, unreachable as a status with exit 0, and an
// SVG that is well-formed XML with a legend and a scale bar.
#include "cli_helpers.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

namespace sitesim::test {
namespace {

using nlohmann::json;

json run_roadmap(const std::string& args, const std::filesystem::path& dir,
                 CommandResult* out = nullptr) {
  const auto r =
      run_sitesim("roadmap " + args + " --json " + (dir / "r.json").string(), dir.string());
  if (out) *out = r;
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return json::parse(read_file(dir / "r.json"));
}

void expect_path_contract(const json& p, double x0, double y0, double x1, double y1) {
  ASSERT_TRUE(p.is_object());
  for (const char* k : {"length", "points", "min_clearance"}) EXPECT_TRUE(p.contains(k)) << k;
  const json& pts = p["points"];
  ASSERT_GE(pts.size(), 2u);
  EXPECT_EQ(pts.front()[0].get<double>(), x0);  // exactly the start and the goal
  EXPECT_EQ(pts.front()[1].get<double>(), y0);
  EXPECT_EQ(pts.back()[0].get<double>(), x1);
  EXPECT_EQ(pts.back()[1].get<double>(), y1);
  double len = 0.0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    len += std::hypot(pts[i + 1][0].get<double>() - pts[i][0].get<double>(),
                      pts[i + 1][1].get<double>() - pts[i][1].get<double>());
  EXPECT_NEAR(p["length"].get<double>(), len, 1e-9 * len);
}

TEST(RoadmapCli, JsonHoldsVerticesEdgesPathAndAlternatives) {
  const auto dir = scratch_dir("roadmap-json");
  const json j = run_roadmap(source_path("scenarios/paper/site.yaml") + " --from C --to D", dir);
  EXPECT_EQ(j["epoch"], 0);
  ASSERT_GT(j["vertices"].size(), 10u);
  ASSERT_GT(j["edges"].size(), 10u);
  const std::size_t nv = j["vertices"].size();
  for (const json& e : j["edges"]) {
    for (const char* k : {"a", "b", "length", "clearance"}) ASSERT_TRUE(e.contains(k)) << k;
    ASSERT_LT(e["a"].get<std::size_t>(), nv);
    ASSERT_LT(e["b"].get<std::size_t>(), nv);
    const json &a = j["vertices"][e["a"].get<std::size_t>()],
               &b = j["vertices"][e["b"].get<std::size_t>()];
    const double len = std::hypot(a[0].get<double>() - b[0].get<double>(),
                                  a[1].get<double>() - b[1].get<double>());
    EXPECT_NEAR(e["length"].get<double>(), len, 1e-9 * std::max(1.0, len));
    EXPECT_GE(e["clearance"].get<double>(), 0.0);
  }
  expect_path_contract(j["path"], 71, 42, 95, 115);
  EXPECT_GE(j["path"]["min_clearance"].get<double>(), 1.0);  // worker radius 0.5 + margin 0.5
  EXPECT_FALSE(j.contains("status"));
  ASSERT_TRUE(j["alternatives"].is_array());
  EXPECT_EQ(j["alternatives"].size(), 4u);  // planning.alternatives = 5, the first is "path"
  double prev = j["path"]["length"].get<double>();
  for (const json& a : j["alternatives"]) {
    expect_path_contract(a, 71, 42, 95, 115);
    EXPECT_GE(a["length"].get<double>(), prev);
    prev = a["length"].get<double>();
  }
}

TEST(RoadmapCli, WithoutFromAndToThereIsNoPath) {
  const auto dir = scratch_dir("roadmap-nopath");
  const json j = run_roadmap(source_path("scenarios/paper/site.yaml"), dir);
  EXPECT_FALSE(j.contains("path"));
  EXPECT_FALSE(j.contains("alternatives"));
  EXPECT_GT(j["edges"].size(), 10u);
}

TEST(RoadmapCli, CoordinatesAreAcceptedForFromAndTo) {
  const auto dir = scratch_dir("roadmap-xy");
  const json j =
      run_roadmap(source_path("scenarios/paper/site.yaml") + " --from 5,70 --to 135,60", dir);
  expect_path_contract(j["path"], 5, 70, 135, 60);
}

TEST(RoadmapCli, UnreachableGoalIsANullPathWithAStatusAndExitZero) {
  const auto dir = scratch_dir("roadmap-unreachable");
  // A wall from the south boundary to the north one splits the site in two.
  const std::string yaml =
      "sitesim: 1\nname: split site\nsite:\n  boundary: [[0, 0], [100, 0], [100, 50], [0, 50]]\n"
      "  points: {W: [20, 25], E: [80, 25]}\n  obstacles:\n"
      "    - id: wall\n      rect: {min: [48, 0], max: [52, 50]}\n";
  { std::ofstream(dir / "split.yaml") << yaml; }
  CommandResult r;
  const json j = run_roadmap(
      (dir / "split.yaml").string() + " --from W --to E --svg " + (dir / "r.svg").string(), dir,
      &r);
  EXPECT_TRUE(j.contains("path"));
  EXPECT_TRUE(j["path"].is_null());
  EXPECT_EQ(j["status"], "unreachable");
  EXPECT_NE(r.out.find("unreachable"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "r.svg"));
}

TEST(RoadmapCli, BadOptionsAreUsageErrors) {
  const auto dir = scratch_dir("roadmap-usage");
  const std::string sc = source_path("scenarios/paper/site.yaml");
  EXPECT_EQ(run_sitesim("roadmap " + sc, dir.string()).exit_code, 2);  // --json is required
  const auto r =
      run_sitesim("roadmap " + sc + " --from C --json " + (dir / "r.json").string(), dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--from and --to go together"), std::string::npos) << r.err;
}

// Tags balance (a stack of open elements), every attribute is quoted and no
// text holds a bare '<' or '&': enough of XML well-formedness for our writer.
std::string xml_problem(const std::string& s) {
  std::vector<std::string> open;
  const std::regex tag(R"(<(/?)([A-Za-z][\w:-]*)((?:\s+[\w:-]+="[^"<]*")*)\s*(/?)>)");
  std::size_t at = 0;
  if (s.rfind("<svg", 0) != 0 && s.rfind("<?xml", 0) != 0)
    return "does not start with <svg or <?xml";
  if (s.rfind("<?xml", 0) == 0) at = s.find("?>") + 2;
  while (at < s.size()) {
    const std::size_t lt = s.find('<', at);
    const std::string text = s.substr(at, (lt == std::string::npos ? s.size() : lt) - at);
    if (std::regex_search(text, std::regex("&(?!(amp|lt|gt|quot|apos|#[0-9]+);)")))
      return "bare & in " + text;
    if (lt == std::string::npos) break;
    std::smatch m;
    const std::string rest = s.substr(lt, std::min<std::size_t>(4096, s.size() - lt));
    if (!std::regex_search(rest, m, tag, std::regex_constants::match_continuous))
      return "bad tag at " + rest.substr(0, 60);
    if (m[1] == "/") {
      if (open.empty() || open.back() != m[2]) return "unbalanced </" + m[2].str() + ">";
      open.pop_back();
    } else if (m[4] != "/") {
      open.push_back(m[2]);
    }
    at = lt + static_cast<std::size_t>(m.length(0));
  }
  return open.empty() ? "" : "unclosed <" + open.back() + ">";
}

TEST(RoadmapCli, TheXmlCheckRejectsBrokenDocuments) {
  EXPECT_EQ(xml_problem("<svg a=\"1\"><g><line/></g><text>A &amp; B</text></svg>"), "");
  EXPECT_NE(xml_problem("<svg><g></svg>"), "");
  EXPECT_NE(xml_problem("<svg><text>A & B</text></svg>"), "");
  EXPECT_NE(xml_problem("<svg a=1></svg>"), "");
  EXPECT_NE(xml_problem("<svg><g>"), "");
}

TEST(RoadmapCli, SvgIsWellFormedWithLegendScaleBarAndLabels) {
  const auto dir = scratch_dir("roadmap-svg");
  run_roadmap(source_path("scenarios/paper/site.yaml") + " --from C --to D --svg " +
                  (dir / "r.svg").string(),
              dir);
  const std::string svg = read_file(dir / "r.svg");
  EXPECT_EQ(xml_problem(svg), "");
  for (const char* s : {"shortest path", "alternative 2", "clearance", "building-1", "office",
                        ">C<", ">D<", "id=\"legend\"", "id=\"scale-bar\"", " ft<"})
    EXPECT_NE(svg.find(s), std::string::npos) << s;
}

// Machines as the routes are drawn (docs/cli.md): on these 100 m sites the
// scale is 7 px/m from (40, 60 + site height). The excavator's boom at dig
// (180 deg) is the box x in [31, 40], y in [19.4, 20.6]; its swing sector
// starts at the base (40, 20) and reaches hypot(9, 0.6) = 9.02 m. The
// crane's jib circle is 40 m, its drop zone (radius 4) sweeps a band 8 m
// wide, and its 4 m x 2 m load hangs at pick (20, 50) along the jib.
TEST(RoadmapCli, SvgDrawsMachinesWhereTheyReach) {
  const auto dir = scratch_dir("roadmap-machines");
  run_roadmap(source_path("scenarios/suites/regression/excavator_loading_beside_survey.yaml") +
                  " --svg " + (dir / "e.svg").string(),
              dir);
  const std::string e = read_file(dir / "e.svg");
  EXPECT_EQ(xml_problem(e), "");
  for (const char* s :
       {"id=\"machines\"", "<polygon points=\"257,274.2 320,274.2 320,265.8 257,265.8 \"",
        "<polygon points=\"320,270 256.86,270 ", ">excavator<", "excavator swing zone: excavator"})
    EXPECT_NE(e.find(s), std::string::npos) << s;
  run_roadmap(source_path("scenarios/suites/regression/tower_crane_over_walkway.yaml") + " --svg " +
                  (dir / "c.svg").string(),
              dir);
  const std::string c = read_file(dir / "c.svg");
  EXPECT_EQ(xml_problem(c), "");
  for (const char* s : {"<circle cx=\"390\" cy=\"410\" r=\"280\"", "stroke-width:56.0\"",
                        "points=\"180,410 ", "<polygon points=\"166,417 194,417 194,403 166,403 \"",
                        ">tower-crane<", "crane drop zone while lifting: tower-crane"})
    EXPECT_NE(c.find(s), std::string::npos) << s;
  // A site without machines draws none.
  run_roadmap(source_path("scenarios/paper/site.yaml") + " --svg " + (dir / "p.svg").string(), dir);
  EXPECT_EQ(read_file(dir / "p.svg").find("id=\"machines\""), std::string::npos);
}

TEST(RoadmapCli, OutputIsByteIdenticalAcrossRuns) {
  const auto dir = scratch_dir("roadmap-determinism");
  const std::string args = source_path("scenarios/paper/site.yaml") + " --from C --to D --svg ";
  run_roadmap(args + (dir / "a.svg").string(), dir);
  const std::string j1 = read_file(dir / "r.json");
  run_roadmap(args + (dir / "b.svg").string(), dir);
  EXPECT_EQ(read_file(dir / "r.json"), j1);
  EXPECT_EQ(read_file(dir / "a.svg"), read_file(dir / "b.svg"));
}

// A site whose layout changes twice: the pad goes up at 100 s, the fence
// comes down at 200 s. The same three layouts written as static sites.
std::string phased_site(const std::string& pad, const std::string& fence, bool with_activities) {
  std::string s =
      "sitesim: 1\nsite:\n  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]\n  obstacles:\n"
      "    - {id: hut, rect: {min: [10, 10], max: [25, 30]}}\n"
      "    - {id: pad, rect: {min: [40, 20], max: [55, 40]}, initially: " +
      pad +
      "}\n"
      "    - {id: fence, rect: {min: [70, 0], max: [72, 45]}, initially: " +
      fence + "}\n";
  if (with_activities)
    s += "activities:\n  - {id: wait, duration: 100}\n"
         "  - {id: pour, after: [wait], duration: 100, layout: {add: [pad]}}\n"
         "  - {id: open, after: [pour], duration: 50, layout: {remove: [fence]}}\n";
  return s;
}

// The roadmap JSON of `file` at `epoch_args`, without its `epoch` field.
std::string roadmap_without_epoch(const std::filesystem::path& file, const std::string& epoch_args,
                                  const std::filesystem::path& dir) {
  json j = run_roadmap(file.string() + epoch_args, dir);
  j.erase("epoch");
  return j.dump(1);
}

TEST(RoadmapCli, EveryEpochOfARunMatchesTheRoadmapOfItsStaticLayout) {
  const auto dir = scratch_dir("roadmap-epochs");
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  };
  const auto phased = write("phased.yaml", phased_site("absent", "present", true));
  const std::vector<std::filesystem::path> statics{
      write("e0.yaml", phased_site("absent", "present", false)),
      write("e1.yaml", phased_site("present", "present", false)),
      write("e2.yaml", phased_site("present", "absent", false))};
  std::vector<std::string> seen;
  for (int e = 0; e < 3; ++e) {
    const json j = run_roadmap(phased.string() + " --epoch " + std::to_string(e), dir);
    EXPECT_EQ(j["epoch"], e);
    const std::string got = roadmap_without_epoch(phased, " --epoch " + std::to_string(e), dir);
    EXPECT_EQ(got, roadmap_without_epoch(statics[static_cast<std::size_t>(e)], "", dir))
        << "epoch " << e;
    seen.push_back(got);
  }
  EXPECT_NE(seen[0], seen[1]);  // the layouts differ, so do their roadmaps
  EXPECT_NE(seen[1], seen[2]);
  // The seed and replication are accepted (this schedule is deterministic).
  EXPECT_EQ(roadmap_without_epoch(phased, " --epoch 2 --replication 3 --seed 9", dir), seen[2]);
}

TEST(RoadmapCli, EpochZeroHoldsWhatChangesAtTimeZero) {
  // The pad goes up at t = 0: the run's epoch 0 has it, as the planner sees it.
  const auto dir = scratch_dir("roadmap-epoch-zero");
  std::string text = phased_site("absent", "present", false) +
                     "activities:\n  - {id: pour, duration: 100, layout: {add: [pad]}}\n";
  std::ofstream(dir / "zero.yaml") << text;
  std::ofstream(dir / "static.yaml") << phased_site("present", "present", false);
  EXPECT_EQ(roadmap_without_epoch(dir / "zero.yaml", " --epoch 0", dir),
            roadmap_without_epoch(dir / "static.yaml", "", dir));
  const auto list =
      run_sitesim("roadmap " + (dir / "zero.yaml").string() + " --list-epochs", dir.string());
  EXPECT_NE(list.out.find("epoch 0: from t = 0 s, obstacles: hut, pad, fence\n"), std::string::npos)
      << list.out;
  EXPECT_EQ(list.out.find("epoch 1"), std::string::npos) << list.out;  // the pad stays: one epoch
}

TEST(RoadmapCli, ListEpochsAndAnEpochOutOfRangeNameTheEpochs) {
  const auto dir = scratch_dir("roadmap-list-epochs");
  std::ofstream(dir / "phased.yaml") << phased_site("absent", "present", true);
  const std::string file = (dir / "phased.yaml").string();
  const auto list = run_sitesim("roadmap " + file + " --list-epochs", dir.string());
  EXPECT_EQ(list.exit_code, 0) << list.err;
  const std::string want =
      "epoch 0: from t = 0 s, obstacles: hut, fence\n"
      "epoch 1: from t = 100 s, obstacles: hut, pad, fence\n"
      "epoch 2: from t = 200 s, obstacles: hut, pad\n";
  EXPECT_NE(list.out.find(want), std::string::npos) << list.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "r.json"));
  const auto bad = run_sitesim("roadmap " + file + " --epoch 3 --json " + (dir / "r.json").string(),
                               dir.string());
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("--epoch 3: replication 0 (seed 42) has epochs 0..2"), std::string::npos)
      << bad.err;
  EXPECT_NE(bad.err.find(want), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "r.json"));
}

// The <g id="routes"> group: one polyline per equipment route and per fleet
// travel step, with as many points as the route (one more for a loop).
std::vector<std::size_t> route_polylines(const std::string& svg) {
  const std::size_t begin = svg.find("<g id=\"routes\">"), end = svg.find("</g>", begin);
  std::vector<std::size_t> points;
  if (begin == std::string::npos || end == std::string::npos) return points;
  for (std::size_t at = svg.find("<polyline", begin); at < end;
       at = svg.find("<polyline", at + 1)) {
    const std::size_t p0 = svg.find("points=\"", at) + 8, p1 = svg.find('"', p0);
    std::istringstream in(svg.substr(p0, p1 - p0));
    std::string pair;
    std::size_t n = 0;
    while (in >> pair) ++n;
    points.push_back(n);
  }
  return points;
}

TEST(RoadmapCli, SvgDrawsEquipmentRoutesAndFleetLegsWithALegend) {
  const auto dir = scratch_dir("roadmap-routes");
  // The paper's site: one scripted truck going back and forth between A and B, no fleet.
  run_roadmap(source_path("scenarios/paper/site.yaml") + " --svg " + (dir / "paper.svg").string(),
              dir);
  const std::string paper = read_file(dir / "paper.svg");
  EXPECT_EQ(xml_problem(paper), "");
  EXPECT_EQ(route_polylines(paper), (std::vector<std::size_t>{2}));
  EXPECT_NE(paper.find(">equipment route: dump-truck<"), std::string::npos);
  EXPECT_EQ(paper.find("fleet travel leg"), std::string::npos);
  // Earthmoving: a truck fleet with two travel steps of three points each, no scripted equipment.
  run_roadmap(source_path("scenarios/earthmoving.yaml") + " --svg " + (dir / "em.svg").string(),
              dir);
  const std::string em = read_file(dir / "em.svg");
  EXPECT_EQ(route_polylines(em), (std::vector<std::size_t>{3, 3}));
  EXPECT_NE(em.find(">fleet travel leg: trucks<"), std::string::npos);
  EXPECT_EQ(em.find("equipment route"), std::string::npos);
  // The bands lie under the roadmap: the group comes before the first roadmap edge's colour.
  EXPECT_LT(em.find("<g id=\"routes\">"), em.find("stroke:rgb("));
}

}  // namespace
}  // namespace sitesim::test
