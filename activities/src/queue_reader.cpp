// resources.*.at / approach / spacing (queues in line) and the `offsite`
// cycle step (docs/scenario-format.md, "Queues in line" and "Off-site legs").
#include "resource_queue.h"
#include "scenario_parser.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace sitesim::activities::detail {
namespace {

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string xy(const Vec2& p) { return "(" + num(p.x()) + ", " + num(p.y()) + ")"; }

// The longest extent of a body along its heading: what one place must hold.
double footprint_length(const Fleet& f) {
  return f.footprint ? f.footprint->length : 2.0 * f.radius;
}

// The corners of a box footprint centred at c, heading h (unit).
Polygon box_at(const Vec2& c, const Vec2& h, double length, double width) {
  const Vec2 n(-h.y(), h.x());
  const double a = 0.5 * length, b = 0.5 * width;
  return {c + h * a + n * b, c - h * a + n * b, c - h * a - n * b, c + h * a - n * b};
}

}  // namespace

std::optional<QueuePlace> ScenarioParser::queue_place(const Field& rf, std::int64_t capacity) {
  const Field at = r_.child(rf, "at"), approach = r_.child(rf, "approach"),
              spacing = r_.child(rf, "spacing");
  if (!at.present() && !approach.present() && !spacing.present())
    return std::nullopt;  // units wait on one point
  // A place needs all three: where the unit is served, where the line runs, how far apart units stand.
  const bool given = r_.require(at) & r_.require(approach) & r_.require(spacing);
  if (!given) return std::nullopt;
  QueuePlace q;
  bool ok = true;
  if (auto p = r_.point(at, &sc_.site)) {
    q.at = *p;
    check_in_free_space(at, *p, {});
  } else {
    ok = false;
  }
  if (auto s = r_.quantity(spacing, Dimension::length); s && r_.positive(spacing, *s))
    q.spacing = *s;
  else
    ok = false;
  if (capacity != 1) {
    // One place to be served at: two units served at once would stand on each other.
    const Field c = r_.child(rf, "capacity");
    r_.diags().error(
        c.node, c.path,
        "a resource with a place ('at') serves one unit at a time: capacity must be 1");
    ok = false;
  }
  if (!r_.expect_sequence(approach, 1)) return std::nullopt;
  // Two numbers: [dx, dy] is a direction; otherwise a polyline of points.
  const auto is_number = [](const YAML::Node& n) {
    if (!n.IsScalar() || n.Scalar().empty()) return false;
    char* end = nullptr;
    (void)std::strtod(n.Scalar().c_str(), &end);
    return end == n.Scalar().c_str() + n.Scalar().size();
  };
  if (approach.node.size() == 2 && is_number(approach.node[0]) && is_number(approach.node[1])) {
    auto dx = r_.number(r_.item(approach, 0)), dy = r_.number(r_.item(approach, 1));
    if (!dx || !dy) return std::nullopt;
    const Vec2 d(*dx, *dy);
    if (!(d.norm() > 0.0)) {
      r_.diags().error(approach.node, approach.path, "the approach direction must not be [0, 0]");
      return std::nullopt;
    }
    q.direction = d.normalized();
    q.line = {q.at, q.at - *q.direction * q.spacing};  // lengthened once the fleets are known
  } else {
    q.line = {q.at};
    for (std::size_t i = 0; i < approach.node.size(); ++i) {
      auto p = r_.point(r_.item(approach, i), &sc_.site);
      if (!p) return std::nullopt;
      if (*p == q.line.back()) {
        r_.diags().error(
            approach.node[i], r_.item(approach, i).path,
            "the queue line repeats the point " + xy(*p) + " (the line starts at 'at')");
        return std::nullopt;
      }
      q.line.push_back(*p);
    }
  }
  if (!ok) return std::nullopt;
  return q;
}

std::optional<CycleStep> ScenarioParser::offsite_step(const Field& f) {
  if (!r_.expect_map(f, "fleets.*.cycle.*.offsite")) return std::nullopt;
  const Field dur = r_.child(f, "duration");
  auto d = r_.require(dur) ? r_.distribution(dur) : std::nullopt;
  if (!d) return std::nullopt;
  CycleStep step;
  step.kind = CycleStep::Kind::offsite;
  step.duration = *d;
  return step;
}

void ScenarioParser::check_queue_lines(const Field& top) {
  if (r_.diags().has_errors()) return;  // entries then line up with the file's items
  const Field resources = r_.child(top, "resources"), fleets = r_.child(top, "fleets");
  for (ResourceSpec& res : sc_.resources) {
    if (!res.place) continue;
    QueuePlace& q = *res.place;
    const Field rf = r_.child(resources, res.id.c_str());
    const Field approach = r_.child(rf, "approach"), spacing = r_.child(rf, "spacing");
    std::int64_t units = 0;
    for (std::size_t f = 0; f < sc_.fleets.size(); ++f) {
      const Fleet& fl = sc_.fleets[f];
      if (std::none_of(fl.cycle.begin(), fl.cycle.end(), [&](const CycleStep& s) {
            return s.kind == CycleStep::Kind::use && s.resource == res.id;
          }))
        continue;
      units += fl.count;
      const Field entry = r_.item(fleets, f);
      // The served unit must drive off the place for the next one to move up.
      for (std::size_t s = 0; s < fl.cycle.size(); ++s) {
        if (fl.cycle[s].kind != CycleStep::Kind::use || fl.cycle[s].resource != res.id) continue;
        if (fl.cycle[(s + 1) % fl.cycle.size()].kind == CycleStep::Kind::travel) continue;
        const Field step = r_.item(r_.child(entry, "cycle"), s);
        r_.diags().error(step.node, step.path,
                         "resource '" + res.id +
                             "' has a place ('at'): the step after its use must be a travel step "
                             "that drives the "
                             "unit off the place");
      }
      if (fl.breakdowns) {
        const Field bd = r_.child(entry, "breakdowns");
        r_.diags().error(bd.node, bd.path,
                         "fleet '" + fl.id + "' uses resource '" + res.id +
                             "', which has a place ('at'): units that break down cannot queue in "
                             "line (not supported)");
      }
      if (footprint_length(fl) > q.spacing) {
        r_.diags().error(spacing.node, spacing.path,
                         "spacing " + num(q.spacing) + " is shorter than fleet '" + fl.id + "' (" +
                             (fl.footprint ? "footprint length " : "diameter ") +
                             num(footprint_length(fl)) + "): units in line would overlap");
      }
    }
    if (units == 0) continue;
    // Every unit that uses the resource can be in line at once: one served, units - 1 behind it.
    const double needed = static_cast<double>(units - 1) * q.spacing;
    if (q.direction) {
      q.line = {q.at, q.at - *q.direction * std::max(needed, q.spacing)};
    } else if (queue_line_length(q) + 1e-9 < needed) {
      r_.diags().error(
          approach.node, approach.path,
          "the queue line is " + num(queue_line_length(q)) + " long: it holds " +
              std::to_string(
                  static_cast<std::int64_t>(std::floor(queue_line_length(q) / q.spacing + 1e-9)) +
                  1) +
              " units at spacing " + num(q.spacing) + ", but " + std::to_string(units) +
              " units use resource '" + res.id + "' (lengthen it to " + num(needed) + ")");
      continue;
    }
    // The places and the line between them: in the site, out of the initial
    // obstacles; two neighbours' footprints apart also where the line bends.
    const auto n = static_cast<std::size_t>(units);
    for (std::size_t k = 0; k + 1 < n; ++k) {
      // The move-up from place k + 1 to place k, against the site and the initial layout.
      const std::vector<Vec2> leg = queue_leg(q, k);
      const std::string between =
          "between queue places " + std::to_string(k) + " and " + std::to_string(k + 1);
      for (std::size_t j = 0; j + 1 < leg.size(); ++j) {
        const planning::Segment seg{leg[j], leg[j + 1]};
        if (!sc_.site.boundary.empty() && !boundary_shape().covers(seg))
          r_.diags().error(approach.node, approach.path,
                           "the queue line leaves the site " + between);
        for (const std::size_t o :
             present_near(leg[j].cwiseMin(leg[j + 1]), leg[j].cwiseMax(leg[j + 1]), {}))
          if (obstacle_shape(o).crosses_interior(seg))
            r_.diags().error(
                approach.node, approach.path,
                "the queue line crosses obstacle '" + sc_.site.obstacles[o].id + "' " + between);
      }
    }
    for (std::size_t k = 1; k < n; ++k) {
      const Vec2 p = queue_place_point(q, k);
      if (!sc_.site.boundary.empty() && boundary_shape().locate(p) == planning::Side::outside)
        r_.diags().error(
            approach.node, approach.path,
            "queue place " + std::to_string(k) + " " + xy(p) + " lies outside the site boundary");
      for (const std::size_t o : present_near(p, p, {}))
        if (obstacle_shape(o).locate(p) == planning::Side::inside)
          r_.diags().error(approach.node, approach.path,
                           "queue place " + std::to_string(k) + " " + xy(p) +
                               " lies inside obstacle '" + sc_.site.obstacles[o].id + "'");
    }
    for (std::size_t f = 0; f < sc_.fleets.size(); ++f) {
      const Fleet& fl = sc_.fleets[f];
      if (std::none_of(fl.cycle.begin(), fl.cycle.end(), [&](const CycleStep& s) {
            return s.kind == CycleStep::Kind::use && s.resource == res.id;
          }))
        continue;
      if (footprint_length(fl) > q.spacing) continue;  // already an error at `spacing`
      for (std::size_t k = 0; k + 1 < n; ++k) {
        const Vec2 a = queue_place_point(q, k), b = queue_place_point(q, k + 1);
        const bool overlap = fl.footprint ? planning::interiors_overlap(
                                                box_at(a, queue_place_heading(q, k),
                                                       fl.footprint->length, fl.footprint->width),
                                                box_at(b, queue_place_heading(q, k + 1),
                                                       fl.footprint->length, fl.footprint->width))
                                          : (a - b).norm() < 2.0 * fl.radius * (1.0 - 1e-12);
        if (overlap) {
          r_.diags().error(approach.node, approach.path,
                           "queue places " + std::to_string(k) + " " + xy(a) + " and " +
                               std::to_string(k + 1) + " " + xy(b) + " are too close for fleet '" +
                               fl.id +
                               "' where the line bends: use a larger spacing or a gentler bend");
          break;
        }
      }
    }
  }
}

}  // namespace sitesim::activities::detail
