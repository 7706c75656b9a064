// `machines`: excavators and tower cranes (docs/scenario-format.md, section 5.2).
#include "scenario_parser.h"

#include <cmath>
#include <cstdio>

namespace sitesim::activities::detail {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

void ScenarioParser::machines(const Field& f) {
  if (!r_.expect_sequence(f)) return;
  for (std::size_t i = 0; i < f.node.size(); ++i) {
    const Field e = r_.item(f, i);
    if (!r_.expect_map(e, "machines.*")) continue;
    MachineEntry m;
    m.mark = mark_of(e.node);
    m.id = entry_id(e, "machine");
    const Field ex = r_.child(e, "excavator"), cr = r_.child(e, "crane");
    if (ex.present() == cr.present()) {
      r_.diags().error(e.node, e.path, "give exactly one of 'excavator' or 'crane'");
    } else if (ex.present()) {
      excavator(ex, m);
    } else {
      m.crane = true;
      crane(cr, m);
    }
    const Field s = r_.child(e, "start"), u = r_.child(e, "until"), l = r_.child(e, "loader");
    if (s.present()) {
      if (auto v = r_.duration(s)) m.start = *v;
    }
    if (u.present()) {
      if (auto v = r_.duration(u)) {
        if (*v <= m.start)
          r_.diags().error(u.node, u.path,
                           "must be after 'start' (got until " + fmt_seconds(*v) + ", start " +
                               fmt_seconds(m.start) + ")");
        m.until = *v;
      }
    }
    if (l.present()) {
      if (s.present() || u.present()) {
        const Field& at = s.present() ? s : u;
        r_.diags().error(
            at.node, at.path,
            "a machine with 'loader' works while fleet units hold it: no 'start' or 'until'");
      }
      auto name = r_.string(l);
      if (name && known(l, *name, ids_["resource"], "resource")) {
        const ResourceSpec* res = sc_.resource(*name);
        if (res && res->capacity != 1)
          r_.diags().error(l.node, l.path,
                           "the loader resource '" + *name +
                               "' must have capacity 1 (one truck at a time; got " +
                               std::to_string(res->capacity) + ")");
        m.loader = *name;
      }
    }
    if (const Field c = r_.child(e, "calendar"); c.present() && l.present()) {
      r_.diags().error(c.node, c.path,
                       "a machine with 'loader' follows the calendar of the fleet it serves: no "
                       "'calendar'");
    } else {
      m.on_calendar = on_calendar(e);
    }
    if (const Field b = r_.child(e, "slice_bound"); b.present()) {
      auto v = r_.quantity(b, Dimension::length);
      if (v && r_.positive(b, *v)) m.slice_bound = *v;
    }
    if (m.id.empty()) continue;
    sc_.machines.push_back(std::move(m));
  }
}

void ScenarioParser::excavator(const Field& f, MachineEntry& m) {
  if (!r_.expect_map(f, "machines.*.excavator")) return;
  planning::ExcavatorSpec& x = m.excavator;
  if (const Field b = r_.child(f, "base"); r_.require(b)) {
    if (auto p = r_.point(b, &sc_.site)) {
      x.base = *p;
      check_in_free_space(b, *p, {});
    }
  }
  double dig = 0.0, dump = 0.0;
  bool angles = true;
  for (auto [key, dest] : {std::pair("dig", &dig), std::pair("dump", &dump)}) {
    const Field k = r_.child(f, key);
    auto v = r_.require(k) ? r_.number(k) : std::nullopt;
    if (v)
      *dest = *v;
    else
      angles = false;
  }
  if (angles) {
    const Field d = r_.child(f, "dump");
    if (dump == dig || std::abs(dump - dig) >= 360.0)
      r_.diags().error(d.node, d.path,
                       "the swing dump - dig must be non-zero and less than 360 degrees (got " +
                           num(dump - dig) + ")");
  }
  x.dig = dig * kDegree;
  x.dump = dump * kDegree;
  double rate = 0.0;
  positive_numbers(f, {{"swing_rate", &rate},
                       {"tail_radius", &x.tail_radius},
                       {"house_width", &x.house_width},
                       {"reach", &x.reach},
                       {"boom_width", &x.boom_width}});
  x.swing_rate = rate * kDegree;
  for (auto [key, dest] :
       {std::pair("dwell_dig", &x.dwell_dig), std::pair("dwell_dump", &x.dwell_dump)}) {
    if (const Field k = r_.child(f, key); k.present()) {
      if (auto v = r_.duration(k)) *dest = *v;
    }
  }
  if (rate > 0.0 && angles && dump != dig) {
    const double period = 2.0 * std::abs(dump - dig) / rate + x.dwell_dig + x.dwell_dump;
    if (period < 1.0)
      r_.diags().error(f.node, f.path,
                       "one work cycle takes " + num(period) + " s: at least 1 s (section 14.3)");
  }
}

void ScenarioParser::crane(const Field& f, MachineEntry& m) {
  if (!r_.expect_map(f, "machines.*.crane")) return;
  planning::CraneSpec& c = m.tower;
  bool mast = false, pick = false, place = false;
  if (const Field b = r_.child(f, "mast"); r_.require(b)) {
    if (auto p = r_.point(b, &sc_.site)) {
      c.mast = *p;
      mast = true;
      check_in_free_space(b, *p, {});
    }
  }
  double slew = 0.0;
  positive_numbers(f, {{"jib", &c.jib},
                       {"slew_rate", &slew},
                       {"trolley_speed", &c.trolley_speed},
                       {"drop_radius", &c.drop_radius}});
  c.slew_rate = slew * kDegree;
  for (auto [key, dest, ok] :
       {std::tuple("pick", &c.pick, &pick), std::tuple("place", &c.place, &place)}) {
    const Field k = r_.child(f, key);
    if (!r_.require(k)) continue;
    auto p = r_.point(k, &sc_.site);
    if (!p) continue;
    *dest = *p;
    *ok = true;
    if (mast && c.jib > 0.0 &&
        ((*p - c.mast).norm() > c.jib || (*p - c.mast).norm() < 1e-9 * c.jib))
      r_.diags().error(k.node, k.path,
                       "the hook reaches from the mast out to the jib's length (" + num(c.jib) +
                           "): got " + num((*p - c.mast).norm()) + " from the mast");
  }
  if (pick && place && c.pick == c.place) {
    const Field k = r_.child(f, "place");
    r_.diags().error(k.node, k.path, "must differ from 'pick'");
  }
  for (auto [key, dest] :
       {std::pair("dwell_pick", &c.dwell_pick), std::pair("dwell_place", &c.dwell_place)}) {
    if (const Field k = r_.child(f, key); k.present()) {
      if (auto v = r_.duration(k)) *dest = *v;
    }
  }
  const Field load = r_.child(f, "load");
  if (!r_.require(load) || !r_.expect_map(load, "machines.*.crane.load")) return;
  const Field len = r_.child(load, "length"), rad = r_.child(load, "radius");
  if (len.present() == rad.present()) {
    r_.diags().error(load.node, load.path,
                     "give a box ('length' and 'width') or a disk ('radius')");
    return;
  }
  double half = 0.0;
  if (rad.present()) {
    positive_numbers(load, {{"radius", &c.load_radius}});
    half = c.load_radius;
  } else {
    positive_numbers(load, {{"length", &c.load_length}, {"width", &c.load_width}});
    half = std::hypot(0.5 * c.load_length, 0.5 * c.load_width);
  }
  if (c.drop_radius > 0.0 && half > 0.0 && c.drop_radius < half) {
    const Field d = r_.child(f, "drop_radius");
    r_.diags().error(d.node, d.path,
                     "the drop zone must cover the load: at least " + num(half) + " (got " +
                         num(c.drop_radius) + ")");
  }
}

}  // namespace sitesim::activities::detail
