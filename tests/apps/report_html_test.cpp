// report.html: self-contained, embeds the run's epochs and trips, deterministic
// bytes, safe against markup in scenario text; `sitesim run` writes it.
#include "cli_helpers.h"
#include "report_html.h"

#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <regex>

namespace sitesim::cli {
namespace {

using nlohmann::json;

struct Shipped {
  activities::Scenario scenario;
  activities::RunResult result;
};

const Shipped& earthmoving() {
  static const Shipped s = [] {
    Shipped out{activities::load_scenario_or_throw(test::source_path("scenarios/earthmoving.yaml")),
                {}};
    out.result = activities::run_scenario(out.scenario);
    return out;
  }();
  return s;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

json embedded_data(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"sitesim-data\">";
  const auto a = page.find(open);
  EXPECT_NE(a, std::string::npos);
  const auto b = page.find("</script>", a);
  return json::parse(page.substr(a + open.size(), b - a - open.size()));
}

TEST(ReportHtml, IsOneSelfContainedPage) {
  const std::string page = render_report_html(earthmoving().scenario, earthmoving().result);
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(count(page, "<script"), 2u);  // the data and the inline script, nothing else
  EXPECT_EQ(count(page, "<style"), 1u);
  for (const char* banned :
       {" src=", "<link", "@import", "<iframe", "<img", "fetch(", "XMLHttpRequest"})
    EXPECT_EQ(count(page, banned), 0u) << banned;
  // Links only to the page's own anchors; CSS url() only to in-page ids.
  const std::regex href(R"re(href\s*=\s*"([^"]*)")re");
  for (auto it = std::sregex_iterator(page.begin(), page.end(), href); it != std::sregex_iterator();
       ++it)
    EXPECT_EQ((*it)[1].str().rfind("#", 0), 0u) << (*it)[0].str();
  EXPECT_EQ(count(page, "url("), count(page, "url(#"));
  // The only http(s) text is the SVG namespace name, which browsers never fetch.
  EXPECT_EQ(count(page, "https://"), 0u);
  EXPECT_EQ(count(page, "http://"), count(page, "http://www.w3.org/2000/svg"));
}

TEST(ReportHtml, EmbedsEveryEpochTripAndBodyOfTheShippedScenario) {
  const auto& rep = earthmoving().result.replications.at(0);
  const json d = embedded_data(render_report_html(earthmoving().scenario, earthmoving().result));
  ASSERT_EQ(d["epochs"].size(), rep.epochs.size());
  ASSERT_GE(rep.epochs.size(), 2u);  // the spoil pile appears when excavation starts
  for (std::size_t i = 0; i < rep.epochs.size(); ++i) {
    EXPECT_NEAR(d["epochs"][i]["start"].get<double>(), rep.epochs[i].start, 0.005);
    const json& layout = d["layouts"][d["epochs"][i]["layout"].get<std::size_t>()];
    EXPECT_EQ(layout["present"].get<std::vector<int>>().size(), rep.epochs[i].present.size());
    EXPECT_GT(layout["roadmap"]["edges"].size(), 0u);
  }
  ASSERT_LE(rep.trips.size(), ReportOptions{}.max_trips);
  ASSERT_EQ(d["trips"].size(), rep.trips.size());  // under the cap: all embedded
  for (std::size_t i = 0; i < rep.trips.size(); ++i) {
    EXPECT_EQ(d["trips"][i]["index"].get<std::int64_t>(), rep.trips[i].index);
    EXPECT_EQ(d["trips"][i]["path"].size(), rep.trips[i].path.size());
    EXPECT_EQ(d["trips"][i]["plan"].size(), rep.trips[i].plan.size());
  }
  ASSERT_EQ(d["bodies"].size(), rep.bodies.size());
  for (std::size_t i = 0; i < rep.bodies.size(); ++i)
    EXPECT_EQ(d["bodies"][i]["id"], rep.bodies[i].id);
  EXPECT_EQ(d["conflicts"].size(), rep.conflicts.size());
  EXPECT_EQ(d["activities"].size(), rep.activities.size());
  EXPECT_EQ(d["thinning"]["trips_total"].get<std::size_t>(), rep.trips.size());
}

TEST(ReportHtml, TripDiagramDrawsTheExecutedPlansKnots) {
  // The diagram's plan is the chosen plan's knots (trajectories.csv's rows),
  // to 0.01; a waiting trip shows its stop as two knots at one place.
  const auto& rep = earthmoving().result.replications.at(0);
  const json d = embedded_data(render_report_html(earthmoving().scenario, earthmoving().result));
  ASSERT_EQ(rep.trajectories.size(), rep.trips.size());
  int stops = 0;
  for (std::size_t i = 0; i < rep.trips.size(); ++i) {
    const auto& knots = rep.trajectories[i].knots;
    const auto flat = d["trips"][i]["trajectory"].get<std::vector<double>>();
    ASSERT_EQ(flat.size(), 3 * knots.size()) << i;
    for (std::size_t k = 0; k < knots.size(); ++k) {
      EXPECT_NEAR(flat[3 * k], knots[k].t, 0.005 + 1e-9);
      EXPECT_NEAR(flat[3 * k + 1], knots[k].p.x(), 0.005 + 1e-9);
      EXPECT_NEAR(flat[3 * k + 2], knots[k].p.y(), 0.005 + 1e-9);
      if (k > 0 && knots[k].p == knots[k - 1].p) ++stops;
    }
    EXPECT_EQ(d["trips"][i]["alternatives"].get<int>(), rep.trips[i].alternatives);
    if (!knots.empty()) {
      EXPECT_EQ(knots.back().t, rep.trips[i].arrive);
    }
  }
  EXPECT_GT(stops, 0);
}

TEST(ReportHtml, SameRunGivesTheSameBytes) {
  const auto& s = earthmoving();
  const std::string a = render_report_html(s.scenario, s.result);
  activities::RunOptions two_jobs;
  two_jobs.jobs = 2;
  EXPECT_EQ(a, render_report_html(s.scenario, activities::run_scenario(s.scenario, two_jobs)));
  EXPECT_EQ(a, render_report_html(s.scenario, s.result));
}

TEST(ReportHtml, ScenarioTextCannotCloseTheScriptOrInjectMarkup) {
  Shipped s = earthmoving();
  s.scenario.name = "</script><script>alert(1)</script>";
  s.scenario.description = "<b>bold</b> & co";
  s.scenario.site.obstacles[0].id = "a</script>b";
  s.result.replications[0].activities[0].id = "<!--x";
  const std::string page = render_report_html(s.scenario, s.result);
  EXPECT_EQ(count(page, "</script>"), 2u);
  EXPECT_EQ(count(page, "<!--"), 0u);
  EXPECT_NE(page.find("&lt;b&gt;bold&lt;/b&gt; &amp; co"), std::string::npos);
  const json d = embedded_data(page);  // still valid JSON with the original text
  EXPECT_EQ(d["scenario"], s.scenario.name);
  EXPECT_EQ(d["site"]["obstacles"][0]["id"], "a</script>b");
}

TEST(ReportHtml, CapsEmbeddedTripsAndKeepsTheNotableOnes) {
  const auto& s = earthmoving();
  ReportOptions opt;
  opt.max_trips = 6;
  const json d = embedded_data(render_report_html(s.scenario, s.result, opt));
  ASSERT_EQ(d["trips"].size(), 6u);
  EXPECT_EQ(d["thinning"]["trips_embedded"], 6);
  EXPECT_EQ(d["thinning"]["trips_total"], s.result.replications[0].trips.size());
  for (const auto& t : s.result.replications[0].trips) {
    if (t.naive_conflicts == 0 && t.residual_conflicts == 0) continue;
    const bool in = std::any_of(d["trips"].begin(), d["trips"].end(), [&](const json& j) {
      return j["index"].get<std::int64_t>() == t.index;
    });
    EXPECT_TRUE(in) << "trip " << t.index;
  }
  // The replay windows are those of the embedded trips only.
  EXPECT_LE(d["windows"].size(), 6u);
}

TEST(ReportHtml, StatesHowTheDataWasThinned) {
  const std::string page = render_report_html(earthmoving().scenario, earthmoving().result);
  EXPECT_NE(page.find("id=\"thinning\""), std::string::npos);
  EXPECT_NE(page.find("decimated with a tolerance of"), std::string::npos);
  const std::string n = std::to_string(earthmoving().result.replications[0].trips.size());
  EXPECT_NE(page.find(n + " of " + n + " trips"), std::string::npos);
}

TEST(ReportHtml, SvgPageInlinesTheSvgWithoutItsProlog) {
  const std::string page =
      render_svg_page("Trade-off <sweep>", "<?xml version=\"1.0\"?><svg><rect/></svg>");
  EXPECT_NE(page.find("<section class=\"figure\"><svg><rect/></svg></section>"), std::string::npos);
  EXPECT_EQ(count(page, "<?xml"), 0u);
  EXPECT_NE(page.find("Trade-off &lt;sweep&gt;"), std::string::npos);
}

TEST(ReportHtml, SvgPageLeadsWithItsReadingAndEscapesIt) {
  const std::string page =
      render_svg_page("t", "<svg/>", "From 1 to 8 <trucks> & more", "bars: <95%>");
  const std::size_t lead = page.find("<p id=\"reading\">From 1 to 8 &lt;trucks&gt; &amp; more</p>");
  ASSERT_NE(lead, std::string::npos) << page;
  EXPECT_LT(lead,
            page.find("<section class=\"figure\">"));  // the reading comes first, then the chart
  EXPECT_NE(page.find("<p class=\"note\">bars: &lt;95%&gt;</p></section>"), std::string::npos);
  EXPECT_EQ(render_svg_page("t", "<svg/>").find("id=\"reading\""),
            std::string::npos);  // none without a lead
}

TEST(ReportCli, RunWritesReportUnlessAskedNot) {
  const auto dir = test::scratch_dir("report_cli");
  const std::string scenario = test::source_path("scenarios/earthmoving.yaml");
  auto r =
      test::run_sitesim("run " + scenario + " -o " + (dir / "with").string() + " -q", dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string page = test::read_file(dir / "with" / "report.html");
  EXPECT_EQ(page, render_report_html(earthmoving().scenario, earthmoving().result));
  r = test::run_sitesim("run " + scenario + " -o " + (dir / "without").string() + " -q --no-report",
                        dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "without" / "summary.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "without" / "report.html"));
}

// A crane failing every 4 s of operating time for 3 s on its 10 s drive
// fails twice (at operating times 4 and 8; 12 is past the end of the drive):
// summary.json and the report's summary table both say so.
TEST(ReportCli, EquipmentBreakdownsReachSummaryJsonAndTheReport) {
  const auto dir = test::scratch_dir("report_equipment_breakdowns");
  std::ofstream(dir / "crane.yaml")
      << "sitesim: 1\nsite:\n  boundary: [[0, 0], [120, 0], [120, 100], [0, 100]]\n"
         "  points: {pit: [10, 50], dump: [110, 50]}\n"
         "equipment:\n  - {id: crane, radius: 2, speed: 10, route: [pit, dump],"
         " breakdowns: {every: 4, repair: 3}}\n"
         "run: {seed: 5, horizon: 100}\n";
  const auto r = test::run_sitesim(
      "run " + (dir / "crane.yaml").string() + " -o " + (dir / "out").string() + " -q",
      dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json summary = json::parse(test::read_file(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["equipment"]["crane"]["breakdowns"], 2.0) << summary["equipment"].dump();
  EXPECT_EQ(summary["equipment"]["crane"]["repair_time"], 6.0) << summary["equipment"].dump();
  const std::string page = test::read_file(dir / "out" / "report.html");
  EXPECT_NE(
      page.find(
          "<tr><th>equipment breakdowns</th><td>crane: 2 breakdowns, 6.0 s in repair</td></tr>"),
      std::string::npos);
  // Without breakdowns the row is absent.
  EXPECT_EQ(
      render_report_html(earthmoving().scenario, earthmoving().result).find("equipment breakdowns"),
      std::string::npos);
}

TEST(ReportCli, ReportShowsTheReplicationAskedFor) {
  const auto dir = test::scratch_dir("report_replication");
  const std::string scenario = test::source_path("scenarios/earthmoving.yaml");
  auto r = test::run_sitesim("run " + scenario + " -o " + (dir / "r1").string() +
                                 " -q --replications 2 --report-replication 1",
                             dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string page = test::read_file(dir / "r1" / "report.html");
  EXPECT_NE(page.find("replication 1 of 2"), std::string::npos);
  EXPECT_EQ(page.find("replication 0 of 2"), std::string::npos);
  // Out of range: a usage error before anything runs, naming the valid range.
  r = test::run_sitesim("run " + scenario + " -o " + (dir / "bad").string() +
                            " -q --replications 2 --report-replication 2",
                        dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--report-replication 2: the run has 2 replications (0..1)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad" / "summary.json"));
}

}  // namespace
}  // namespace sitesim::cli
