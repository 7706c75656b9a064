// A reversing truck end to end (scenarios/suites/regression/
// truck_reversing_into_bay.yaml, its hand derivation in its description):
// conflicts.csv names the part, equipment.csv gives the heading it faces,
// the (s, t) SVG shades the zone and the report carries it for the replay.
#include "cli_helpers.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace sitesim::test {
namespace {

const std::string kBay = "scenarios/suites/regression/truck_reversing_into_bay.yaml";

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    for (std::string c; std::getline(l, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

TEST(ReversingCli, TheNaiveConflictIsWithTheZoneAndTheTruckFacesAwayFromItsMotion) {
  const auto dir = scratch_dir("bay");
  const auto r = run_sitesim(
      "run " + source_path(kBay) + " -o " + (dir / "out").string() + " --no-report", dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto conflicts = csv_rows(read_file(dir / "out" / "conflicts.csv"));
  ASSERT_EQ(conflicts.size(), 2u);  // the header and the naive walk's one conflict
  EXPECT_EQ(conflicts[0].back(), "part");
  EXPECT_EQ(conflicts[1][4], "naive");
  EXPECT_EQ(conflicts[1].back(), "reversing_zone");
  // The truck moves -y from the bay mouth into the bay, facing +y (90 degrees) throughout.
  const auto knots = csv_rows(read_file(dir / "out" / "equipment.csv"));
  ASSERT_GT(knots.size(), 2u);
  std::size_t heading = 0;
  for (std::size_t c = 0; c < knots[0].size(); ++c)
    if (knots[0][c] == "heading") heading = c;
  ASSERT_GT(heading, 0u);
  for (std::size_t i = 1; i < knots.size(); ++i) EXPECT_EQ(knots[i][heading], "90") << i;
}

TEST(ReversingCli, TheSpacetimeSvgShadesTheZoneAndTheReportCarriesIt) {
  const auto dir = scratch_dir("bay-svg");
  const auto r = run_sitesim("plan " + source_path(kBay) + " --trip 0 --json " +
                                 (dir / "p.json").string() + " --svg " + (dir / "st.svg").string(),
                             dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string svg = read_file(dir / "st.svg");
  EXPECT_NE(svg.find("<polygon class=\"region zone\""), std::string::npos);
  EXPECT_NE(svg.find("reversing zone (exact)"), std::string::npos);
  const std::string json = read_file(dir / "p.json");
  EXPECT_NE(json.find("\"reversing_zone\""), std::string::npos) << json;  // a conflict's part
  const auto run =
      run_sitesim("run " + source_path(kBay) + " -o " + (dir / "out").string(), dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string html = read_file(dir / "out" / "report.html");
  // Reversing from t = 28 s until it reaches the bay at 28 + 40 / 1.25 = 60 s.
  EXPECT_NE(html.find("\"reversing\":[28.0,60.0],\"reversing_zone\":6.0"), std::string::npos);
}

}  // namespace
}  // namespace sitesim::test
