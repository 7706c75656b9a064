// Every shipped scenario's bodies, sampled over the schedule: no body stands
// or drives with its centre inside an obstacle while that obstacle is present
// (park points, queue places and start points included, against obstacles an
// activity adds later), and no two fleet units on a resource's queue line
// overlap (box or disk footprints, Boost.Geometry as the oracle).
#include "sitesim/activities/bodies.h"
#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"

#include <gtest/gtest.h>

#include <boost/geometry.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>
#include <sstream>

namespace sitesim::activities {
namespace {

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint>;

BPolygon to_boost(const std::vector<Vec2>& pts) {
  BPolygon p;
  for (const auto& v : pts) bg::append(p.outer(), BPoint(v.x(), v.y()));
  bg::correct(p);
  return p;
}

// A body at time t: position, heading (deg) and whether it is on the site.
struct State {
  Vec2 p;
  double heading;
  bool on_site;
};

State state_at(const std::vector<BodyKnot>& k, double t) {
  if (k.empty()) return {{0, 0}, 0, false};
  if (t <= k.front().t) return {k.front().p, k.front().heading, k.front().on_site};
  // The first knot at or after t (the earliest of a jump's knots).
  const auto it =
      std::lower_bound(k.begin(), k.end(), t, [](const BodyKnot& x, double v) { return x.t < v; });
  if (it == k.end()) return {k.back().p, k.back().heading, k.back().on_site};
  const std::size_t i = static_cast<std::size_t>(it - k.begin());
  if (k[i].t == t) {
    // At a knot's time: the last knot listed at t (a jump's later end), off the site if either side is.
    std::size_t j = i;
    while (j + 1 < k.size() && k[j + 1].t == t) ++j;
    return {k[j].p, k[j].heading, k[j].on_site && k[i].on_site};
  }
  const double f = (t - k[i - 1].t) / (k[i].t - k[i - 1].t);
  return {k[i - 1].p + (k[i].p - k[i - 1].p) * f, k[i - 1].heading,
          k[i - 1].on_site && k[i].on_site};
}

std::vector<BodyKnot> knots_of(const planning::Trajectory& tr) {
  std::vector<BodyKnot> out;
  for (const auto& k : tr.knots) out.push_back({k.t, k.p, 0.0, true});
  return out;
}

BPolygon footprint(const Fleet& f, const State& s) {
  std::vector<Vec2> pts;
  if (f.footprint) {
    const double a = s.heading * std::numbers::pi / 180.0;
    const Vec2 h(std::cos(a), std::sin(a)), n(-h.y(), h.x());
    const double l = f.footprint->length / 2, w = f.footprint->width / 2;
    pts = {s.p + h * l + n * w, s.p - h * l + n * w, s.p - h * l - n * w, s.p + h * l - n * w};
  } else {
    for (int i = 0; i < 32; ++i) {  // inscribed 32-gon: overlap of these means the disks overlap
      const double a = 2 * std::numbers::pi * i / 32;
      pts.push_back(s.p + Vec2(std::cos(a), std::sin(a)) * f.radius);
    }
  }
  return to_boost(pts);
}

// Distance from p to the used part of a resource's line (from `at` over (units - 1) spacings).
double line_distance(const QueuePlace& q, double used, const Vec2& p) {
  double best = 1e300, s = 0.0;
  for (std::size_t i = 0; i + 1 < q.line.size() && s <= used; ++i) {
    const Vec2 a = q.line[i], d = q.line[i + 1] - q.line[i];
    const double len = d.norm();
    const double end = std::min(len, used - s);
    const double u = std::clamp((p - a).dot(d / len), 0.0, end);
    best = std::min(best, (a + d / len * u - p).norm());
    s += len;
  }
  return best;
}

// What is wrong with the scenario's bodies (at most a few messages).
std::vector<std::string> body_problems(Scenario sc) {
  std::vector<std::string> problems;
  sc.workers.clear();  // only the schedule's bodies matter here
  for (auto& a : sc.activities) a.trips.clear();
  RunOptions o;
  o.replications = 1;
  o.body_knots = true;
  const RunResult run = run_scenario(sc, o);
  const ReplicationResult& rep = run.replications.at(0);
  const double end = std::min(sc.run.horizon, rep.makespan > 0 ? rep.makespan : sc.run.horizon);
  // Bodies: scripted equipment from its own motion (the listed knots cover the
  // replay windows only), then fleet units as listed.
  std::vector<std::vector<BodyKnot>> bodies;
  std::vector<const Fleet*> fleet_of;
  const auto scripted = scripted_bodies(sc, end);
  for (std::size_t e = 0; e < sc.equipment.size(); ++e) {
    bodies.push_back(sc.equipment[e].breakdowns ? rep.body_knots.at(e).knots
                                                : knots_of(scripted[e].trajectory));
    fleet_of.push_back(nullptr);
  }
  for (std::size_t b = sc.equipment.size(); b < rep.body_knots.size(); ++b) {
    bodies.push_back(rep.body_knots[b].knots);
    const std::string id = rep.body_knots[b].id.substr(0, rep.body_knots[b].id.rfind('#'));
    fleet_of.push_back(&*std::find_if(sc.fleets.begin(), sc.fleets.end(),
                                      [&](const Fleet& f) { return f.id == id; }));
  }
  // Sample times: every knot, every epoch start, and a grid.
  std::set<double> times;
  for (const auto& b : bodies)
    for (const auto& k : b)
      if (k.t <= end) times.insert(k.t);
  for (const auto& e : rep.epochs) times.insert(e.start);
  for (int i = 0; i <= 4000; ++i) times.insert(end * i / 4000.0);
  std::vector<BPolygon> obstacles;
  for (const auto& o2 : sc.site.obstacles) obstacles.push_back(to_boost(o2.polygon));
  std::size_t reported = 0;
  for (double t : times) {
    const auto ep = std::upper_bound(rep.epochs.begin(), rep.epochs.end(), t,
                                     [](double x, const LayoutEpoch& e) { return x < e.start; });
    const std::vector<int>& present =
        ep == rep.epochs.begin() ? rep.epochs.front().present : std::prev(ep)->present;
    std::vector<State> st;
    for (const auto& b : bodies) st.push_back(state_at(b, t));
    for (std::size_t b = 0; b < bodies.size() && reported < 5; ++b) {
      if (!st[b].on_site) continue;
      for (int i : present)
        if (bg::within(BPoint(st[b].p.x(), st[b].p.y()), obstacles[static_cast<std::size_t>(i)])) {
          std::ostringstream m;
          m << "body " << b << " at (" << st[b].p.transpose() << ") inside obstacle '"
            << sc.site.obstacles[static_cast<std::size_t>(i)].id << "' at t = " << t;
          problems.push_back(m.str());
          ++reported;
        }
    }
    for (const ResourceSpec& res : sc.resources) {
      if (!res.place) continue;
      std::vector<std::size_t> on_line;
      double units = 0;
      for (const Fleet& f : sc.fleets)
        for (const auto& s : f.cycle)
          if (s.kind == CycleStep::Kind::use && s.resource == res.id) {
            units += static_cast<double>(f.count);
            break;
          }
      for (std::size_t b = 0; b < bodies.size(); ++b)
        if (fleet_of[b] && st[b].on_site &&
            line_distance(*res.place, (units - 1) * res.place->spacing, st[b].p) < 1e-6)
          on_line.push_back(b);
      for (std::size_t i = 0; i < on_line.size() && reported < 5; ++i)
        for (std::size_t j = i + 1; j < on_line.size(); ++j) {
          const std::size_t a = on_line[i], c = on_line[j];
          std::vector<BPolygon> common;
          bg::intersection(footprint(*fleet_of[a], st[a]), footprint(*fleet_of[c], st[c]), common);
          double area = 0;
          for (const auto& p : common) area += bg::area(p);
          if (area > 1e-6) {
            std::ostringstream m;
            m << "units " << a << " and " << c << " overlap in the line of '" << res.id
              << "' at t = " << t << " (" << st[a].p.transpose() << " / " << st[c].p.transpose()
              << ")";
            problems.push_back(m.str());
            ++reported;
          }
        }
    }
    if (reported >= 5) break;
  }
  return problems;
}

TEST(ShippedScenarioBodies, NoBodyInAPresentObstacleAndNoOverlapInLine) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (const auto& entry :
       fs::recursive_directory_iterator(fs::path(SITESIM_SOURCE_DIR) / "scenarios"))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 3u);
  for (const auto& f : files) {
    LoadResult r = load_scenario_file(f.string());
    if (!r.scenario) continue;  // Loader.EveryShippedScenarioValidatesClean reports it
    for (const auto& p : body_problems(*r.scenario)) ADD_FAILURE() << f.filename() << ": " << p;
  }
}

// The check itself finds what it looks for: a fleet parked where an activity
// later puts an obstacle, and two units parked on a queue line.
const char* kParked = R"(sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  obstacles:
    - {id: shed, rect: {min: [5, 5], max: [15, 15]}, initially: absent}
resources:
  loader: {at: [50, 50], approach: [1, 0], spacing: 6}
fleets:
  - {id: t, count: 2, radius: 2, speed: 5, start_at: [20, 50],
     cycle: [{travel: [[20, 50], [30, 50]]}, {use: loader, duration: 60}, {travel: [[50, 50], [80, 50], [80, 80], [20, 80], [20, 50]]}]}
activities:
  - {id: build-shed, duration: 1h, layout: {add: [shed]}}
  - {id: haul, after: [build-shed], work: {fleet: t, cycles: 4}}
)";

// The loader refuses such files (the drive from start_at crosses the shed):
// the start is moved after loading, as a scenario the loader misjudged would.
Scenario parked_at(const Vec2& start) {
  LoadResult r = load_scenario_text(kParked, "parked.yaml");
  EXPECT_TRUE(r.scenario) << (r.diagnostics.empty() ? "" : r.diagnostics[0].to_string());
  Scenario sc = r.scenario.value_or(Scenario{});
  if (!sc.fleets.empty()) sc.fleets[0].start_at = start;
  return sc;
}

TEST(ShippedScenarioBodies, TheCheckFindsABodyInALaterObstacleAndUnitsStackedOnALine) {
  // Clear: parked off the line and off the shed.
  EXPECT_TRUE(body_problems(parked_at({20, 50})).empty());
  // Parked inside the shed's outline while it goes up, before the haul.
  const auto shed = body_problems(parked_at({10, 10}));
  ASSERT_FALSE(shed.empty());
  EXPECT_NE(shed[0].find("inside obstacle 'shed'"), std::string::npos) << shed[0];
  // Both units start stacked at a place of the line.
  const auto stacked = body_problems(parked_at({47, 50}));
  ASSERT_FALSE(stacked.empty());
  EXPECT_NE(stacked[0].find("overlap in the line of 'loader'"), std::string::npos) << stacked[0];
}

}  // namespace
}  // namespace sitesim::activities
