// Script injection through user text: ids, point names and the scenario
// name (units.length is m or ft, no free text) of tests/hostile/script-injection-ids-in-svg.yaml are
// <script> elements with XML specials, and the worker / equipment / obstacle
// ids and the name below are `<script>alert(1)</script>&"'`. Every SVG, HTML
// and XML writer must show them as text: no raw "<script" other than
// report.html's own two elements. (tests/browser/svg_injection_test.sh opens
// the files in Chromium.)
#include "cli_helpers.h"

#include <gtest/gtest.h>

#include <regex>

namespace sitesim::test {
namespace {

const std::string kPayload = "<script>alert(1)</script>&\"'";
const std::string kEscaped = "&lt;script&gt;alert(1)&lt;/script&gt;&amp;&quot;&#39;";

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The hostile corpus scenario with every id, the name and point name set to kPayload.
std::string hostile_scenario(const std::filesystem::path& dir) {
  std::string text = read_file(source_path("tests/hostile/script-injection-ids-in-svg.yaml"));
  // YAML double-quoted form of kPayload.
  const std::string yaml = "\"<script>alert(1)</script>&\\\"'\"";
  for (const char* key : {"name", "id"}) {
    text =
        std::regex_replace(text, std::regex(std::string("(\n *-? *") + key + ": ).*"), "$1" + yaml);
  }
  const auto file = dir / "hostile.yaml";
  std::ofstream(file) << text;
  return file.string();
}

void expect_no_raw_script(const std::filesystem::path& file, std::size_t own_elements = 0) {
  const std::string text = read_file(file);
  ASSERT_FALSE(text.empty()) << file;
  EXPECT_EQ(count(text, "<script"), own_elements) << file;
  EXPECT_EQ(count(text, "</script"), own_elements) << file;
  EXPECT_EQ(text.find(kPayload), std::string::npos) << file;
}

class Escaping : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = scratch_dir("escaping");
    file = hostile_scenario(dir);
  }
  CommandResult sitesim(const std::string& args) { return run_sitesim(args, dir.string()); }
  std::filesystem::path dir;
  std::string file;
};

TEST_F(Escaping, PlanSvgShowsEquipmentIdAsText) {
  ASSERT_EQ(sitesim("plan " + file + " --svg " + (dir / "st.svg").string() + " --json " +
                    (dir / "p.json").string())
                .exit_code,
            0);
  expect_no_raw_script(dir / "st.svg");
  EXPECT_NE(read_file(dir / "st.svg").find(kEscaped), std::string::npos);
}

TEST_F(Escaping, RoadmapSvgShowsObstacleIdsPointNamesAndTitleAsText) {
  ASSERT_EQ(sitesim("roadmap " + file + " --from C --to D --svg " + (dir / "r.svg").string() +
                    " --json " + (dir / "r.json").string())
                .exit_code,
            0);
  expect_no_raw_script(dir / "r.svg");
  // Title, obstacle label and point label.
  EXPECT_GE(count(read_file(dir / "r.svg"), kEscaped), 3u);
}

TEST_F(Escaping, ReportHtmlKeepsNamesInsideItsOwnScriptElements) {
  ASSERT_EQ(sitesim("run " + file + " -o " + (dir / "run").string() + " --quiet").exit_code, 0);
  const std::string page = read_file(dir / "run" / "report.html");
  expect_no_raw_script(dir / "run" / "report.html", 2);  // the data block and the page's script
  EXPECT_NE(page.find("<title>sitesim report: " + kEscaped + "</title>"), std::string::npos);
  // Inside the JSON data block, < > & are \u escapes: "</script>" cannot end it.
  EXPECT_NE(page.find("\\u003cscript\\u003ealert(1)\\u003c/script\\u003e\\u0026"),
            std::string::npos);
}

TEST_F(Escaping, SweepSvgAndPageShowTheScenarioNameAsText) {
  ASSERT_EQ(sitesim("sweep " + file + " --set run.seed=1,2 --replications 1 -o " +
                    (dir / "sw").string() + " --quiet")
                .exit_code,
            0);
  expect_no_raw_script(dir / "sw" / "sweep.svg");
  expect_no_raw_script(dir / "sw" / "report.html");
  EXPECT_NE(read_file(dir / "sw" / "sweep.svg").find(kEscaped), std::string::npos);
}

TEST_F(Escaping, JunitXmlShowsFileNamesAndMessagesAsText) {
  const auto suite = dir / "suite";
  std::filesystem::create_directories(suite);
  std::string text = read_file(file) + "expect:\n  trips.count: 7\n";
  std::ofstream(suite / (kPayload.substr(0, 17) + ".yaml")) << text;  // "<script>alert(1)<"
  const auto r =
      sitesim("check " + suite.string() + " --quiet --junit " + (dir / "j.xml").string());
  ASSERT_EQ(r.exit_code, 1) << r.err;
  expect_no_raw_script(dir / "j.xml");
  EXPECT_NE(read_file(dir / "j.xml").find("&lt;script&gt;alert(1)&lt;.yaml"), std::string::npos);
}

}  // namespace
}  // namespace sitesim::test
