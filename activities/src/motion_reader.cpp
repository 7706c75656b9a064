// equipment (scripted bodies), resources and fleets (DES-driven bodies).
#include "scenario_parser.h"

#include <algorithm>
#include <limits>
#include <numbers>

namespace sitesim::activities::detail {
std::optional<std::vector<Vec2>> ScenarioParser::route(const Field& f,
                                                       std::vector<std::string>* names,
                                                       std::vector<bool>* reverse) {
  if (!r_.expect_sequence(f, 2)) return std::nullopt;
  std::vector<Vec2> pts;
  bool ok = true;
  for (std::size_t i = 0; i < f.node.size(); ++i) {
    Field pf = r_.item(f, i);
    if (reverse) {
      // {reverse: P}: the leg arriving at P is driven backwards (docs/scenario-format.md).
      const bool rev = pf.node.IsMap();
      if (rev) {
        const Field inner = r_.child(pf, "reverse");
        if (pf.node.size() != 1 || !inner.present()) {
          r_.diags().error(pf.node, pf.path,
                           "a route point is [x, y], a name from site.points, or {reverse: POINT}");
          ok = false;
          continue;
        }
        pf = inner;
      }
      reverse->push_back(rev);
    }
    auto p = r_.point(pf, &sc_.site);
    if (!p) {
      ok = false;
      continue;
    }
    pts.push_back(*p);
    if (names) names->push_back(pf.node.IsScalar() ? pf.node.Scalar() : "");
  }
  if (!ok) return std::nullopt;
  return pts;
}

void ScenarioParser::check_in_free_space(const Field& f, const Vec2& p,
                                         const std::vector<std::string>& extra, bool equipment) {
  if (!sc_.site.boundary.empty() && boundary_shape().locate(p) == planning::Side::outside) {
    r_.diags().error(f.node, f.path, "point lies outside the site boundary");
    return;
  }
  for (const std::size_t k : present_near(p, p, extra, equipment)) {
    const auto& o = sc_.site.obstacles[k];
    if (obstacle_shape(k).locate(p) == planning::Side::inside) {
      r_.diags().error(f.node, f.path, "point lies inside obstacle '" + o.id + "'");
      return;
    }
  }
}

void ScenarioParser::check_route_free(const Field& f, const std::vector<Vec2>& route,
                                      const std::vector<std::string>& extra) {
  // The paper assumes bodies move in free space (section II): a route through
  // a present obstacle is an error, checked against the initial layout (plus
  // `extra`, the obstacles an activity adds).
  for (std::size_t i = 0; i + 1 < route.size(); ++i) {
    const planning::Segment leg{route[i], route[i + 1]};
    const Vec2 lo = route[i].cwiseMin(route[i + 1]), hi = route[i].cwiseMax(route[i + 1]);
    for (const std::size_t k : present_near(lo, hi, extra)) {
      const auto& o = sc_.site.obstacles[k];
      if (obstacle_shape(k).crosses_interior(leg)) {
        r_.diags().error(
            f.node, f.path,
            "leg " + std::to_string(i) + " of the route crosses obstacle '" + o.id + "'");
      }
    }
  }
  check_route_in_site(f, route);
}

void ScenarioParser::check_route_in_site(const Field& f, const std::vector<Vec2>& route) {
  if (sc_.site.boundary.empty()) return;
  for (std::size_t i = 0; i + 1 < route.size(); ++i) {
    if (!boundary_shape().covers(planning::Segment{route[i], route[i + 1]}))
      r_.diags().error(f.node, f.path,
                       "leg " + std::to_string(i) + " of the route leaves the site");
  }
}

void ScenarioParser::positive_numbers(const Field& entry,
                                      std::initializer_list<std::pair<const char*, double*>> keys) {
  for (auto [key, dest] : keys) {
    const Field k = r_.child(entry, key);
    // Units allowed (section 2.2): a key naming a speed (`speed`,
    // `speed_limit`, `trolley_speed`) is a speed; a turning rate (`swing_rate`,
    // `slew_rate`) an angle per second (plain: degrees per second); every
    // other key (`radius`, `length`, `width`, `reach`, `jib`, ...) a length.
    const std::string name = key;
    const bool rate = name.size() > 5 && name.compare(name.size() - 5, 5, "_rate") == 0;
    const Dimension dim = rate                                      ? Dimension::turning_rate
                          : name.find("speed") != std::string::npos ? Dimension::speed
                                                                    : Dimension::length;
    auto v = r_.require(k) ? r_.quantity(k, dim) : std::nullopt;
    if (v && r_.positive(k, *v)) *dest = *v;
  }
}

void ScenarioParser::body_shape(const Field& entry, const char* footprint_section, double& radius,
                                std::optional<planning::BoxFootprint>& box) {
  // Exactly one of a disk (`radius`) or an oriented box (`footprint`).
  const Field r = r_.child(entry, "radius"), fp = r_.child(entry, "footprint");
  if (r.present() && fp.present()) {
    r_.diags().error(fp.node, fp.path, "give exactly one of 'footprint' or 'radius'");
    return;
  }
  if (!fp.present()) {
    positive_numbers(entry, {{"radius", &radius}});
    return;
  }
  if (!r_.expect_map(fp, footprint_section)) return;
  planning::BoxFootprint b;
  positive_numbers(fp, {{"length", &b.length}, {"width", &b.width}});
  if (b.length > 0.0 && b.width > 0.0) box = b;
}

planning::DriveDynamics ScenarioParser::drive_dynamics(const Field& entry) {
  // docs/spacetime.md, "Accelerating bodies" and "Turning in place".
  planning::DriveDynamics d;
  // Units allowed (section 2.2): accelerations in units.length/s^2 or with
  // `m/s^2`, `ft/s^2`; the turn rate in deg/s or with `deg/s`, `rad/s`.
  auto read = [&](const char* key, Dimension dim) -> double {
    const Field k = r_.child(entry, key);
    if (!k.present()) return 0.0;
    auto v = r_.quantity(k, dim);
    return v && r_.positive(k, *v) ? *v : 0.0;
  };
  d.accel = read("accel", Dimension::acceleration);
  d.decel = read("decel", Dimension::acceleration);
  d.turn_rate = read("turn_rate", Dimension::turning_rate) * std::numbers::pi / 180.0;  // deg/s
  if (const Field k = r_.child(entry, "decel"); k.present() && !r_.child(entry, "accel").present())
    r_.diags().error(k.node, k.path,
                     "'decel' needs 'accel' (a vehicle without it changes speed at once)");
  return d;
}

void ScenarioParser::reversing_zone(const Field& entry,
                                    const std::optional<planning::BoxFootprint>& box, bool reverses,
                                    double& zone) {
  const Field z = r_.child(entry, "reversing_zone");
  if (!z.present()) return;
  auto v = r_.quantity(z, Dimension::length);  // a length: units allowed
  if (!v || !r_.positive(z, *v)) return;
  if (!box) {
    // A disk has no rear: the zone is a box behind a box footprint.
    r_.diags().error(z.node, z.path,
                     "a reversing zone needs a box 'footprint' (a disk has no rear)");
    return;
  }
  if (!reverses)
    r_.diags().warning(z.node, z.path,
                       "no leg is driven backwards: the reversing zone never appears");
  zone = *v;
}

void ScenarioParser::equipment(const Field& f) {
  if (!r_.expect_sequence(f)) return;
  for (std::size_t i = 0; i < f.node.size(); ++i) {
    const Field e = r_.item(f, i);
    if (!r_.expect_map(e, "equipment.*")) continue;
    Equipment q;
    q.mark = mark_of(e.node);
    q.id = entry_id(e, "equipment");
    body_shape(e, "equipment.*.footprint", q.radius, q.footprint);
    positive_numbers(e, {{"speed", &q.speed}});
    warn_fast(e, q.speed, 40.0, "site equipment drives");
    const Field rt = r_.child(e, "route");
    std::vector<bool> reverse;
    if (auto pts = r_.require(rt) ? route(rt, nullptr, &reverse) : std::nullopt) {
      q.route = *pts;
      for (std::size_t k = 0; k < pts->size(); ++k)
        check_in_free_space(r_.item(rt, k), (*pts)[k], {}, true);
    }
    if (const Field p = r_.child(e, "pattern"); p.present()) {
      if (auto v = r_.choice(p, {"once", "loop", "back-and-forth"}))
        q.pattern = *v == "once"   ? Pattern::once
                    : *v == "loop" ? Pattern::loop
                                   : Pattern::back_and_forth;
    }
    if (reverse.size() == q.route.size() &&
        std::find(reverse.begin(), reverse.end(), true) != reverse.end()) {
      if (reverse.front() && q.pattern != Pattern::loop) {
        // Only a loop's closing leg arrives at the first point.
        r_.diags().error(r_.item(rt, 0).node, r_.item(rt, 0).path,
                         "no leg arrives at the first point of a route that is not a loop: nothing "
                         "to drive backwards");
      }
      q.reverse = std::move(reverse);
    }
    reversing_zone(e, q.footprint, !q.reverse.empty(), q.reversing_zone);
    std::vector<Vec2> driven = q.route;
    if (!q.route.empty()) {
      if (q.pattern == Pattern::loop)
        driven.push_back(q.route.front());  // the closing leg is driven too
      check_route_in_site(rt,
                          driven);  // obstacles: check_driven_routes, once the activities are read
    }
    if (const Field s = r_.child(e, "start"); s.present()) {
      if (auto v = r_.duration(s)) q.start = *v;
    }
    if (const Field u = r_.child(e, "until"); u.present()) {
      if (auto v = r_.duration(u)) {
        if (*v <= q.start) {
          r_.diags().error(u.node, u.path,
                           "must be after 'start' (got until " + fmt_seconds(*v) + ", start " +
                               fmt_seconds(q.start) + ")");
        }
        q.until = *v;
      }
    }
    if (const Field d = r_.child(e, "dwell"); d.present()) {
      if (auto v = r_.duration(d)) q.dwell = *v;
    }
    if (const Field bd = r_.child(e, "breakdowns"); bd.present())
      q.breakdowns = breakdowns(bd, "equipment.*.breakdowns");
    q.dynamics = drive_dynamics(e);
    // Kept even when invalid (the scenario is then rejected anyway), so that
    // references to it do not cascade into "unknown" errors.
    if (q.id.empty()) continue;
    if (!q.route.empty()) driven_routes_.push_back({rt, std::move(driven), sc_.equipment.size()});
    q.on_calendar = on_calendar(e);
    sc_.equipment.push_back(std::move(q));
  }
}

void ScenarioParser::resources(const Field& f) {
  if (!f.node.IsMap()) {
    r_.diags().error(f.node, f.path,
                     "expected a map of name: {capacity: N}, found " + describe(f.node));
    return;
  }
  r_.check_duplicate_keys(f);
  for (const auto& kv : f.node) {
    const std::string name = kv.first.IsScalar() ? kv.first.Scalar() : "";
    const Field rf{kv.second, f.path + "." + name, f.node};
    if (!r_.check_id(kv.first, rf.path, name)) continue;
    ids_["resource"].add(name);  // defined even when its settings have errors
    if (!r_.expect_map(rf, "resources.*")) continue;
    ResourceSpec res{name, 1};
    if (const Field c = r_.child(rf, "capacity"); c.present()) {
      // engine::Resource holds its capacity in an int.
      auto v = r_.integer(c, 1, std::numeric_limits<int>::max());
      if (!v) continue;
      res.capacity = *v;
    }
    res.place = queue_place(rf, res.capacity);  // queue_reader.cpp
    sc_.resources.push_back(res);
  }
}

std::optional<CycleStep> ScenarioParser::cycle_step(const Field& f) {
  if (!r_.expect_map(f, "fleets.*.cycle.*")) return std::nullopt;
  const Field use = r_.child(f, "use");
  const Field forward = r_.child(f, "travel");
  const Field backward = r_.child(f, "reverse");
  const Field delay = r_.child(f, "delay");
  const Field offsite = r_.child(f, "offsite");
  const int kinds = int(use.present()) + int(forward.present()) + int(backward.present()) +
                    int(delay.present()) + int(offsite.present());
  if (kinds != 1) {
    r_.diags().error(
        f.node, f.path,
        "a cycle step has exactly one of 'use', 'travel', 'reverse', 'delay' or 'offsite'");
    return std::nullopt;
  }
  const Field& travel = backward.present() ? backward : forward;
  CycleStep step;
  const Field dur = r_.child(f, "duration");
  if (use.present()) {
    step.kind = CycleStep::Kind::use;
    auto name = r_.string(use);
    if (!name || !known(use, *name, ids_["resource"], "resource")) return std::nullopt;
    step.resource = *name;
    auto d = r_.require(dur) ? r_.distribution(dur) : std::nullopt;
    if (!d) return std::nullopt;
    step.duration = *d;
    return step;
  }
  if (dur.present()) {
    r_.diags().error(dur.node, dur.path, "'duration' belongs to a 'use' step");
    return std::nullopt;
  }
  if (const Field sp = r_.child(f, "speed"); sp.present()) {
    if (!travel.present()) {
      r_.diags().error(sp.node, sp.path, "'speed' belongs to a 'travel' or 'reverse' step");
      return std::nullopt;
    }
    auto v = r_.quantity(sp, Dimension::speed);
    if (!v || !r_.positive(sp, *v)) return std::nullopt;
    step.speed = *v;  // at most limits::kMaxSpeed: check_speed_limits
  }
  if (offsite.present()) return offsite_step(offsite);  // queue_reader.cpp
  if (delay.present()) {
    step.kind = CycleStep::Kind::delay;
    auto d = r_.distribution(delay);
    if (!d) return std::nullopt;
    step.duration = *d;
    return step;
  }
  step.kind = CycleStep::Kind::travel;
  step.reverse = backward.present();
  auto pts = route(travel, &step.route_names);
  if (!pts) return std::nullopt;
  step.route = *pts;
  road_step(travel, step);  // roads_reader.cpp
  for (std::size_t k = 0; k < pts->size(); ++k)
    check_in_free_space(r_.item(travel, k), (*pts)[k], {}, true);
  if (step.route_roads.empty())  // lanes are checked as lanes (roads_reader.cpp)
    check_route_in_site(travel,
                        *pts);  // obstacles: check_driven_routes, once the activities are read
  return step;
}

std::optional<Breakdowns> ScenarioParser::breakdowns(const Field& f, const char* section) {
  if (!r_.expect_map(f, section)) return std::nullopt;
  const Field every = r_.child(f, "every"), repair = r_.child(f, "repair");
  auto e = r_.require(every) ? r_.distribution(every) : std::nullopt;
  auto r = r_.require(repair) ? r_.distribution(repair) : std::nullopt;
  if (e && !(e->mean() > 0.0)) {
    // A unit would fail again and again without ever operating.
    r_.diags().error(every.node, every.path,
                     "the operating time between failures must have a positive mean");
    return std::nullopt;
  }
  if (!e || !r) return std::nullopt;
  return Breakdowns{*e, *r};
}

void ScenarioParser::fleets(const Field& f) {
  if (!r_.expect_sequence(f)) return;
  for (std::size_t i = 0; i < f.node.size(); ++i) {
    const Field e = r_.item(f, i);
    if (!r_.expect_map(e, "fleets.*")) continue;
    Fleet fl;
    fl.mark = mark_of(e.node);
    fl.id = entry_id(e, "fleet");
    const Field count = r_.child(e, "count");
    if (auto v = r_.require(count) ? r_.integer(count) : std::nullopt) {
      if (r_.positive(count, double(*v)) && *v > 100000) {
        r_.diags().error(count.node, count.path,
                         "must be at most 100000 (got " + std::to_string(*v) + ")");
      }
      fl.count = *v;
    }
    body_shape(e, "fleets.*.footprint", fl.radius, fl.footprint);
    positive_numbers(e, {{"speed", &fl.speed}});
    warn_fast(e, fl.speed, 40.0, "site equipment drives");
    const Field sa = r_.child(e, "start_at");
    if (auto p = r_.require(sa) ? r_.point(sa, &sc_.site) : std::nullopt) {
      fl.start_at = *p;
      check_in_free_space(sa, *p, {}, true);
    }
    const Field cyc = r_.child(e, "cycle");
    std::vector<DrivenRoute> travels;
    if (r_.require(cyc) && r_.expect_sequence(cyc, 1)) {
      for (std::size_t k = 0; k < cyc.node.size(); ++k) {
        auto s = cycle_step(r_.item(cyc, k));
        if (!s) continue;
        if (s->kind == CycleStep::Kind::travel)
          travels.push_back({r_.child(r_.item(cyc, k), s->reverse ? "reverse" : "travel"), s->route,
                             0, sc_.fleets.size(), fl.cycle.size()});
        fl.cycle.push_back(*s);
      }
    }
    if (const Field bd = r_.child(e, "breakdowns"); bd.present())
      fl.breakdowns = breakdowns(bd, "fleets.*.breakdowns");
    fl.on_calendar = on_calendar(e);
    fl.dynamics = drive_dynamics(e);
    reversing_zone(
        e, fl.footprint,
        std::any_of(fl.cycle.begin(), fl.cycle.end(), [](const CycleStep& c) { return c.reverse; }),
        fl.reversing_zone);
    // Kept even when invalid (the scenario is then rejected anyway), so that
    // references to it do not cascade into "unknown" errors.
    if (fl.id.empty()) continue;
    for (auto& t : travels) driven_routes_.push_back(std::move(t));
    sc_.fleets.push_back(std::move(fl));
  }
}

}  // namespace sitesim::activities::detail
