// `sitesim plan` plans a trip of a run as `run` does (its JSON equals the
// trips.csv row), its selectors and their usage errors; trajectories.csv and
// equipment.csv checked against trips.csv and an independent recomputation.
#include "cli_helpers.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>

namespace sitesim::test {
namespace {

using Row = std::map<std::string, std::string>;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

// A CSV without quoted cells (the scenarios here have plain ids) as rows by column name.
std::vector<Row> read_csv(const std::filesystem::path& p) {
  std::istringstream in(read_file(p));
  std::string line;
  std::getline(in, line);
  const auto head = split(line);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    const auto cells = split(line);
    Row r;
    for (std::size_t i = 0; i < head.size() && i < cells.size(); ++i) r[head[i]] = cells[i];
    rows.push_back(r);
  }
  return rows;
}

double number(const std::string& cell) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  EXPECT_TRUE(ec == std::errc() && ptr == cell.data() + cell.size())
      << "not a number: '" << cell << "'";
  return v;
}

std::filesystem::path run_once(const std::string& scenario, const std::filesystem::path& dir,
                               const std::string& extra = "") {
  const auto r = run_sitesim("run " + scenario + " --replications 1 --no-report --quiet " + extra +
                                 " -o " + (dir / "run").string(),
                             dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return dir / "run";
}

nlohmann::json plan(const std::string& scenario, const std::string& selector,
                    const std::filesystem::path& dir, CommandResult* result = nullptr) {
  const auto out = dir / "plan.json";
  std::filesystem::remove(out);
  const auto r =
      run_sitesim("plan " + scenario + " " + selector + " --json " + out.string(), dir.string());
  if (result) *result = r;
  EXPECT_EQ(r.exit_code, 0) << selector << ": " << r.err;
  if (r.exit_code != 0) return nullptr;
  return nlohmann::json::parse(read_file(out));
}

void expect_row(const nlohmann::json& j, const Row& row, const std::string& where) {
  EXPECT_EQ(j["status"].get<std::string>(), row.at("status")) << where;
  EXPECT_EQ(j["reason"].get<std::string>(), row.at("reason")) << where;
  EXPECT_EQ(j["worker"].get<std::string>(), row.at("worker")) << where;
  EXPECT_EQ(j["source"].get<std::string>(), row.at("source")) << where;
  for (const char* k :
       {"depart", "length", "arrive", "wait", "naive_arrive", "exposure", "min_clearance"})
    EXPECT_EQ(j[k].get<double>(), number(row.at(k)))
        << where << " " << k;  // the same double: the same shortest text
  for (const char* k : {"epoch", "alternatives", "naive_conflicts", "residual_conflicts"})
    EXPECT_EQ(std::to_string(j[k].get<long long>()), row.at(k)) << where << " " << k;
}

TEST(PlanCli, JsonEqualsTheTripsCsvRowOfRun) {
  // The CLI's formatting on the first, middle and last trip of each top-level
  // scenario (every trip of every shipped scenario is compared in-process by
  // activities_tests PlanEqualsRun: the same replay_trip call).
  for (const char* name : {"earthmoving.yaml", "building-project.yaml", "paper/case-study.yaml"}) {
    const auto dir = scratch_dir(std::string("plan-") + (name[0] == 'p' ? "paper" : name));
    const std::string sc = source_path(std::string("scenarios/") + name);
    const auto rows = read_csv(run_once(sc, dir) / "trips.csv");
    ASSERT_FALSE(rows.empty()) << name;
    for (std::size_t i : {std::size_t{0}, rows.size() / 2, rows.size() - 1}) {
      CommandResult r;
      const auto j = plan(sc, "--trip " + rows[i].at("trip"), dir, &r);
      ASSERT_FALSE(j.is_null());
      expect_row(j, rows[i], std::string(name) + " trip " + rows[i].at("trip"));
      if (rows[i].at("status") != "unreachable") {
        EXPECT_NE(r.out.find(", arrive " + rows[i].at("arrive") + " "), std::string::npos) << r.out;
        EXPECT_NE(r.out.find("wait " + rows[i].at("wait") + "\n"), std::string::npos) << r.out;
      }
    }
  }
}

TEST(PlanCli, ReplicationSeedAndWorkerSelectors) {
  const auto dir = scratch_dir("plan-selectors");
  const std::string sc = source_path("scenarios/earthmoving.yaml");
  const auto r = run_sitesim(
      "run " + sc + " --replications 2 --seed 9 --no-report --quiet -o " + (dir / "run").string(),
      dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<Row> second;
  for (const auto& row : read_csv(dir / "run" / "trips.csv"))
    if (row.at("replication") == "1") second.push_back(row);
  ASSERT_GT(second.size(), 2u);
  const auto j = plan(sc, "--trip 2 --replication 1 --seed 9", dir);
  expect_row(j, second[2], "replication 1 trip 2");
  EXPECT_EQ(j["replication"], 1);
  EXPECT_EQ(j["seed"], 9);
  // --worker W --nth I: the first departure of that worker's trip I.
  const auto w = plan(sc, "--worker material-supply --nth 0 --replication 1 --seed 9", dir);
  expect_row(w, second[0], "material-supply nth 0");
  EXPECT_EQ(w["trip"], 0);
}

TEST(PlanCli, BadSelectorsAreUsageErrorsNamingTheRange) {
  const auto dir = scratch_dir("plan-bad");
  const std::string sc = source_path("scenarios/earthmoving.yaml");
  const auto rows = read_csv(run_once(sc, dir) / "trips.csv");
  const std::string n = std::to_string(rows.size());
  const std::string json = " --json " + (dir / "p.json").string();
  const std::vector<std::pair<std::string, std::string>> cases{
      {"--trip " + n, "replication 0 (seed 42) has " + n + " trip(s) (0.." +
                          std::to_string(rows.size() - 1) + ")"},
      {"--trip -1", "--trip"},
      {"--replication 100000", "replications are numbered 0..99999"},
      {"--worker nobody", "no worker 'nobody' (workers: material-supply)"},
      {"--worker material-supply --nth 1", "worker 'material-supply' has 1 trip(s) (0..0)"},
      {"--trip 0 --worker material-supply", "give one of them"},
      {"--mode paper", "--mode is gone"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = run_sitesim("plan " + sc + " " + args + json, dir.string());
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "p.json")) << args;
  }
}

TEST(PlanCli, SvgShowsTheChosenPlan) {
  const auto dir = scratch_dir("plan-svg");
  const std::string sc = source_path("scenarios/paper/case-study.yaml");
  const auto r = run_sitesim("plan " + sc + " --trip 0 --json " + (dir / "p.json").string() +
                                 " --svg " + (dir / "st.svg").string(),
                             dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(read_file(dir / "p.json"));
  const std::string svg = read_file(dir / "st.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_EQ(j["status"], "safe");
  EXPECT_GT(j["wait"].get<double>(), 0.0);
  EXPECT_FALSE(j["forbidden_regions"].empty());
  // The plan's segments end where the row says it arrives.
  EXPECT_EQ(j["plan"]["segments"].back()["t1"].get<double>(), j["arrive"].get<double>());
}

TEST(PlanCli, SvgHasATitleAndClipsRegionsToThePlot) {
  const auto dir = scratch_dir("plan-svg-title");
  const std::string sc = source_path("scenarios/paper/case-study.yaml");
  const auto r = run_sitesim("plan " + sc + " --trip 0 --json " + (dir / "p.json").string() +
                                 " --svg " + (dir / "st.svg").string(),
                             dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(read_file(dir / "p.json"));
  const std::string svg = read_file(dir / "st.svg");
  // Scenario, trip and status, as the console line names them.
  const std::string title = "<text id=\"title\"";
  const std::size_t t = svg.find(title);
  ASSERT_NE(t, std::string::npos);
  const std::string line = svg.substr(t, svg.find("</text>", t) - t);
  for (const std::string& part :
       {std::string("Paper case study"), "trip 0 (" + j["worker"].get<std::string>() + ")",
        j["status"].get<std::string>()})
    EXPECT_NE(line.find(part), std::string::npos) << part << " in " << line;
  // The plot rectangle is the clip path; every region, box and plan line is inside the clipped group.
  ASSERT_NE(svg.find("<clipPath id=\"plot\"><rect x=\"60\" y=\"44\" width=\"640\" "
                     "height=\"480\"/></clipPath>"),
            std::string::npos);
  const std::size_t g0 = svg.find("<g clip-path=\"url(#plot)\">"), g1 = svg.find("</g>", g0);
  ASSERT_NE(g0, std::string::npos);
  std::size_t regions = 0;
  for (const char* cls :
       {"class=\"region\"", "class=\"box\"", "class=\"plan\"", "class=\"naive\""}) {
    for (std::size_t at = svg.find(cls); at != std::string::npos; at = svg.find(cls, at + 1)) {
      if (at > g1) {
        // Only the legend (after the plot) may draw these classes outside the group.
        EXPECT_GT(at, svg.rfind("s: distance along the path")) << cls;
        continue;
      }
      EXPECT_GT(at, g0) << cls;
      regions += std::string(cls) == "class=\"region\"";
    }
  }
  EXPECT_GT(regions, 0u);
}

double polyline_length(const std::vector<std::array<double, 3>>& knots) {
  double len = 0.0;
  for (std::size_t i = 1; i < knots.size(); ++i)
    len += std::hypot(knots[i][1] - knots[i - 1][1], knots[i][2] - knots[i - 1][2]);
  return len;
}

TEST(MotionFiles, TrajectoriesAgreeWithTripsCsv) {
  // earthmoving: office-door (100, 16) to storage-door (100, 104), across the haul road.
  const auto dir = scratch_dir("trajectories");
  const auto out = run_once(source_path("scenarios/earthmoving.yaml"), dir);
  std::map<std::string, std::vector<std::array<double, 3>>> knots;
  for (const auto& k : read_csv(out / "trajectories.csv"))
    knots[k.at("trip")].push_back({number(k.at("t")), number(k.at("x")), number(k.at("y"))});
  const auto rows = read_csv(out / "trips.csv");
  ASSERT_FALSE(rows.empty());
  int waited = 0;
  for (const auto& t : rows) {
    const auto& k = knots[t.at("trip")];
    if (t.at("status") == "unreachable") {
      EXPECT_TRUE(k.empty());
      continue;
    }
    ASSERT_GE(k.size(), 2u) << t.at("trip");
    EXPECT_EQ(k.front()[0], number(t.at("depart")));
    EXPECT_EQ(k.back()[0], number(t.at("arrive")));
    EXPECT_NEAR(k.front()[1], 100.0, 1e-9);
    EXPECT_NEAR(k.front()[2], 16.0, 1e-9);
    EXPECT_NEAR(k.back()[1], 100.0, 1e-9);
    EXPECT_NEAR(k.back()[2], 104.0, 1e-9);
    EXPECT_NEAR(polyline_length(k), number(t.at("length")), 1e-9 * number(t.at("length")));
    double stopped = 0.0;
    for (std::size_t i = 1; i < k.size(); ++i) {
      EXPECT_LE(k[i - 1][0], k[i][0]);
      const double d = std::hypot(k[i][1] - k[i - 1][1], k[i][2] - k[i - 1][2]);
      if (d == 0.0) {
        stopped += k[i][0] - k[i - 1][0];
      } else {
        EXPECT_NEAR(d / (k[i][0] - k[i - 1][0]), 1.2, 1e-9);  // walks at its speed or stands
      }
    }
    EXPECT_NEAR(stopped, number(t.at("wait")), 1e-9);
    waited += stopped > 0.0 ? 1 : 0;
  }
  EXPECT_GT(waited, 0);  // some trip waits: the check of the stops is not vacuous
}

// A back-and-forth truck between (10, 50) and (90, 50) at 4 m/s from t = 5: it
// passes A at 5 + 40k and B at 25 + 40k; computed here, not by sitesim.
const char* kShuttle = R"(sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
equipment:
  - {id: shuttle, radius: 2, speed: 4, start: 5, route: [[10, 50], [90, 50]], pattern: back-and-forth}
workers:
  - id: w
    radius: 0.5
    speed: 1
    trips:
      - {path: [[50, 10], [50, 90]], depart: 100}
      - {path: [[20, 10], [20, 90]], depart: 2000}
run: {horizon: 1h}
)";

std::array<double, 2> shuttle_at(double t) {
  if (t <= 5.0) return {10.0, 50.0};
  const double phase = std::fmod(t - 5.0, 40.0);
  return {phase <= 20.0 ? 10.0 + 4.0 * phase : 90.0 - 4.0 * (phase - 20.0), 50.0};
}

TEST(MotionFiles, EquipmentRecomputedForAScriptedRoute) {
  const auto dir = scratch_dir("equipment");
  std::ofstream(dir / "s.yaml") << kShuttle;
  const auto out = run_once((dir / "s.yaml").string(), dir);
  const auto rows = read_csv(out / "equipment.csv");
  ASSERT_FALSE(rows.empty());
  std::vector<double> times;
  for (const auto& r : rows) {
    ASSERT_EQ(r.at("body"), "shuttle");
    const double t = number(r.at("t"));
    const auto p = shuttle_at(t);
    EXPECT_NEAR(number(r.at("x")), p[0], 1e-9) << t;
    EXPECT_NEAR(number(r.at("y")), p[1], 1e-9) << t;
    // A knot: the start, a turn at A or B; heading = the travel leaving it.
    const bool at_a = std::abs(p[0] - 10.0) < 1e-9, at_b = std::abs(p[0] - 90.0) < 1e-9;
    EXPECT_TRUE(at_a || at_b) << t;
    EXPECT_EQ(number(r.at("heading")), at_a ? 0.0 : 180.0) << t;
    EXPECT_EQ(r.at("on_site"), "true");
    times.push_back(t);
  }
  EXPECT_TRUE(std::is_sorted(times.begin(), times.end()));
  // Each trip's window [depart - 60, arrive + 60] is covered by knots around it.
  for (const auto& t : read_csv(out / "trips.csv")) {
    const double lo = number(t.at("depart")) - 60.0, hi = number(t.at("arrive")) + 60.0;
    const auto first = std::upper_bound(times.begin(), times.end(), lo);
    ASSERT_NE(first, times.begin()) << lo;
    EXPECT_LE(*(first - 1), lo);
    EXPECT_TRUE(std::any_of(times.begin(), times.end(), [&](double x) { return x >= hi; })) << hi;
  }
  // Between the two windows (t from about 240 to 1940) nothing is listed.
  EXPECT_FALSE(
      std::any_of(times.begin(), times.end(), [](double x) { return x > 400.0 && x < 1800.0; }));
}

TEST(MotionFiles, EquipmentHeadingIsKeptWhileTheBodyStands) {
  // The shuttle with a 2 s dwell at each end: cycle 44 s from t = 5; it
  // arrives at B at phase 20 (still heading +x while it stands), leaves at 22
  // (heading 180), arrives at A at 42 (still 180), leaves at 44 (0).
  const auto dir = scratch_dir("equipment-dwell");
  std::string text = kShuttle;
  text.replace(text.find("pattern: back-and-forth}"), 24, "pattern: back-and-forth, dwell: 2}");
  std::ofstream(dir / "s.yaml") << text;
  const auto rows = read_csv(run_once((dir / "s.yaml").string(), dir) / "equipment.csv");
  ASSERT_GT(rows.size(), 8u);
  int standing = 0;
  for (const auto& r : rows) {
    const double t = number(r.at("t")), phase = std::fmod(t - 5.0, 44.0);
    const bool leaving_a = t <= 5.0 || std::abs(phase) < 1e-6 || std::abs(phase - 44.0) < 1e-6;
    const double x = leaving_a ? 10.0 : phase <= 22.0 ? 90.0 : 10.0;
    EXPECT_NEAR(number(r.at("x")), x, 1e-6) << t;
    const bool heading_x = leaving_a || std::abs(phase - 20.0) < 1e-6;
    EXPECT_EQ(number(r.at("heading")), heading_x ? 0.0 : 180.0) << t << " phase " << phase;
    standing += std::abs(phase - 20.0) < 1e-6 || std::abs(phase - 42.0) < 1e-6 ? 1 : 0;
  }
  EXPECT_GT(standing, 2);  // arrivals before a dwell are listed: the kept heading is checked
}

TEST(MotionFiles, EquipmentListsEveryFleetUnitKnot) {
  const auto dir = scratch_dir("fleet-knots");
  const auto out = run_once(source_path("scenarios/earthmoving.yaml"), dir);
  std::map<std::string, int> per_body;
  double last_t = -1.0;
  std::string last_body;
  for (const auto& r : read_csv(out / "equipment.csv")) {
    ++per_body[r.at("body")];
    const double t = number(r.at("t"));
    if (r.at("body") == last_body) {
      EXPECT_LE(last_t, t) << r.at("body");
    }
    last_body = r.at("body");
    last_t = t;
  }
  for (const char* id : {"trucks#1", "trucks#2", "trucks#3", "trucks#4"}) {
    // 40 cycles over 4 trucks, two travel legs of three points each: dozens of knots per truck.
    EXPECT_GT(per_body[id], 40) << id;
  }
}

}  // namespace
}  // namespace sitesim::test
