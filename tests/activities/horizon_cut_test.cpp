// Figures of a run cut by run.horizon, against hand-computed closed forms:
// what ran up to the horizon is counted, what did not happen is absent
// (NaN per replication, Stat::n == 0 over the run), never 0 or the horizon.
#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <fstream>

namespace sitesim::activities {
namespace {

Scenario load_text(const std::string& text) {
  LoadResult r = load_scenario_text(text, "cut.yaml");
  EXPECT_TRUE(r.scenario) << (r.diagnostics.empty() ? "" : r.diagnostics[0].to_string());
  return r.scenario ? *r.scenario : Scenario{};
}

// The scenario and its hand derivation: scenarios/suites/regression/horizon_cut_haul.yaml
// (cut at 1110 s: 49 cycles, fleet busy 1706 s of 2 x 1010 s, loader busy 1010 of 1110 s).
const std::string kCutHaul = [] {
  std::ifstream in(std::string(SITESIM_SOURCE_DIR) +
                   "/scenarios/suites/regression/horizon_cut_haul.yaml");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}();

constexpr double kH = 1110.0, kWorked = kH - 100.0;

TEST(HorizonCut, ReplicationRecordSaysWhatRanAndWhatDidNot) {
  const RunResult r = run_scenario(load_text(kCutHaul), {});
  const ReplicationResult& rep = r.replications.at(0);
  EXPECT_FALSE(rep.finished);
  EXPECT_FALSE(r.finished);
  EXPECT_DOUBLE_EQ(rep.makespan, kH);  // the end of the time that ran, not a finish
  ASSERT_EQ(rep.activities.size(), 3u);
  EXPECT_TRUE(rep.activities[0].finished);
  EXPECT_DOUBLE_EQ(rep.activities[0].finish, 100.0);
  EXPECT_TRUE(rep.activities[1].started);
  EXPECT_FALSE(rep.activities[1].finished);
  EXPECT_FALSE(rep.activities[2].started);
  // Cycles ending by 1010 s of haul: A at 40j+34 (j = 0..24), B at 40j+54 (j = 0..23).
  EXPECT_EQ(rep.activities[1].cycles, 49);
  EXPECT_EQ(rep.fleets.at(0).cycles, 49);
}

TEST(HorizonCut, FleetUtilisationCoversTheTimeThatRan) {
  const RunResult r = run_scenario(load_text(kCutHaul), {});
  // Busy (loading or driving, not queueing) up to the horizon: A 25 * 34 + 10
  // (its 26th load half done), B 24 * 34 + 30 (its 25th return 30 of 34 s in).
  const double busy = 25 * 34 + 10 + 24 * 34 + 30;
  EXPECT_NEAR(r.replications.at(0).fleets.at(0).utilization, busy / (2 * kWorked), 1e-12);
  EXPECT_NEAR(r.metrics.at("fleets.trucks.utilization").mean, busy / (2 * kWorked), 1e-12);
  EXPECT_DOUBLE_EQ(r.metrics.at("fleets.trucks.cycles").mean, 49.0);
}

TEST(HorizonCut, ResourceFiguresAreTimeAveragesUpToTheHorizon) {
  const RunResult r = run_scenario(load_text(kCutHaul), {});
  const ResourceRecord& loader = r.replications.at(0).resources.at(0);
  // Busy without a break from 100 s to the horizon.
  EXPECT_NEAR(loader.utilization, kWorked / kH, 1e-12);
  // Waiting: A 6 s before each of its loads 2..26 (25), B 20 s then 6 s before
  // each of its loads 2..25 (24): 314 s of queue over 1110 s, over 51 grants.
  EXPECT_NEAR(loader.mean_queue, 314.0 / kH, 1e-12);
  EXPECT_NEAR(loader.mean_wait, 314.0 / 51.0, 1e-12);
  EXPECT_NEAR(r.metrics.at("resources.loader.utilization").mean, kWorked / kH, 1e-12);
}

TEST(HorizonCut, FiguresThatDidNotHappenAreAbsentNotZero) {
  const RunResult r = run_scenario(load_text(kCutHaul), {});
  EXPECT_EQ(r.metrics.at("makespan").n, 0u);
  EXPECT_EQ(r.metrics.at("activities.haul.finish").n, 0u);
  EXPECT_EQ(r.metrics.at("activities.cleanup.start").n, 0u);
  EXPECT_EQ(r.metrics.at("activities.cleanup.finish").n, 0u);
  EXPECT_EQ(r.metrics.at("activities.haul.start").n, 1u);
  EXPECT_DOUBLE_EQ(r.metrics.at("activities.haul.start").mean, 100.0);
  EXPECT_DOUBLE_EQ(r.metrics.at("activities.prep.finish").mean, 100.0);
  EXPECT_DOUBLE_EQ(r.metrics.at("finished_fraction").mean, 0.0);
}

// Cut at 50 s, during prep: the fleet never works and nobody asks for the
// loader. Counts are 0 and the loader idle (utilisation 0 is true), but a
// utilisation of no working time and a mean of no waits do not exist.
TEST(HorizonCut, FleetThatNeverWorkedAndResourceNeverRequestedHaveNoRatios) {
  std::string text = kCutHaul;
  text.replace(text.find("horizon: 1110"), 13, "horizon: 50");
  const RunResult r = run_scenario(load_text(text), {});
  EXPECT_EQ(r.metrics.at("activities.prep.start").n, 1u);
  EXPECT_EQ(r.metrics.at("activities.prep.finish").n, 0u);
  EXPECT_EQ(r.metrics.at("activities.haul.start").n, 0u);
  EXPECT_DOUBLE_EQ(r.metrics.at("fleets.trucks.cycles").mean, 0.0);
  EXPECT_DOUBLE_EQ(r.metrics.at("fleets.trucks.count").mean, 2.0);
  EXPECT_EQ(r.metrics.at("fleets.trucks.utilization").n, 0u);
  EXPECT_DOUBLE_EQ(r.metrics.at("resources.loader.utilization").mean, 0.0);
  EXPECT_DOUBLE_EQ(r.metrics.at("resources.loader.mean_queue").mean, 0.0);
  EXPECT_EQ(r.metrics.at("resources.loader.mean_wait").n, 0u);
}

TEST(HorizonCut, FinishedRunKeepsItsFiguresAndFullFraction) {
  std::string text = kCutHaul;
  text.replace(text.find("cycles: 1000"), 12, "cycles: 4");
  const RunResult r = run_scenario(load_text(text), {});
  // 4 cycles: A ends at 34 and 74, B at 54 and 94 after the haul's start (100 s);
  // cleanup 10 s after: makespan 204 s.
  EXPECT_TRUE(r.finished);
  EXPECT_DOUBLE_EQ(r.metrics.at("makespan").mean, 204.0);
  EXPECT_EQ(r.metrics.at("makespan").n, 1u);
  EXPECT_DOUBLE_EQ(r.metrics.at("finished_fraction").mean, 1.0);
  EXPECT_DOUBLE_EQ(r.metrics.at("activities.cleanup.start").mean, 194.0);
}

// A duration uniform on [0, 200] s under a 100 s horizon: a replication
// finishes exactly when its draw is below 100 (probability 1/2). The mean is
// over the finished replications only, beside their share.
TEST(HorizonCut, ReplicationsMixCutAndFinishedAndMeansAreOverFinishedOnes) {
  const RunResult r = run_scenario(load_text(R"(sitesim: 1
site: {boundary: [[0, 0], [10, 0], [10, 10], [0, 10]]}
activities:
  - {id: a, duration: {uniform: {min: 0, max: 200}}}
run: {seed: 9, replications: 40, horizon: 100}
)"),
                                   {});
  int finished = 0;
  double sum = 0.0, sq = 0.0;
  for (const auto& rep : r.replications) {
    EXPECT_EQ(rep.finished, rep.activities.at(0).finished);
    if (!rep.finished) continue;
    EXPECT_LT(rep.makespan, 100.0);
    ++finished;
    sum += rep.makespan;
    sq += rep.makespan * rep.makespan;
  }
  // Binomial(40, 1/2): both kinds occur (P(all one kind) ~ 2e-12).
  ASSERT_GT(finished, 1);
  ASSERT_LT(finished, 40);
  const double mean = sum / finished,
               sd = std::sqrt((sq - finished * mean * mean) / (finished - 1));
  const Stat& m = r.metrics.at("makespan");
  EXPECT_EQ(m.n, static_cast<std::size_t>(finished));
  EXPECT_NEAR(m.mean, mean, 1e-9);
  EXPECT_NEAR(m.sd, sd, 1e-9);
  EXPECT_LT(m.lo, m.mean);
  EXPECT_GT(m.hi, m.mean);
  EXPECT_NEAR(r.metrics.at("activities.a.finish").mean, mean, 1e-9);
  EXPECT_DOUBLE_EQ(r.metrics.at("finished_fraction").mean, finished / 40.0);
  EXPECT_EQ(r.metrics.at("activities.a.start").n, 40u);
  // Finished draws are uniform on [0, 100]: mean 50 within 4 standard errors.
  EXPECT_NEAR(mean, 50.0, 4 * 100.0 / std::sqrt(12.0 * finished));
}

}  // namespace
}  // namespace sitesim::activities
