// schedule.import through the CLI: a scenario importing MSPDI or P6 XML and
// the same project written as YAML activities give the same bytes in every
// output file (summary.json aside from scenario_hash, which hashes different
// files), and activities.csv holds the dates worked out by hand.
#include "cli_helpers.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>
#include <sstream>

namespace sitesim::test {
namespace {

namespace fs = std::filesystem;

std::set<std::string> files_in(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

class ImportedVersusYaml : public ::testing::TestWithParam<const char*> {};

TEST_P(ImportedVersusYaml, GiveTheSameOutputs) {
  const std::string name = GetParam();
  const fs::path dir = scratch_dir("outputs");
  const fs::path x = dir / "imported", y = dir / "yaml";
  for (const auto& [scenario, out] :
       {std::pair{name + ".yaml", x}, std::pair{name + "-as-yaml.yaml", y}}) {
    const CommandResult r = run_sitesim("run '" + source_path("tests/schedule/" + scenario) +
                                            "' -o '" + out.string() + "' --quiet --jobs 2",
                                        dir.string());
    ASSERT_EQ(r.exit_code, 0) << scenario << "\n" << r.err;
  }
  const std::set<std::string> files = files_in(x);
  EXPECT_EQ(files, files_in(y));
  EXPECT_TRUE(files.count("activities.csv") && files.count("trips.csv") &&
              files.count("summary.json"));
  for (const std::string& f : files) {
    if (f == "summary.json") {
      auto a = nlohmann::json::parse(read_file(x / f)), b = nlohmann::json::parse(read_file(y / f));
      EXPECT_NE(a["scenario_hash"], b["scenario_hash"]);  // the XML's bytes are in it
      a.erase("scenario_hash");
      b.erase("scenario_hash");
      EXPECT_EQ(a, b) << f;
      continue;
    }
    EXPECT_TRUE(read_file(x / f) == read_file(y / f)) << name << ": " << f << " differs";
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, ImportedVersusYaml, ::testing::Values("mspdi", "p6"));

// activity -> (start, finish) of replication 0 in activities.csv.
std::map<std::string, std::pair<double, double>> dates(const std::string& csv) {
  std::map<std::string, std::pair<double, double>> out;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "replication,activity,start,finish,cycles,finished,down_time");
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) c.push_back(cell);
    if (c.size() == 7 && c[0] == "0") out[c[1]] = {std::stod(c[2]), std::stod(c[3])};
  }
  return out;
}

TEST(ScheduleImportCli, ActivitiesCsvHoldsTheHandDerivedDates) {
  const fs::path dir = scratch_dir("dates");
  const CommandResult r = run_sitesim("run '" + source_path("tests/schedule/mspdi.yaml") +
                                          "' -o '" + (dir / "out").string() + "' --quiet",
                                      dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto d = dates(read_file(dir / "out" / "activities.csv"));
  ASSERT_EQ(d.size(), 5u);
  // Survey 0-4 h and Clearing 0-1.5 h; Excavation (the trucks' work) 30 min
  // after both; Foundations 16 h right after it; Handover 1 h after that.
  EXPECT_EQ(d.at("2"), std::pair(0.0, 14400.0));
  EXPECT_EQ(d.at("3"), std::pair(0.0, 5400.0));
  EXPECT_EQ(d.at("4").first, 16200.0);
  EXPECT_GT(d.at("4").second, 16200.0);
  EXPECT_EQ(d.at("5").first, d.at("4").second);
  EXPECT_NEAR(d.at("5").second, d.at("4").second + 57600.0, 1e-6);
  EXPECT_NEAR(d.at("6").first, d.at("5").second + 3600.0, 1e-6);
  EXPECT_EQ(d.at("6").second, d.at("6").first);
}

}  // namespace
}  // namespace sitesim::test
