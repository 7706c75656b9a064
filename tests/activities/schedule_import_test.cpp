// schedule.import: MSPDI and P6 XML written by hand (tests/schedule/) and
// random projects written here in both formats; the simulated start and
// finish of every activity are checked against the early dates of the
// precedence network, worked out by hand for the fixtures and by an
// independent forward pass over a topological order for the random ones.
#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

namespace sitesim::activities {
namespace {

namespace fs = std::filesystem;

const std::string kSite = R"(units: {length: m}
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
run: {horizon: 100d}
)";

fs::path fixtures() { return fs::path(SITESIM_SOURCE_DIR) / "tests" / "schedule"; }

LoadResult load_in(const fs::path& dir, const std::string& schedule) {
  return load_scenario_text("sitesim: 1\n" + kSite + schedule, (dir / "scenario.yaml").string(),
                            {});
}

std::string messages(const LoadResult& r) {
  std::string s;
  for (const auto& d : r.diagnostics) s += d.to_string() + "\n";
  return s;
}

// id -> (start, finish) of the one replication.
std::map<std::string, std::pair<double, double>> simulate(const Scenario& sc) {
  const RunResult run = run_scenario(sc);
  std::map<std::string, std::pair<double, double>> out;
  for (const auto& a : run.replications.at(0).activities) {
    EXPECT_TRUE(a.finished) << a.id;
    out[a.id] = {a.start, a.finish};
  }
  return out;
}

using Dates = std::map<std::string, std::pair<double, double>>;

TEST(ScheduleImport, MspdiOnTheWorkingClock) {
  const LoadResult r = load_in(fixtures(), "schedule: {import: plan.mspdi.xml, format: mspdi}\n");
  ASSERT_TRUE(r.scenario) << messages(r);
  const Scenario& sc = *r.scenario;
  // UID 0 (the project) and UID 1 (a summary task) are not activities.
  std::vector<std::string> ids;
  for (const auto& a : sc.activities) ids.push_back(a.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"2", "3", "4", "5", "6"}));
  // The link from summary task 1 stands for links from both tasks below it.
  ASSERT_EQ(sc.activities[2].after.size(), 2u);
  EXPECT_EQ(sc.activities[2].after[0].id, "2");
  EXPECT_EQ(sc.activities[2].after[0].lag, 1800.0);  // LinkLag 300 tenths of a minute
  EXPECT_EQ(sc.activities[2].after[1].id, "3");
  ASSERT_EQ(sc.inputs.size(), 1u);  // hashed into scenario_hash with the YAML bytes
  EXPECT_EQ(fs::path(sc.inputs[0]).filename(), "plan.mspdi.xml");
  // By hand: Survey 0-4 h, Clearing 0-1.5 h, Excavation 30 min after both
  // (4.5 h) for 8 h, Foundations 16 h after it, Handover (a milestone) 1 h later.
  const Dates want{{"2", {0, 14400}},
                   {"3", {0, 5400}},
                   {"4", {16200, 45000}},
                   {"5", {45000, 102600}},
                   {"6", {106200, 106200}}};
  EXPECT_EQ(simulate(sc), want);
}

TEST(ScheduleImport, MspdiOnCalendarDays) {
  // MinutesPerDay 480: a working day of 8 h takes 24 h, durations and lags x 3.
  const LoadResult r =
      load_in(fixtures(), "schedule: {import: plan.mspdi.xml, format: mspdi, clock: days}\n");
  ASSERT_TRUE(r.scenario) << messages(r);
  const Dates want{{"2", {0, 43200}},
                   {"3", {0, 16200}},
                   {"4", {48600, 135000}},
                   {"5", {135000, 307800}},
                   {"6", {318600, 318600}}};
  EXPECT_EQ(simulate(*r.scenario), want);
}

TEST(ScheduleImport, P6OnTheWorkingClock) {
  const LoadResult r = load_in(fixtures(), "schedule: {import: plan.p6.xml, format: p6}\n");
  ASSERT_TRUE(r.scenario) << messages(r);
  const Dates want{{"A1000", {0, 14400}},
                   {"A1010", {0, 5400}},
                   {"A1020", {16200, 45000}},
                   {"A1030", {45000, 102600}},
                   {"A1040", {106200, 106200}}};
  EXPECT_EQ(simulate(*r.scenario), want);
}

TEST(ScheduleImport, P6OnEachActivitysCalendar) {
  // A1030 is on the 10-hour calendar: 16 h take 38.4 h; the 1 h lag after it
  // is counted on its (the predecessor's) calendar: 2.4 h. The others are on
  // the project's default 8-hour calendar.
  const LoadResult r =
      load_in(fixtures(), "schedule: {import: plan.p6.xml, format: p6, clock: days}\n");
  ASSERT_TRUE(r.scenario) << messages(r);
  const Dates want{{"A1000", {0, 43200}},
                   {"A1010", {0, 16200}},
                   {"A1020", {48600, 135000}},
                   {"A1030", {135000, 273240}},
                   {"A1040", {281880, 281880}}};
  EXPECT_EQ(simulate(*r.scenario), want);
}

// A random project: durations and lags in whole minutes, links only from
// earlier to later tasks (a DAG), shuffled in the file.
struct Project {
  std::vector<int> minutes;                             // duration of task i
  std::vector<std::vector<std::pair<int, int>>> after;  // (predecessor, lag minutes)
  std::vector<int> order;                               // file order of the tasks
};

Project random_project(std::mt19937_64& rng) {
  Project p;
  const int n = std::uniform_int_distribution<int>(1, 25)(rng);
  p.minutes.resize(n);
  p.after.resize(n);
  for (int i = 0; i < n; ++i) {
    p.minutes[i] = std::uniform_int_distribution<int>(0, 600)(rng);
    for (int j = 0; j < i; ++j)
      if (std::bernoulli_distribution(0.2)(rng))
        p.after[i].push_back({j, std::bernoulli_distribution(0.5)(rng)
                                     ? 0
                                     : std::uniform_int_distribution<int>(1, 120)(rng)});
  }
  p.order.resize(n);
  for (int i = 0; i < n; ++i) p.order[i] = i;
  std::shuffle(p.order.begin(), p.order.end(), rng);
  return p;
}

// Early start of each task: the latest predecessor finish plus lag, by a
// forward pass in index order (every predecessor has a smaller index).
std::vector<double> early_start(const Project& p) {
  std::vector<double> es(p.minutes.size(), 0.0);
  for (std::size_t i = 0; i < es.size(); ++i)
    for (auto [j, lag] : p.after[i]) es[i] = std::max(es[i], es[j] + 60.0 * (p.minutes[j] + lag));
  return es;
}

std::string mspdi(const Project& p) {
  std::string s =
      "<?xml version=\"1.0\"?>\n<Project "
      "xmlns=\"http://schemas.microsoft.com/project\">\n<Tasks>\n";
  for (int i : p.order) {
    s += "<Task><UID>" + std::to_string(i + 10) + "</UID><Duration>PT" +
         std::to_string(p.minutes[i] / 60) + "H" + std::to_string(p.minutes[i] % 60) +
         "M0S</Duration>\n";
    for (auto [j, lag] : p.after[i])
      s += "  <PredecessorLink><PredecessorUID>" + std::to_string(j + 10) +
           "</PredecessorUID><Type>1</Type><LinkLag>" + std::to_string(lag * 10) +
           "</LinkLag><LagFormat>3</LagFormat></PredecessorLink>\n";
    s += "</Task>\n";
  }
  return s + "</Tasks>\n</Project>\n";
}

std::string p6(const Project& p) {
  std::string s = "<?xml version=\"1.0\"?>\n<APIBusinessObjects><Project><ObjectId>1</ObjectId>\n";
  for (int i : p.order) {
    char hours[32];
    std::snprintf(hours, sizeof hours, "%.17g", p.minutes[i] / 60.0);
    s += "<Activity><ObjectId>" + std::to_string(500 + i) + "</ObjectId><Id>T" + std::to_string(i) +
         "</Id><PlannedDuration>" + hours + "</PlannedDuration></Activity>\n";
  }
  int rel = 0;
  for (int i : p.order)
    for (auto [j, lag] : p.after[i]) {
      char h[32];
      std::snprintf(h, sizeof h, "%.17g", lag / 60.0);
      s += "<Relationship><ObjectId>" + std::to_string(++rel) +
           "</ObjectId><PredecessorActivityObjectId>" + std::to_string(500 + j) +
           "</PredecessorActivityObjectId><SuccessorActivityObjectId>" + std::to_string(500 + i) +
           "</SuccessorActivityObjectId><Type>Finish to Start</Type><Lag>" + h +
           "</Lag></Relationship>\n";
    }
  return s + "</Project></APIBusinessObjects>\n";
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(SITESIM_BINARY_DIR) / "test-scratch" / "schedule_import" / name;
  fs::create_directories(dir);
  return dir;
}

TEST(ScheduleImport, RandomProjectsMatchTheForwardPassInBothFormats) {
  std::mt19937_64 rng(20261222);
  const fs::path dir = scratch("random");
  for (int round = 0; round < 40; ++round) {
    const Project p = random_project(rng);
    const std::vector<double> es = early_start(p);
    for (const std::string format : {"mspdi", "p6"}) {
      const std::string file = "plan-" + std::to_string(round) + "." + format + ".xml";
      std::ofstream(dir / file) << (format == "mspdi" ? mspdi(p) : p6(p));
      const LoadResult r =
          load_in(dir, "schedule: {import: " + file + ", format: " + format + "}\n");
      ASSERT_TRUE(r.scenario) << file << "\n" << messages(r);
      ASSERT_EQ(r.scenario->activities.size(), p.minutes.size());
      const Dates got = simulate(*r.scenario);
      for (std::size_t i = 0; i < es.size(); ++i) {
        const std::string id = format == "mspdi" ? std::to_string(i + 10) : "T" + std::to_string(i);
        ASSERT_TRUE(got.count(id)) << file << " " << id;
        // P6 hours such as 0.1166... are not exact: a few ulps.
        EXPECT_NEAR(got.at(id).first, es[i], 1e-6) << file << " " << id;
        EXPECT_NEAR(got.at(id).second, es[i] + 60.0 * p.minutes[i], 1e-6) << file << " " << id;
      }
    }
  }
}

TEST(ScheduleImport, MapAttachesWorkLayoutAndTrips) {
  const LoadResult r = load_scenario_file((fixtures() / "mspdi.yaml").string());
  ASSERT_TRUE(r.scenario) << messages(r);
  const Scenario& sc = *r.scenario;
  const Activity* dig = sc.activity("4");
  ASSERT_TRUE(dig);
  ASSERT_TRUE(dig->work);
  EXPECT_FALSE(dig->duration);  // the fleet's cycles decide it, not the file's 8 h
  EXPECT_EQ(dig->work->cycles, 6);
  EXPECT_EQ(dig->layout.add, std::vector<std::string>{"spoil"});
  EXPECT_EQ(dig->on_finish.remove, std::vector<std::string>{"spoil"});
  ASSERT_EQ(sc.activity("5")->trips.size(), 1u);
  EXPECT_EQ(sc.activity("5")->trips[0].worker, "crew");
  EXPECT_TRUE(sc.activity("2")->trips.empty());
}

TEST(ScheduleImport, TheSameProjectWrittenAsYamlLoadsTheSame) {
  for (const char* pair : {"mspdi", "p6"}) {
    const LoadResult x = load_scenario_file((fixtures() / (std::string(pair) + ".yaml")).string());
    const LoadResult y =
        load_scenario_file((fixtures() / (std::string(pair) + "-as-yaml.yaml")).string());
    ASSERT_TRUE(x.scenario && y.scenario) << messages(x) << messages(y);
    const auto& a = x.scenario->activities;
    const auto& b = y.scenario->activities;
    ASSERT_EQ(a.size(), b.size()) << pair;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].id, b[i].id) << pair;
      ASSERT_EQ(a[i].after.size(), b[i].after.size()) << pair << " " << a[i].id;
      for (std::size_t k = 0; k < a[i].after.size(); ++k) {
        EXPECT_EQ(a[i].after[k].id, b[i].after[k].id);
        EXPECT_EQ(a[i].after[k].lag, b[i].after[k].lag) << pair << " " << a[i].id;
      }
      ASSERT_EQ(a[i].duration.has_value(), b[i].duration.has_value()) << pair << " " << a[i].id;
      if (a[i].duration) {
        EXPECT_EQ(a[i].duration->a, b[i].duration->a) << pair << " " << a[i].id;
      }
    }
  }
}

}  // namespace
}  // namespace sitesim::activities
