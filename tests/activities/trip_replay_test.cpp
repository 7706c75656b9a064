// One planner: replay_trip (what `sitesim plan --trip N` runs) gives, for a
// trip of a run, the very record, conflicts and knots run_scenario gives it,
// for the trips of every shipped scenario.
#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>

namespace sitesim::activities {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> shipped_scenarios() {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(SITESIM_SOURCE_DIR) / "scenarios"))
    if (e.is_regular_file() && e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// Every trip of a replication with up to kAll trips (every shipped scenario:
// building-project, the largest, lists 495); beyond, the first, the last and
// a seeded sample of kSample of the others, since each replayed trip runs its
// replication's schedule again.
constexpr std::size_t kAll = 1000, kSample = 200;

std::vector<std::size_t> trips_to_check(std::size_t n, unsigned seed) {
  std::vector<std::size_t> all(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = i;
  if (n <= kAll) return all;
  std::vector<std::size_t> mid(all.begin() + 1, all.end() - 1), out{0, n - 1};
  std::shuffle(mid.begin(), mid.end(), std::mt19937(seed));
  out.insert(out.end(), mid.begin(), mid.begin() + static_cast<std::ptrdiff_t>(kSample));
  return out;
}

void expect_same(const TripReplay& got, const ReplicationResult& run, std::size_t i,
                 const std::string& where) {
  const TripRecord& want = run.trips[i];
  const TripRecord& t = got.record;
  ASSERT_TRUE(got.found) << where;
  EXPECT_EQ(t.index, want.index) << where;
  EXPECT_EQ(t.source, want.source) << where;
  EXPECT_EQ(t.depart, want.depart) << where;
  EXPECT_EQ(t.status, want.status) << where;
  EXPECT_EQ(t.reason, want.reason) << where;
  EXPECT_EQ(t.arrive, want.arrive) << where;  // exact: the same double, so the same shortest text
  EXPECT_EQ(t.wait, want.wait) << where;
  EXPECT_EQ(t.length, want.length) << where;
  EXPECT_EQ(t.epoch, want.epoch) << where;
  EXPECT_EQ(t.naive_conflicts, want.naive_conflicts) << where;
  EXPECT_EQ(t.residual_conflicts, want.residual_conflicts) << where;
  EXPECT_EQ(t.exposure, want.exposure) << where;
  EXPECT_EQ(t.path, want.path) << where;
  const auto& knots = run.trajectories.at(i).knots;
  ASSERT_EQ(got.trajectory.knots.size(), knots.size()) << where;
  for (std::size_t k = 0; k < knots.size(); ++k) {
    EXPECT_EQ(got.trajectory.knots[k].t, knots[k].t) << where << " knot " << k;
    EXPECT_EQ(got.trajectory.knots[k].p, knots[k].p) << where << " knot " << k;
  }
  std::size_t conflicts = 0;
  for (const auto& c : run.conflicts) conflicts += c.trip == want.index ? 1 : 0;
  EXPECT_EQ(got.conflicts.size(), conflicts) << where;
}

// The executed knots start at (depart, start point), end at (arrive, goal)
// and trace the chosen path: their polyline is as long as the path.
void expect_knots_trace_the_record(const planning::Trajectory& tr, const TripRecord& t,
                                   const std::string& where) {
  if (t.status == planning::PlanStatus::unreachable) {
    EXPECT_TRUE(tr.knots.empty()) << where;
    return;
  }
  ASSERT_FALSE(tr.knots.empty()) << where;
  EXPECT_EQ(tr.knots.front().t, t.depart) << where;
  EXPECT_EQ(tr.knots.back().t, t.arrive) << where;
  EXPECT_LT((tr.knots.front().p - t.path.front()).norm(), 1e-9) << where;
  EXPECT_LT((tr.knots.back().p - t.path.back()).norm(), 1e-9) << where;
  double len = 0.0;
  for (std::size_t k = 1; k < tr.knots.size(); ++k)
    len += (tr.knots[k].p - tr.knots[k - 1].p).norm();
  EXPECT_NEAR(len, t.length, 1e-9 * std::max(1.0, t.length)) << where;
}

class PlanEqualsRun : public ::testing::TestWithParam<fs::path> {};

TEST_P(PlanEqualsRun, EveryCheckedTripOfReplicationZero) {
  const Scenario sc = load_scenario_or_throw(GetParam().string());
  RunOptions o;
  o.replications = 1;
  const RunResult run = run_scenario(sc, o);
  const ReplicationResult& rep = run.replications.at(0);
  ASSERT_EQ(rep.trajectories.size(), rep.trips.size());
  for (std::size_t i : trips_to_check(rep.trips.size(), 13)) {
    const TripReplay got = replay_trip(sc, sc.run.seed, 0, static_cast<std::int64_t>(i));
    EXPECT_EQ(got.trips, rep.trips.size());
    const std::string where = GetParam().filename().string() + " trip " + std::to_string(i);
    expect_same(got, rep, i, where);
    expect_knots_trace_the_record(rep.trajectories[i], rep.trips[i], where);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Shipped, PlanEqualsRun, ::testing::ValuesIn(shipped_scenarios()),
    [](const ::testing::TestParamInfo<fs::path>& p) {
      std::string n = fs::relative(p.param, fs::path(SITESIM_SOURCE_DIR) / "scenarios").string();
      n = n.substr(0, n.size() - 5);
      for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return n;
    });

TEST(PlanEqualsRun, OtherReplicationAndSeed) {
  // Replication 2 of a run with seed 7: its own schedule and trips.
  const Scenario sc =
      load_scenario_or_throw(std::string(SITESIM_SOURCE_DIR) + "/scenarios/earthmoving.yaml");
  RunOptions o;
  o.seed = 7;
  o.replications = 3;
  const RunResult run = run_scenario(sc, o);
  const ReplicationResult& rep = run.replications.at(2);
  ASSERT_FALSE(rep.trips.empty());
  for (std::size_t i : trips_to_check(rep.trips.size(), 5)) {
    expect_same(replay_trip(sc, 7, 2, static_cast<std::int64_t>(i)), rep, i,
                "replication 2 trip " + std::to_string(i));
  }
}

TEST(PlanEqualsRun, ATemplateNamesItsFirstDeparture) {
  const Scenario sc =
      load_scenario_or_throw(std::string(SITESIM_SOURCE_DIR) + "/scenarios/earthmoving.yaml");
  RunOptions o;
  o.replications = 1;
  const ReplicationResult rep = run_scenario(sc, o).replications.at(0);
  ASSERT_FALSE(rep.trips.empty());
  const std::string source = rep.trips.back().source;
  std::size_t first = 0;
  while (rep.trips[first].source != source) ++first;
  expect_same(replay_trip(sc, sc.run.seed, 0, -1, source), rep, first, source);
}

TEST(PlanEqualsRun, ATripOutsideTheReplicationIsNotFound) {
  const Scenario sc =
      load_scenario_or_throw(std::string(SITESIM_SOURCE_DIR) + "/scenarios/earthmoving.yaml");
  const TripReplay r = replay_trip(sc, sc.run.seed, 0, 100000);
  EXPECT_FALSE(r.found);
  EXPECT_GT(r.trips, 0u);
  EXPECT_FALSE(replay_trip(sc, sc.run.seed, 0, 0, "workers[9].trips[0]").found);
}

}  // namespace
}  // namespace sitesim::activities
