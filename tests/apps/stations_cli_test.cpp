// stations.csv and the `station` rows of conflicts.csv (docs/cli.md): a
// flagger 2 m beside a truck's route, whose conflict follows from the
// geometry, read back from the files; the same bytes with 1 and 2 jobs.
#include "cli_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace sitesim::test {
namespace {

std::vector<std::vector<std::string>> csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    for (std::string c; std::getline(l, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

TEST(StationsCsv, AFlaggerBesideTheTruckRouteIsListedWithItsConflict) {
  const auto dir = scratch_dir("stations");
  {
    std::ofstream f(dir / "flagger.yaml");
    f << "sitesim: 2\nsite:\n  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]\n"
         "equipment:\n  - {id: truck, radius: 2, speed: 5, route: [[10, 10], [90, 10]], pattern: "
         "once}\n"
         "workers:\n  - {id: flagger, radius: 0.5, speed: 1.5, work_at: {point: [50, 12], until: "
         "100}}\n"
         "planning: {safety_buffer: 1}\nrun: {horizon: 200}\n";
  }
  for (const char* jobs : {"1", "2"}) {
    const auto r = run_sitesim("run " + (dir / "flagger.yaml").string() +
                                   " --quiet --no-report --replications 2 --jobs " + jobs + " -o " +
                                   (dir / jobs).string(),
                               dir.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  for (const char* f : {"stations.csv", "conflicts.csv", "summary.json"})
    EXPECT_EQ(read_file(dir / "1" / f), read_file(dir / "2" / f)) << f;
  const auto st = csv(read_file(dir / "1" / "stations.csv"));
  ASSERT_EQ(st.size(), 3u);  // header + one per replication
  EXPECT_EQ(st[0][0] + "," + st[0][1] + "," + st[0][5] + "," + st[0][12],
            "replication,station,shape,min_separation");
  EXPECT_EQ(st[1][2], "flagger");
  EXPECT_EQ(st[1][3], "workers[0].work_at[0]");
  EXPECT_EQ(st[1][5], "point");
  EXPECT_EQ(st[1][8], "0");
  EXPECT_EQ(st[1][9], "100");
  EXPECT_EQ(st[1][10], "1");
  const double h = std::sqrt(3.5 * 3.5 - 4.0);  // R = 3.5 at 2 m off the route, truck at 5 m/s
  EXPECT_NEAR(std::stod(st[1][11]), 2.0 * h / 5.0, 1e-6);  // as the conflict ends are found
  EXPECT_EQ(st[1][12], "2");
  const auto cf = csv(read_file(dir / "1" / "conflicts.csv"));
  ASSERT_EQ(cf.size(), 3u);
  EXPECT_EQ(cf[1][3], "truck");
  EXPECT_EQ(cf[1][4], "station");
  EXPECT_NEAR(std::stod(cf[1][5]), (40.0 - h) / 5.0, 1e-9);
  const std::string summary = read_file(dir / "1" / "summary.json");
  EXPECT_NE(summary.find("\"stations\": 1"), std::string::npos) << summary;
}

}  // namespace
}  // namespace sitesim::test
