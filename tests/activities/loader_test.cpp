// Scenario loading: values land in the right fields, defaults apply, and each
// validation rule produces its diagnostic.
#include "sitesim/activities/loader.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace sitesim::activities {
namespace {

const char* kSite = R"(sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
  obstacles:
    - {id: hut, rect: {min: [40, 40], max: [60, 60]}}
    - {id: shed, polygon: [[70, 10], [80, 10], [75, 20]], initially: absent}
)";

LoadResult load(const std::string& extra) {
  return load_scenario_text(std::string(kSite) + extra, "t.yaml");
}

std::vector<std::string> errors(const LoadResult& r) {
  std::vector<std::string> out;
  for (const auto& d : r.diagnostics)
    if (d.severity == Diagnostic::Severity::error) out.push_back(d.to_string());
  return out;
}

TEST(Loader, ReadsSiteWithRectShorthandAndInitialPresence) {
  const LoadResult r = load("");
  ASSERT_TRUE(r.scenario) << ::testing::PrintToString(errors(r));
  const Scenario& s = *r.scenario;
  ASSERT_EQ(s.site.obstacles.size(), 2u);
  EXPECT_EQ(s.site.obstacles[0].polygon.size(), 4u);
  EXPECT_EQ(s.site.obstacles[0].polygon[2], Vec2(60, 60));
  EXPECT_TRUE(s.site.obstacles[0].initially_present);
  EXPECT_FALSE(s.site.obstacles[1].initially_present);
  EXPECT_EQ(s.site.point("C")->xy, Vec2(50, 10));
  EXPECT_EQ(s.name, "t");  // defaults to the file's stem
}

TEST(Loader, AppliesDocumentedDefaults) {
  const LoadResult r = load("");
  ASSERT_TRUE(r.scenario);
  EXPECT_DOUBLE_EQ(r.scenario->planning.sample_spacing, 2.0);
  EXPECT_DOUBLE_EQ(r.scenario->planning.margin, 0.5);
  EXPECT_EQ(r.scenario->planning.alternatives, 5);
  EXPECT_EQ(r.scenario->planning.velocity, planning::PlanMode::exact);
  EXPECT_EQ(r.scenario->run.seed, 42u);
  EXPECT_EQ(r.scenario->run.replications, 1);
  EXPECT_DOUBLE_EQ(r.scenario->run.horizon, 30 * 86400.0);
}

TEST(Loader, ParsesDurationStringsEverywhere) {
  const LoadResult r = load(R"(equipment:
  - {id: t, radius: 2, speed: 1.8, route: [A, C], start: 90s, until: 2h, dwell: 1.5min}
run: {horizon: 3d}
)");
  ASSERT_TRUE(r.scenario) << ::testing::PrintToString(errors(r));
  const Equipment& e = r.scenario->equipment.at(0);
  EXPECT_DOUBLE_EQ(e.start, 90.0);
  EXPECT_DOUBLE_EQ(*e.until, 7200.0);
  EXPECT_DOUBLE_EQ(e.dwell, 90.0);
  EXPECT_DOUBLE_EQ(r.scenario->run.horizon, 3 * 86400.0);
}

TEST(Loader, ParsesEveryDistributionKind) {
  const LoadResult r = load(R"(activities:
  - {id: a, duration: 15min}
  - {id: b, duration: {exponential: {mean: 2min}}}
  - {id: c, duration: {uniform: {min: 10, max: 20}}}
  - {id: d, duration: {triangular: {min: 3d, mode: 5d, max: 8d}}}
  - {id: e, duration: {normal: {mean: 1h, sd: 10min}}}
  - {id: f, duration: {lognormal: {mean: 100, sd: 30}}}
  - {id: g, duration: {pert: {min: 1, mode: 2, max: 6}}}
)");
  ASSERT_TRUE(r.scenario) << ::testing::PrintToString(errors(r));
  const auto& acts = r.scenario->activities;
  using K = Distribution::Kind;
  const K kinds[] = {K::fixed,  K::exponential, K::uniform, K::triangular,
                     K::normal, K::lognormal,   K::pert};
  const double means[] = {900, 120, 15, 16.0 / 3.0 * 86400.0, 3600, 100, 2.5};
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(acts[i].duration->kind, kinds[i]) << i;
    EXPECT_DOUBLE_EQ(acts[i].duration->mean(), means[i]) << i;
  }
  EXPECT_DOUBLE_EQ(acts[3].duration->a, 3 * 86400.0);
}

TEST(Loader, ReadsFleetsCyclesAndWorkDrivenActivities) {
  const LoadResult r = load(R"(resources: {loader: {capacity: 2}}
fleets:
  - id: trucks
    count: 4
    radius: 2
    speed: 8
    start_at: A
    cycle:
      - {use: loader, duration: {exponential: {mean: 2min}}}
      - {travel: [A, C]}
      - {delay: 60}
      - {travel: [C, [30, 10], A]}
activities:
  - {id: prep, duration: 1h}
  - {id: dig, after: [{id: prep, lag: 30min}], work: {fleet: trucks, cycles: 200},
     layout: {add: [shed]}, on_finish: {remove: [shed]}}
)");
  ASSERT_TRUE(r.scenario) << ::testing::PrintToString(errors(r));
  const Fleet& f = r.scenario->fleets.at(0);
  EXPECT_EQ(f.count, 4);
  ASSERT_EQ(f.cycle.size(), 4u);
  EXPECT_EQ(f.cycle[0].kind, CycleStep::Kind::use);
  EXPECT_EQ(f.cycle[0].resource, "loader");
  EXPECT_EQ(f.cycle[3].route_names, (std::vector<std::string>{"C", "", "A"}));
  const Activity& dig = r.scenario->activities.at(1);
  EXPECT_EQ(dig.after.at(0).id, "prep");
  EXPECT_DOUBLE_EQ(dig.after.at(0).lag, 1800.0);
  EXPECT_EQ(dig.work->cycles, 200);
  EXPECT_EQ(dig.layout.add, std::vector<std::string>{"shed"});
  EXPECT_EQ(dig.on_finish.remove, std::vector<std::string>{"shed"});
  EXPECT_EQ(r.scenario->resource("loader")->capacity, 2);
}

TEST(Loader, ReadsOneOffRecurringAndGivenPathTrips) {
  const LoadResult r = load(R"(workers:
  - id: w
    radius: 0.5
    speed: 2
    trips:
      - {from: A, to: B, depart: 10}
      - {from: B, to: [10, 90], every: 10min, start: 5min, until: 2h}
      - {path: [[10, 10], [30, 10], [30, 30]]}
)");
  ASSERT_TRUE(r.scenario) << ::testing::PrintToString(errors(r));
  const auto& trips = r.scenario->workers.at(0).trips;
  EXPECT_EQ(trips[0].from_name, "A");
  EXPECT_DOUBLE_EQ(trips[0].depart, 10);
  EXPECT_DOUBLE_EQ(*trips[1].every, 600);
  EXPECT_DOUBLE_EQ(trips[1].start, 300);
  EXPECT_EQ(*trips[1].to, Vec2(10, 90));
  EXPECT_EQ(trips[2].path.size(), 3u);
}

TEST(Loader, ReportsAllErrorsOfAFileTogetherInFileOrder) {
  const LoadResult r = load(R"(equipment:
  - {id: t, radius: -1, speed: 0, route: [A, Z]}
activities:
  - {id: a, duration: -1}
planning: {velocity: fast, margin: -1}
)");
  EXPECT_FALSE(r.scenario);
  const auto e = errors(r);
  ASSERT_EQ(e.size(), 6u) << ::testing::PrintToString(e);
  for (std::size_t i = 1; i < r.diagnostics.size(); ++i) {
    EXPECT_LE(r.diagnostics[i - 1].line, r.diagnostics[i].line);
  }
}

TEST(Loader, WarnsAboutOverlappingObstaclesButAcceptsThem) {
  const LoadResult r = load("    - {id: annex, rect: {min: [55, 55], max: [65, 65]}}\n");
  ASSERT_TRUE(r.scenario);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].severity, Diagnostic::Severity::warning);
  EXPECT_EQ(r.diagnostics[0].to_string(),
            "t.yaml:8:7: warning: site.obstacles: obstacles 'hut' and 'annex' overlap; they are "
            "merged for planning");
}

TEST(Loader, TouchingObstaclesDoNotOverlap) {
  EXPECT_TRUE(
      load("    - {id: annex, rect: {min: [60, 40], max: [70, 60]}}\n").diagnostics.empty());
}

TEST(Loader, RouteAlongAnObstacleWallIsFreeButThroughItIsNot) {
  EXPECT_TRUE(
      load("equipment:\n  - {id: t, radius: 1, speed: 1, route: [[40, 40], [60, 40]]}\n").scenario);
  EXPECT_FALSE(
      load("equipment:\n  - {id: t, radius: 1, speed: 1, route: [[40, 41], [60, 41]]}\n").scenario);
}

TEST(Loader, AbsentObstacleDoesNotBlockInitialRoutesButLayoutAddBlocksActivityTrips) {
  // shed is absent at first: a trip into it is fine on its own, but not in
  // an activity that adds the shed.
  EXPECT_TRUE(
      load("workers:\n  - {id: w, radius: 0.5, speed: 1, trips: [{from: [75, 12], to: B}]}\n")
          .scenario);
  const LoadResult r = load(R"(workers:
  - {id: w, radius: 0.5, speed: 1}
activities:
  - {id: a, duration: 1h, layout: {add: [shed]}, trips: [{worker: w, from: [75, 12], to: B, every: 1h}]}
)");
  ASSERT_FALSE(r.scenario);
  EXPECT_EQ(errors(r).at(0),
            "t.yaml:11:76: error: activities[0].trips[0].from: point lies inside obstacle 'shed'");
}

TEST(Loader, MissingFileIsADiagnostic) {
  const LoadResult r = load_scenario_file("/nonexistent/dir/x.yaml");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].to_string(), "/nonexistent/dir/x.yaml: error: no such file");
}

TEST(Loader, ThrowingVariantCarriesEveryDiagnostic) {
  try {
    load_scenario_or_throw(std::string(SITESIM_SOURCE_DIR) +
                           "/tests/invalid/precedence-cycle.yaml");
    FAIL() << "expected ScenarioError";
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_NE(std::string(e.what()).find("a -> b -> c -> a"), std::string::npos);
  }
}

TEST(Loader, EveryShippedScenarioValidatesClean) {
  namespace fs = std::filesystem;
  int count = 0;
  for (const auto& entry :
       fs::recursive_directory_iterator(fs::path(SITESIM_SOURCE_DIR) / "scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    const LoadResult r = load_scenario_file(entry.path().string());
    EXPECT_TRUE(r.scenario) << entry.path() << ": " << ::testing::PrintToString(errors(r));
    for (const auto& d : r.diagnostics)
      ADD_FAILURE() << "shipped scenario has a diagnostic: " << d.to_string();
  }
  EXPECT_GE(count, 1);
}

}  // namespace
}  // namespace sitesim::activities

namespace sitesim::activities {
namespace {

const char* kFleetScenario = R"(sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], C: [50, 10]}
resources: {loader: {capacity: 1}}
fleets:
  - {id: trucks, count: 2, radius: 2, speed: 5, start_at: A, cycle: [{use: loader, duration: 60}, {travel: [A, C]}]}
activities:
  - {id: dig, work: {fleet: trucks, cycles: 10}}
)";

TEST(LoaderOverrides, SetsScalarsByIdAndByIndex) {
  const LoadResult r = load_scenario_text(kFleetScenario, "o.yaml",
                                          {{"fleets.trucks.count", "7"},
                                           {"activities.0.work.cycles", "25"},
                                           {"resources.loader.capacity", "3"}});
  ASSERT_TRUE(r.scenario);
  EXPECT_EQ(r.scenario->fleets[0].count, 7);
  EXPECT_EQ(r.scenario->activities[0].work->cycles, 25);
  EXPECT_EQ(r.scenario->resources[0].capacity, 3);
}

TEST(LoaderOverrides, MissingKeyNamesTheOverride) {
  const LoadResult r = load_scenario_text(kFleetScenario, "o.yaml", {{"fleets.truck.count", "7"}});
  ASSERT_FALSE(r.scenario);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(
      r.diagnostics[0].to_string(),
      "o.yaml: error: --set fleets.truck.count: unknown key 'fleets.truck.count' (did you mean "
      "'fleets.trucks.count'?)");
}

TEST(LoaderOverrides, WrongTypeIsReportedAgainstTheOverrideWithoutCascading) {
  const LoadResult r =
      load_scenario_text(kFleetScenario, "o.yaml", {{"fleets.trucks.count", "many"}});
  ASSERT_FALSE(r.scenario);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].to_string(),
            "o.yaml: error: fleets[0].count: expected a number, found 'many' (from --set "
            "fleets.trucks.count)");
}

TEST(LoaderOverrides, NonScalarTargetIsAnError) {
  const LoadResult r = load_scenario_text(kFleetScenario, "o.yaml", {{"fleets.trucks.cycle", "3"}});
  ASSERT_FALSE(r.scenario);
  EXPECT_NE(r.diagnostics.at(0).message.find("is not a single value (found a list)"),
            std::string::npos);
}

}  // namespace
}  // namespace sitesim::activities

namespace sitesim::activities {
namespace {

TEST(Loader, DuplicateIdsOfEquipmentFleetsAndWorkersAreErrors) {
  const LoadResult r = load_scenario_text(R"(sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], C: [50, 10]}
equipment:
  - {id: t, radius: 1, speed: 1, route: [A, C]}
  - {id: t, radius: 1, speed: 1, route: [A, C]}
fleets:
  - {id: f, count: 1, radius: 1, speed: 1, start_at: A, cycle: [{delay: 5}]}
  - {id: f, count: 1, radius: 1, speed: 1, start_at: A, cycle: [{delay: 5}]}
workers:
  - {id: w, radius: 0.5, speed: 1}
  - {id: w, radius: 0, speed: 1}
)",
                                          "d.yaml");
  ASSERT_FALSE(r.scenario);
  std::vector<std::string> got;
  for (const auto& d : r.diagnostics) got.push_back(d.to_string());
  EXPECT_EQ(got, (std::vector<std::string>{
                     "d.yaml:7:10: error: equipment[1].id: duplicate equipment id 't'",
                     "d.yaml:10:10: error: fleets[1].id: duplicate fleet id 'f'",
                     "d.yaml:13:10: error: workers[1].id: duplicate worker id 'w'",
                     "d.yaml:13:21: error: workers[1].radius: must be positive (got 0)",
                 }));
}

}  // namespace
}  // namespace sitesim::activities
