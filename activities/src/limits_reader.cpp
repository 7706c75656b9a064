// The hard limits (limits.h) checked once a scenario has parsed cleanly:
// these are properties of several values together (a route and a speed, the
// site and the sample spacing, all trips and the horizon), so they are judged
// on the finished Scenario and reported at the value that is best changed.
#include "scenario_parser.h"

#include "sitesim/activities/limits.h"
#include "sitesim/planning/roadmap.h"

#include <cmath>
#include <sstream>

namespace sitesim::activities::detail {
namespace {

// A figure for a message: whole numbers in full (2592000), others as %g.
std::string fig(double v) {
  if (std::abs(v) < 1e15 && v == std::floor(v)) return std::to_string(static_cast<std::int64_t>(v));
  std::ostringstream o;
  o << v;
  return o.str();
}

// x rounded up to three significant digits (a suggested figure that works).
double round_up(double x) {
  const double step = std::pow(10.0, std::floor(std::log10(x)) - 2.0);
  return std::ceil(x / step) * step;
}

// How a trip template departs, for the trip-count message.
std::string describe_departures(const Trip& t, double horizon) {
  if (!t.every) return "a one-off trip";
  return "every " + fig(*t.every) + " s from " + fig(t.start) + " s until " +
         (t.until && *t.until < horizon ? fig(*t.until) + " s"
                                        : "the horizon " + fig(horizon) + " s");
}

std::string speed_message(double v) {
  return "must be at most " + fig(limits::kMaxSpeed) + " length units per second (got " + fig(v) +
         "); no site vehicle or worker is faster (100 m/s is 360 km/h), so this is most likely a "
         "unit slip";
}

}  // namespace

void ScenarioParser::check_limits(const Field& top) {
  if (r_.diags().has_errors()) return;  // entries then line up with the file's items
  check_speed_limits(top);
  check_route_limits(r_.child(top, "equipment"));
  check_sample_limit(top);
  check_trip_limit(top);
  check_cycle_limit(top);
  check_breakdown_limit(top);
}

namespace {

// The mean operating time of one cycle: its travel at speed (the drive from
// where the previous travel step ended to a route's first point included:
// the unit drives it too), delays and service.
double cycle_operating_mean(const Fleet& f) {
  double t = 0.0;
  const Vec2* end =
      nullptr;  // where the cycle's last travel step ends: the unit is there when a cycle starts
  for (const CycleStep& s : f.cycle)
    if (s.kind == CycleStep::Kind::travel && !s.route.empty()) end = &s.route.back();
  for (const CycleStep& s : f.cycle) {
    if (s.kind != CycleStep::Kind::travel) {
      t += s.duration.mean();
      continue;
    }
    if (s.route.empty()) continue;
    const double v = s.speed.value_or(f.speed);
    if (end) t += (s.route.front() - *end).norm() / v;
    for (std::size_t k = 0; k + 1 < s.route.size(); ++k)
      t += (s.route[k + 1] - s.route[k]).norm() / v;
    end = &s.route.back();
  }
  return t;
}

}  // namespace

void ScenarioParser::check_breakdown_limit(const Field& top) {
  // Expected failures: a fleet's from its activities' cycles, a scripted
  // equipment body's from its operating span (start to until or the horizon).
  std::vector<double> expected(sc_.fleets.size() + sc_.equipment.size(), 0.0);
  for (const Activity& a : sc_.activities) {
    if (!a.work) continue;
    for (std::size_t f = 0; f < sc_.fleets.size(); ++f) {
      const Fleet& fl = sc_.fleets[f];
      if (fl.id != a.work->fleet || !fl.breakdowns) continue;
      expected[f] += static_cast<double>(a.work->cycles) * cycle_operating_mean(fl) /
                     fl.breakdowns->every.mean();
    }
  }
  for (std::size_t q = 0; q < sc_.equipment.size(); ++q) {
    const Equipment& e = sc_.equipment[q];
    if (!e.breakdowns) continue;
    const double end = std::min(e.until.value_or(sc_.run.horizon), sc_.run.horizon);
    expected[sc_.fleets.size() + q] = std::max(0.0, end - e.start) / e.breakdowns->every.mean();
  }
  double total = 0.0;
  std::size_t blamed = 0;
  for (std::size_t f = 0; f < expected.size(); ++f) {
    total += expected[f];
    if (expected[f] > expected[blamed]) blamed = f;
  }
  if (total <= limits::kMaxExpectedBreakdowns) return;
  const bool fleet = blamed < sc_.fleets.size();
  const std::string id =
      fleet ? sc_.fleets[blamed].id : sc_.equipment[blamed - sc_.fleets.size()].id;
  // The entry is found by its id: invalid entries are not kept, so indices may differ.
  const Field list = r_.child(top, fleet ? "fleets" : "equipment");
  Field entry = r_.item(list, 0);
  for (std::size_t i = 0; i < list.node.size(); ++i) {
    const Field it = r_.item(list, i);
    const YAML::Node n = it.node;  // const: a lookup must not add a key
    if (n.IsMap() && n["id"] && n["id"].IsScalar() && n["id"].Scalar() == id) entry = it;
  }
  const Field ev = r_.child(r_.child(entry, "breakdowns"), "every");
  r_.diags().error(
      ev.node, ev.path,
      std::string(fleet ? "the fleets' work" : "the equipment's motion") + " would expect " +
          fig(std::round(total)) + " breakdowns per replication (" +
          (fleet ? "fleet '" : "equipment '") + id + "': " + fig(std::round(expected[blamed])) +
          "); at most " + fig(limits::kMaxExpectedBreakdowns) +
          " (each failure adds events and motion knots): lengthen 'every' to a realistic time "
          "between failures");
}

void ScenarioParser::check_cycle_limit(const Field& top) {
  double total = 0.0, most = 0.0;
  std::size_t blamed = 0;
  for (std::size_t a = 0; a < sc_.activities.size(); ++a) {
    if (!sc_.activities[a].work) continue;
    const double c = static_cast<double>(sc_.activities[a].work->cycles);
    total += c;
    if (c > most) {
      most = c;
      blamed = a;
    }
  }
  if (total <= static_cast<double>(limits::kMaxWorkCycles)) return;
  const Field cy = r_.child(r_.child(activity_entry(top, blamed), "work"), "cycles");
  r_.diags().error(
      cy.node, cy.path,
      "the activities' work adds up to " + fig(total) + " fleet cycles per replication; at most " +
          fig(static_cast<double>(limits::kMaxWorkCycles)) +
          " (every cycle's events and motion are held while the replication's trips are planned): "
          "model larger loads per cycle");
}

void ScenarioParser::check_speed_limits(const Field& top) {
  auto check = [&](const char* section, std::size_t i, double speed) {
    if (speed <= limits::kMaxSpeed) return;
    const Field s = r_.child(r_.item(r_.child(top, section), i), "speed");
    r_.diags().error(s.node, s.path, speed_message(speed));
  };
  for (std::size_t i = 0; i < sc_.equipment.size(); ++i)
    check("equipment", i, sc_.equipment[i].speed);
  for (std::size_t i = 0; i < sc_.fleets.size(); ++i) {
    check("fleets", i, sc_.fleets[i].speed);
    for (std::size_t k = 0; k < sc_.fleets[i].cycle.size(); ++k) {
      const std::optional<double> v = sc_.fleets[i].cycle[k].speed;
      if (!v || *v <= limits::kMaxSpeed) continue;
      const Field s =
          r_.child(r_.item(r_.child(r_.item(r_.child(top, "fleets"), i), "cycle"), k), "speed");
      r_.diags().error(s.node, s.path, speed_message(*v));
    }
  }
  for (std::size_t i = 0; i < sc_.workers.size(); ++i) check("workers", i, sc_.workers[i].speed);
}

void ScenarioParser::check_route_limits(const Field& f) {
  for (std::size_t i = 0; i < sc_.equipment.size(); ++i) {
    // `once` drives its route once: a few knots whatever its figures.
    if (sc_.equipment[i].pattern != Pattern::once)
      check_repeating_route(r_.item(f, i), sc_.equipment[i]);
  }
}

void ScenarioParser::check_repeating_route(const Field& entry, const Equipment& e) {
  const double min_leg = limits::kMinLegFraction * limits::site_extent(sc_);
  std::vector<Vec2> legs = e.route;
  if (e.pattern == Pattern::loop) legs.push_back(e.route.front());
  double length = 0.0, stops = 0.0;
  for (std::size_t k = 0; k + 1 < legs.size(); ++k) {
    const double len = (legs[k + 1] - legs[k]).norm();
    if (len <= 1e-12) continue;  // a repeated point: the motion skips it
    if (len < min_leg) {
      const Field rt = r_.child(entry, "route");
      r_.diags().error(rt.node, rt.path,
                       "leg " + std::to_string(k) + " of a repeating route is " + fig(len) +
                           " long; legs of a loop or back-and-forth route must be at least " +
                           fig(min_leg) + " (1e-6 of the site's extent " +
                           fig(limits::site_extent(sc_)) +
                           ", the roadmap's resolution): merge the points or use pattern: once");
      return;
    }
    length += len;
    stops += e.dwell;
  }
  const double there_and_back = e.pattern == Pattern::back_and_forth ? 2.0 : 1.0;
  const double cycle = there_and_back * (length / e.speed + stops);
  if (length > 0.0 && cycle < limits::kMinCycleSeconds) {
    r_.diags().error(
        entry.node, entry.path,
        "one cycle of the repeating route takes " + fig(cycle) + " s (length " +
            fig(there_and_back * length) + " at speed " + fig(e.speed) +
            "); a loop or back-and-forth route must take at least " +
            fig(limits::kMinCycleSeconds) +
            " s per cycle, or a trip's window would hold a knot for every pass: lower the speed or "
            "lengthen the route");
  }
}

void ScenarioParser::check_sample_limit(const Field& top) {
  std::vector<Polygon> all;
  double walls = 0.0, edges = static_cast<double>(sc_.site.boundary.size());
  for (const Obstacle& o : sc_.site.obstacles) {
    all.push_back(o.polygon);
    edges += static_cast<double>(o.polygon.size());
  }
  const double spacing = sc_.planning.sample_spacing;
  const double n = planning::roadmap_sample_count(sc_.site.boundary, all, spacing);
  if (n <= planning::kMaxRoadmapSamples) {
    warn_coarse_spacing(top);
    warn_tiny_obstacles();
    return;
  }
  for (const auto& poly : all)
    for (const auto& e : planning::edges(poly)) walls += (e.b - e.a).norm();
  for (const auto& e : planning::edges(sc_.site.boundary)) walls += (e.b - e.a).norm();
  const double room = planning::kMaxRoadmapSamples - edges;
  const std::string hint =
      room > 0.0 ? "set planning.sample_spacing to at least " + fig(round_up(walls / room))
                 : "the site has more edges than that";
  const Field k = r_.child(r_.child(top, "planning"), "sample_spacing");
  const Field at = k.present() ? k : r_.child(r_.child(top, "site"), "boundary");
  r_.diags().error(
      at.node, k.present() ? k.path : "planning.sample_spacing",
      "the site's walls (" + fig(walls) + " long, the site " + fig(limits::site_extent(sc_)) +
          " across) take " + fig(n) + " roadmap samples at spacing " + fig(spacing) +
          "; the roadmap takes at most " + fig(planning::kMaxRoadmapSamples) + ": " + hint);
}

void ScenarioParser::warn_coarse_spacing(const Field& top) {
  // With a spacing near the site's size every edge keeps only its end points
  // and the roadmap can lose whole passages: trips would then read
  // `unreachable` on a site where they are not.
  const double extent = limits::site_extent(sc_), spacing = sc_.planning.sample_spacing;
  if (spacing <= extent / 4.0) return;
  const Field k = r_.child(r_.child(top, "planning"), "sample_spacing");
  r_.diags().warning(
      k.blame(), "planning.sample_spacing",
      "spacing " + fig(spacing) + " is more than a quarter of the site's extent (" + fig(extent) +
          "): the roadmap keeps about one sample per edge and may miss passages, so trips may be "
          "reported unreachable; use at most " +
          fig(extent / 4.0));
}

void ScenarioParser::warn_tiny_obstacles() {
  // The roadmap merges vertices closer than 1e-6 of the site's extent and
  // quantises its input relative to the extent: an obstacle below that size
  // cannot be routed around, only avoided by the exact edge checks.
  const double resolution = limits::kMinLegFraction * limits::site_extent(sc_);
  for (std::size_t i = 0; i < sc_.site.obstacles.size(); ++i) {
    const Obstacle& o = sc_.site.obstacles[i];
    Vec2 lo = o.polygon.front(), hi = o.polygon.front();
    for (const Vec2& p : o.polygon) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const double size = std::max(hi.x() - lo.x(), hi.y() - lo.y());
    if (size >= resolution) continue;
    r_.diags().warning_at(
        o.mark, "site.obstacles[" + std::to_string(i) + "]",
        "obstacle '" + o.id + "' is " + fig(size) +
            " across, below the roadmap's resolution on this site (" + fig(resolution) +
            ", 1e-6 of its extent " + fig(limits::site_extent(sc_)) +
            "): the roadmap cannot route around it, so trips near it may be reported unreachable");
  }
}

void ScenarioParser::check_trip_limit(const Field& top) {
  const double n = limits::trip_count_bound(sc_);
  if (n <= static_cast<double>(sc_.run.max_trips)) return;
  // Blame the template with the most departures: that is where `until` or `every` goes.
  Field at = r_.child(top, "workers");
  double most = -1.0;
  const Trip* blamed = nullptr;
  auto consider = [&](const Trip& t, const Field& trip) {
    const double k = limits::trip_count_bound(t, sc_.run.horizon);
    if (k <= most) return;
    most = k;
    blamed = &t;
    const Field every = r_.child(trip, "every");
    at = every.present() ? every : trip;
  };
  for (std::size_t w = 0; w < sc_.workers.size(); ++w) {
    const Field trips = r_.child(r_.item(r_.child(top, "workers"), w), "trips");
    for (std::size_t k = 0; k < sc_.workers[w].trips.size(); ++k)
      consider(sc_.workers[w].trips[k], r_.item(trips, k));
  }
  for (std::size_t a = 0; a < sc_.activities.size(); ++a) {
    const Field trips = r_.child(activity_entry(top, a), "trips");
    for (std::size_t k = 0; k < sc_.activities[a].trips.size(); ++k)
      consider(sc_.activities[a].trips[k].trip, r_.item(trips, k));
  }
  const Field mt = r_.child(r_.child(top, "run"), "max_trips");
  r_.diags().error(at.node, at.path,
                   "this scenario has up to " + fig(n) + " trips per replication (this trip " +
                       fig(most) + ": " + describe_departures(*blamed, sc_.run.horizon) +
                       "); the limit is run.max_trips = " + std::to_string(sc_.run.max_trips) +
                       (mt.present() ? "" : " (the default)") + ": raise run.max_trips (at most " +
                       std::to_string(limits::kMaxMaxTrips) +
                       ") if you mean it, or give recurring trips a longer 'every' or an 'until'");
}

}  // namespace sitesim::activities::detail
