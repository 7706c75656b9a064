// report.html draws excavators and tower cranes (docs/report.md, "Machines"):
// the payload's parts and knots give the hand-computed poses of the shipped
// machine scenarios and the planner's own pose at random times; same bytes
// whatever the jobs; pages without machines carry no machine keys.
#include "cli_helpers.h"
#include "report_html.h"

#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"
#include "sitesim/planning/machine.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <random>

namespace sitesim::cli {
namespace {

using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;

struct MachineRun {
  activities::Scenario scenario;
  activities::RunResult result;
  json data;
};

json embedded_data(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"sitesim-data\">";
  const auto a = page.find(open);
  EXPECT_NE(a, std::string::npos);
  const auto b = page.find("</script>", a);
  return json::parse(page.substr(a + open.size(), b - a - open.size()));
}

MachineRun run(const std::string& rel) {
  MachineRun r{activities::load_scenario_or_throw(test::source_path(rel)), {}, {}};
  r.result = activities::run_scenario(r.scenario);
  r.data = embedded_data(render_report_html(r.scenario, r.result));
  return r;
}

const MachineRun& excavator() {
  static const MachineRun r =
      run("scenarios/suites/regression/excavator_loading_beside_survey.yaml");
  return r;
}
const MachineRun& crane() {
  static const MachineRun r = run("scenarios/suites/regression/tower_crane_over_walkway.yaml");
  return r;
}

/// The page's rule (report.js machineState): angle (deg), radius linear
/// between knots [t, angle, radius, loaded], loaded from the knot before.
struct State {
  double angle, radius;
  bool loaded;
};
State state_at(const json& m, double t) {
  const auto k = m["knots"].get<std::vector<double>>();
  const std::size_t n = k.size() / 4;
  std::size_t i = 0;
  while (i + 1 < n && k[4 * (i + 1)] <= t) ++i;
  if (i + 1 >= n) return {k[4 * i + 1], k[4 * i + 2], k[4 * i + 3] == 1};
  const double f = std::clamp((t - k[4 * i]) / (k[4 * i + 4] - k[4 * i]), 0.0, 1.0);
  return {k[4 * i + 1] + f * (k[4 * i + 5] - k[4 * i + 1]),
          k[4 * i + 2] + f * (k[4 * i + 6] - k[4 * i + 2]), k[4 * i + 3] == 1};
}
const json& part(const json& m, const std::string& name) {
  for (const json& p : m["parts"])
    if (p["part"] == name) return p;
  ADD_FAILURE() << "no part " << name;
  return m;
}
/// The part's centre in the page's geometry.
planning::Vec2 centre(const json& m, const json& p, const State& s) {
  const double a = s.angle * kPi / 180.0,
               d = p["offset"].get<double>() + (p["on_hook"] == 1 ? s.radius : 0.0);
  return {m["pivot"][0].get<double>() + std::cos(a) * d,
          m["pivot"][1].get<double>() + std::sin(a) * d};
}

// Dig 180 deg -> dump 90 deg at 30 deg/s (3 s), dwell 3 s, back 3 s, dwell
// 6 s: cycles at 0, 15, 30, 45 while the truck is loaded, then at rest at dig.
TEST(ReportMachines, ExcavatorBoomSwingsAtTheHandComputedAngles) {
  const json& d = excavator().data;
  ASSERT_EQ(d["machines"].size(), 1u);
  const json& m = d["machines"][0];
  EXPECT_EQ(m["id"], "excavator");
  EXPECT_EQ(m["kind"], "excavator");
  EXPECT_EQ(m["pivot"], json::array({40, 20}));
  const json& boom = part(m, "boom");
  const json& tail = part(m, "tail");
  EXPECT_EQ(boom["offset"], 4.5);  // reach 9: the core from the base out
  EXPECT_EQ(boom["ha"], 4.5);
  EXPECT_EQ(boom["hb"], 0.6);
  EXPECT_EQ(tail["offset"], -1.5);  // tail_radius 3 behind the base, house_width 3
  EXPECT_EQ(tail["ha"], 1.5);
  EXPECT_EQ(tail["hb"], 1.5);
  EXPECT_EQ(boom["radius"], 0);
  const std::vector<std::pair<double, double>> expect{{0.75, 157.5}, {1.5, 135}, {4.5, 90},
                                                      {7.5, 135},    {12, 180},  {15.75, 157.5},
                                                      {46.5, 135},   {70, 180}};
  for (const auto& [t, deg] : expect) {
    const State s = state_at(m, t);
    EXPECT_NEAR(s.angle, deg, 0.01) << "t " << t;
    EXPECT_TRUE(s.loaded);
  }
  // A quarter swing: the boom's core centre 4.5 m out at 157.5 deg, the tail's 1.5 m behind.
  const State q = state_at(m, 0.75);
  const double a = 157.5 * kPi / 180;
  EXPECT_NEAR(
      (centre(m, boom, q) - planning::Vec2(40 + 4.5 * std::cos(a), 20 + 4.5 * std::sin(a))).norm(),
      0, 0.01);
  EXPECT_NEAR(
      (centre(m, tail, q) - planning::Vec2(40 - 1.5 * std::cos(a), 20 - 1.5 * std::sin(a))).norm(),
      0, 0.01);
  // Each part's body entry names its machine and part (tooltips, conflicts).
  for (const json* p : {&boom, &tail}) {
    const json& b = d["bodies"][(*p)["body"].get<std::size_t>()];
    EXPECT_EQ(b["id"], "excavator");
    EXPECT_EQ(b["machine"], 0);
    EXPECT_EQ(b["part"], (*p)["part"]);
  }
}

// Pick (20, 50) -> place (50, 80) about the mast (50, 50): 90 deg clockwise
// at 6 deg/s after a 30 s hook-on, period 90 s. At t = 37.5 s the load is at
// 135 deg, (28.79, 71.21); the hook is empty while hooking on and unhooking.
TEST(ReportMachines, CraneLoadAndDropZoneAtTheHandComputedTimes) {
  const json& d = crane().data;
  ASSERT_EQ(d["machines"].size(), 1u);
  const json& m = d["machines"][0];
  EXPECT_EQ(m["kind"], "crane");
  EXPECT_EQ(m["jib"], 40);
  const json& load = part(m, "load");
  const json& zone = part(m, "drop_zone");
  EXPECT_EQ(load["ha"], 2);  // 4 m x 2 m skip along the jib
  EXPECT_EQ(load["hb"], 1);
  EXPECT_EQ(load["on_hook"], 1);
  EXPECT_EQ(zone["radius"], 4);
  EXPECT_EQ(zone["ha"], 0);
  const State s = state_at(m, 37.5);
  EXPECT_TRUE(s.loaded);
  EXPECT_NEAR(s.angle, 135, 0.01);
  EXPECT_NEAR(s.radius, 30, 0.01);
  EXPECT_NEAR((centre(m, load, s) - planning::Vec2(28.79, 71.21)).norm(), 0, 0.01);
  EXPECT_NEAR((centre(m, zone, s) - planning::Vec2(28.79, 71.21)).norm(), 0, 0.01);
  for (double t : {10.0, 29.9, 45.1, 60.0, 74.9, 100.0, 119.9})
    EXPECT_FALSE(state_at(m, t).loaded) << "t " << t;
  for (double t : {30.1, 44.9, 120.1, 127.5}) EXPECT_TRUE(state_at(m, t).loaded) << "t " << t;
  EXPECT_NEAR(state_at(m, 127.5).angle, 135, 0.01);
  EXPECT_NEAR(state_at(m, 60).angle, 90, 0.01);     // unhooking at place
  EXPECT_NEAR(state_at(m, 82.5).angle, 135, 0.01);  // the empty hook halfway back
}

// The page's pose of every part equals the planner's (Machine::pose) at 2000
// random times of the replay windows, within the rounding of times to 0.01 s
// (times within 0.01 s of a knot are left out: either side is right there).
TEST(ReportMachines, PayloadGivesThePlannersPoseAtRandomTimes) {
  std::mt19937_64 g(1223);
  for (const MachineRun* r : {&excavator(), &crane()}) {
    const auto& rep = r->result.replications.at(0);
    const json& windows = r->data["windows"];
    ASSERT_FALSE(windows.empty());
    std::size_t checked = 0;
    for (const json& m : r->data["machines"]) {
      const auto k = m["knots"].get<std::vector<double>>();
      for (int j = 0; j < 2000; ++j) {
        const json& w = windows[g() % windows.size()];
        const double t =
            std::uniform_real_distribution<double>(w[0].get<double>(), w[1].get<double>())(g);
        bool near_knot = false;
        for (std::size_t i = 0; i < k.size(); i += 4)
          near_knot = near_knot || std::abs(k[i] - t) < 0.01;
        if (near_knot) continue;
        const State s = state_at(m, t);
        for (const json& p : m["parts"]) {
          const planning::MovingBody& b = rep.bodies.at(p["body"].get<std::size_t>());
          ASSERT_TRUE(b.machine);
          const auto pose = b.machine->pose(b.part, t);
          ASSERT_EQ(pose.has_value(), p["on_hook"] == 0 || s.loaded) << m["id"] << " t " << t;
          if (!pose) continue;
          EXPECT_LT((centre(m, p, s) - pose->centre).norm(), 0.05)
              << m["id"] << " " << p["part"] << " t " << t;
          const double heading = std::atan2(pose->heading.y(), pose->heading.x()) * 180 / kPi;
          EXPECT_LT(std::abs(std::remainder(s.angle - heading, 360.0)), 0.1)
              << m["id"] << " t " << t;
          EXPECT_NEAR(p["ha"].get<double>(), pose->ha, 0.005);
          EXPECT_NEAR(p["hb"].get<double>(), pose->hb, 0.005);
          EXPECT_NEAR(p["radius"].get<double>(), pose->radius, 0.005);
          ++checked;
        }
      }
    }
    EXPECT_GT(checked, 500u);  // the crane's load exists in 30 of its 146 s
  }
}

// Compact: knots at phase boundaries and arrivals only (at most 6 per cycle
// and 2 per window), never per frame.
TEST(ReportMachines, KnotsStayProportionalToTheCycles) {
  for (const MachineRun* r : {&excavator(), &crane()}) {
    const auto& rep = r->result.replications.at(0);
    for (const json& m : r->data["machines"]) {
      const planning::MovingBody& b = rep.bodies.at(m["parts"][0]["body"].get<std::size_t>());
      std::size_t cycles = 0, windows = 0;
      for (const json& w : r->data["windows"]) {
        cycles +=
            b.machine->cycle_starts(w[0].get<double>() - b.machine->period(), w[1].get<double>())
                .size();
        ++windows;
      }
      EXPECT_LE(m["knots"].size() / 4, 6 * cycles + 2 * windows + 2) << m["id"];
      EXPECT_GE(m["knots"].size() / 4, 2 * windows);
    }
  }
}

TEST(ReportMachines, SameBytesWhateverTheJobs) {
  for (const MachineRun* r : {&excavator(), &crane()}) {
    const std::string a = render_report_html(r->scenario, r->result);
    activities::RunOptions two_jobs;
    two_jobs.jobs = 2;
    EXPECT_EQ(a, render_report_html(r->scenario, activities::run_scenario(r->scenario, two_jobs)));
  }
}

// A page without machines keeps its data as before: no machine keys at all.
TEST(ReportMachines, PagesWithoutMachinesCarryNoMachineKeys) {
  const MachineRun r = run("scenarios/earthmoving.yaml");
  EXPECT_FALSE(r.data.contains("machines"));
  for (const json& b : r.data["bodies"]) {
    EXPECT_FALSE(b.contains("machine"));
    EXPECT_FALSE(b.contains("part"));
  }
}

}  // namespace
}  // namespace sitesim::cli
