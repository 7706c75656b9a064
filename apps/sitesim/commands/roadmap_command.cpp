// sitesim roadmap FILE [--epoch N [--replication R] [--seed S] | --list-epochs] [--from P --to Q] --json OUT.json [--svg OUT.svg]
// The GVD roadmap of a layout and, with --from/--to, the shortest path and
// alternatives (docs/cli.md). The SVG is in the style of
// the paper's Figure 2: site, labelled obstacles, roadmap coloured by
// clearance, path and alternatives, named points, legend and scale bar.
#include "cli_util.h"
#include "json_numbers.h"
#include "command.h"
#include "svg_writer.h"

#include "sitesim/activities/bodies.h"
#include "sitesim/activities/limits.h"
#include "sitesim/activities/runner.h"
#include "sitesim/planning/machine.h"
#include "sitesim/planning/path_search.h"
#include "sitesim/planning/roadmap.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

namespace sitesim::cli {
namespace {

using planning::PathResult;
using planning::Roadmap;
using planning::Vec2;

nlohmann::json points_json(const std::vector<Vec2>& pts) {
  nlohmann::json a = nlohmann::json::array();
  for (const Vec2& p : pts) a.push_back({p.x(), p.y()});
  return a;
}

nlohmann::json path_json(const PathResult& p) {
  return {{"length", p.length},
          {"points", points_json(p.points)},
          {"min_clearance", p.min_clearance},
          {"mean_clearance", p.mean_clearance},
          {"connector_clearance", p.connector_clearance}};
}

// The site's frame on the SVG writer (svg_writer.h): y axis flipped so that north is up.
struct Svg {
  double scale = 1.0, height = 0.0, pad = 40.0, top = 60.0;  // top: room for the title
  Vec2 lo{0, 0};
  SvgWriter out;
  double x(const Vec2& p) const { return pad + (p.x() - lo.x()) * scale; }
  double y(const Vec2& p) const { return top + height - (p.y() - lo.y()) * scale; }
  std::string points(const std::vector<Vec2>& pts) const {
    std::vector<std::array<double, 2>> px;
    for (const Vec2& p : pts) px.push_back({x(p), y(p)});
    return out.points(px);
  }
  void polygon(const planning::Polygon& poly, const std::string& style) {
    out.element("polygon", {{"points", points(poly)}, {"style", style}});
  }
  void polyline(const std::vector<Vec2>& pts, const std::string& style) {
    out.element("polyline", {{"fill", "none"}, {"points", points(pts)}, {"style", style}});
  }
  // Text at pixel position (px, py) with a white halo, readable over lines.
  void label(double px, double py, const std::string& s, int size, const char* anchor = "middle",
             const char* weight = "normal") {
    out.text({out.num("x", px),
              out.num("y", py),
              {"font-size", std::to_string(size)},
              {"text-anchor", anchor},
              {"font-weight", weight},
              {"font-family", "sans-serif"},
              {"style", "paint-order:stroke;stroke:white;stroke-width:3px"}},
             s);
  }
  void line(double x1, double y1, double x2, double y2, const std::string& style) {
    out.element("line", {out.num("x1", x1),
                         out.num("y1", y1),
                         out.num("x2", x2),
                         out.num("y2", y2),
                         {"style", style}});
  }
};

// Clearance colour ramp: red (0) -> yellow -> green (>= cmax).
std::string ramp(double c, double cmax) {
  const double t = std::clamp(c / std::max(cmax, 1e-9), 0.0, 1.0);
  const int r = static_cast<int>(255 * std::min(1.0, 2.0 * (1.0 - t)));
  const int g = static_cast<int>(200 * std::min(1.0, 2.0 * t));
  return "rgb(" + std::to_string(r) + "," + std::to_string(g) + ",0)";
}

const char* const kPathStyle = "stroke:#d00000;stroke-width:4;stroke-linejoin:round";
// Alternatives get distinct colours (they often share long stretches).
const char* const kAltColours[] = {"#1f5fbf", "#8e44ad", "#00838f", "#8d6e63", "#e67e22"};
std::string alt_style(std::size_t i) {
  return std::string("stroke:") + kAltColours[(i - 1) % 5] +
         ";stroke-width:2.5;stroke-dasharray:8,4;opacity:0.9";
}
const char* const kNarrowStyle = "stroke:#9a9a9a;stroke-width:0.8;stroke-dasharray:2,2";
// Where the equipment drives: wide translucent bands under the roadmap, so
// that they read as lanes, unlike the thin path and roadmap lines over them.
const char* const kEquipmentRouteStyle =
    "stroke:#f39c12;stroke-width:9;stroke-opacity:0.45;stroke-linecap:round;stroke-linejoin:round";
const char* const kFleetLegStyle =
    "stroke:#2980b9;stroke-width:9;stroke-opacity:0.35;stroke-linecap:round;stroke-linejoin:round";

std::string fmt(double v, int digits = 1) { return format_fixed(v, digits); }

// The roadmap coloured by clearance (under everything else); returns the largest clearance.
double draw_roadmap(Svg& s, const Roadmap& r, double min_clearance) {
  double cmax = 0.0;
  for (const auto& e : r.edges()) cmax = std::max(cmax, e.clearance);
  for (const auto& e : r.edges()) {
    const std::vector<Vec2> seg{r.vertices()[static_cast<std::size_t>(e.a)],
                                r.vertices()[static_cast<std::size_t>(e.b)]};
    s.polyline(seg, e.clearance >= min_clearance
                        ? "stroke:" + ramp(e.clearance, cmax) + ";stroke-width:2"
                        : std::string(kNarrowStyle));
  }
  return cmax;
}

// Equipment routes (closed for `loop`) and fleet travel legs, as written in the scenario.
void draw_routes(Svg& s, const activities::Scenario& sc) {
  s.out.open("g", {{"id", "routes"}});
  for (const auto& e : sc.equipment) {
    std::vector<Vec2> route = e.route;
    if (e.pattern == activities::Pattern::loop) route.push_back(route.front());
    s.polyline(route, kEquipmentRouteStyle);
  }
  for (const auto& f : sc.fleets)
    for (const auto& step : f.cycle)
      if (step.kind == activities::CycleStep::Kind::travel) s.polyline(step.route, kFleetLegStyle);
  s.out.close("g");
}

// Machines (docs/scenario-format.md section 5.2) as the routes are drawn:
// where they reach, under the roadmap. An excavator's boom and tail swing
// sectors (where its parts reach at every angle between dig and dump), the
// parts at dig (Machine::pose), its base; a tower crane's jib circle,
// the band its drop zone sweeps while the load is carried (one lifted travel
// sampled from Machine::pose), the load at pick, its mast.
const char* const kSwingZoneStyle =
    "fill:#f2b705;fill-opacity:0.22;stroke:#b58900;stroke-width:1;stroke-dasharray:5,3";
const char* const kDropBandStyle =
    "stroke:#d62c2c;stroke-opacity:0.22;stroke-linecap:round;stroke-linejoin:round";
const char* const kPartStyle = "fill:#f2b705;fill-opacity:0.85;stroke:#3b2a00;stroke-width:1";

std::shared_ptr<const planning::Machine> scenario_machine(const activities::MachineEntry& m) {
  const planning::CycleSchedule once{0.0, std::nullopt, {}};
  return m.crane ? std::make_shared<const planning::Machine>(m.tower, once, m.slice_bound)
                 : std::make_shared<const planning::Machine>(m.excavator, once, m.slice_bound);
}

// The part's outline in pose p: a disk, or its core rectangle (machine boxes have no rounding).
void draw_part(Svg& s, const planning::PartPose& p, const std::string& style) {
  if (p.ha == 0.0 && p.hb == 0.0) {
    s.out.element("circle", {s.out.num("cx", s.x(p.centre)),
                             s.out.num("cy", s.y(p.centre)),
                             s.out.num("r", p.radius * s.scale),
                             {"style", style}});
    return;
  }
  const Vec2 n(-p.heading.y(), p.heading.x());
  planning::Polygon box;
  for (const auto& [a, b] :
       {std::pair(1, 1), std::pair(-1, 1), std::pair(-1, -1), std::pair(1, -1)})
    box.push_back(p.centre + p.heading * (a * p.ha) + n * (b * p.hb));
  s.polygon(box, style);
}

// The sector about `c` of radius r from angle a0 to a1 (rad, either sense).
planning::Polygon sector(const Vec2& c, double r, double a0, double a1) {
  planning::Polygon out{c};
  const int n = std::max(8, static_cast<int>(std::ceil(std::abs(a1 - a0) / 0.05)));
  for (int i = 0; i <= n; ++i) {
    const double a = a0 + (a1 - a0) * i / n;
    out.push_back(c + Vec2(std::cos(a), std::sin(a)) * r);
  }
  return out;
}

void draw_machines(Svg& s, const activities::Scenario& sc) {
  if (sc.machines.empty()) return;
  s.out.open("g", {{"id", "machines"}});
  constexpr double kPi = 3.14159265358979323846;
  for (const auto& entry : sc.machines) {
    const auto m = scenario_machine(entry);
    const Vec2 c = m->pivot();
    if (!entry.crane) {
      const auto& e = entry.excavator;
      s.polygon(sector(c, m->extent(planning::MachinePart::boom), e.dig, e.dump), kSwingZoneStyle);
      s.polygon(sector(c, m->extent(planning::MachinePart::tail), e.dig + kPi, e.dump + kPi),
                kSwingZoneStyle);
      for (const auto part : m->parts())
        draw_part(s, *m->pose(part, -1.0), kPartStyle);  // at rest: at dig
    } else {
      s.out.element("circle",
                    {s.out.num("cx", s.x(c)),
                     s.out.num("cy", s.y(c)),
                     s.out.num("r", entry.tower.jib * s.scale),
                     {"style", "fill:none;stroke:#3b2a00;stroke-width:1;stroke-dasharray:2,4"}});
      // One lifted travel: the loaded interval of the first cycle.
      std::vector<Vec2> path;
      std::optional<double> lifted;
      const auto knots = m->motion_knots(0.0, m->period());
      for (std::size_t k = 0; k + 1 < knots.size(); ++k) {
        if (!knots[k].loaded) continue;
        if (!lifted) lifted = knots[k].t + 1e-9;
        for (int i = 0; i <= 32; ++i) {
          const double t =
              knots[k].t + (knots[k + 1].t - knots[k].t) * (i == 32 ? 1.0 - 1e-9 : i / 32.0);
          if (const auto p = m->pose(planning::MachinePart::load, t)) path.push_back(p->centre);
        }
      }
      s.polyline(path, std::string(kDropBandStyle) +
                           ";stroke-width:" + fmt(2 * entry.tower.drop_radius * s.scale, 1));
      s.polyline(path, "stroke:#6d4c41;stroke-width:1.5;stroke-dasharray:6,3");
      // The jib at pick, with the load on the hook as it is lifted.
      const Vec2 to_pick = entry.tower.pick - c;
      const Vec2 tip =
          c + (to_pick.norm() > 0.0 ? to_pick.normalized() : Vec2(1.0, 0.0)) * entry.tower.jib;
      s.line(s.x(c), s.y(c), s.x(tip), s.y(tip), "stroke:#3b2a00;stroke-width:2");
      if (lifted)
        if (const auto p = m->pose(planning::MachinePart::load, *lifted))
          draw_part(s, *p, "fill:#6d4c41;fill-opacity:0.85;stroke:#3b2a00;stroke-width:1");
    }
    const double px = s.x(c), py = s.y(c);
    s.out.element("rect", {s.out.num("x", px - 4),
                           s.out.num("y", py - 4),
                           {"width", "8"},
                           {"height", "8"},
                           {"fill", "#3b2a00"}});
    s.label(px + 7, py + 16, entry.id, 12, "start");
  }
  s.out.close("g");
}

// "a, b, c" or "a, b, c and 4 more": legend text stays one line.
std::string id_list(const std::vector<std::string>& ids) {
  std::string out;
  for (std::size_t i = 0; i < ids.size() && i < 3; ++i) out += (i ? ", " : "") + ids[i];
  if (ids.size() > 3) out += " and " + std::to_string(ids.size() - 3) + " more";
  return out;
}

// Ids in white inside obstacles large enough for them, else in dark text just
// above (below when the obstacle touches the site's top).
// True when a named point's label would land on a label centred at pixel (px, py).
bool near_point_label(const Svg& s, const activities::Scenario& sc, double px, double py,
                      double half_width) {
  return std::any_of(sc.site.points.begin(), sc.site.points.end(), [&](const auto& p) {
    return std::abs(s.x(p.xy) + 15 - px) < half_width + 20 && std::abs(s.y(p.xy) - 7 - py) < 18;
  });
}

void draw_obstacles(Svg& s, const activities::Scenario& sc,
                    const std::vector<planning::Polygon>& obstacles,
                    const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    s.polygon(obstacles[i], "fill:#8a8a8a;stroke:#333;stroke-width:1");
    Vec2 c(0, 0), lo = obstacles[i].front(), hi = lo;
    for (const Vec2& p : obstacles[i]) {
      c += p;
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    c /= static_cast<double>(obstacles[i].size());
    // Approximate sans-serif advance: 0.53 em per character.
    const double w_px = (hi.x() - lo.x()) * s.scale, h_px = (hi.y() - lo.y()) * s.scale;
    const double chars = static_cast<double>(names[i].size());
    const int size = 0.53 * 12 * chars + 6 <= w_px ? 12 : 10;
    const double text_w = 0.53 * size * chars;
    if (text_w + 4 <= w_px && h_px >= size + 6.0 &&
        !near_point_label(s, sc, s.x(c), s.y(c), text_w / 2)) {
      s.out.text({s.out.num("x", s.x(c)),
                  s.out.num("y", s.y(c) + size / 3.0),
                  {"font-size", std::to_string(size)},
                  {"text-anchor", "middle"},
                  {"font-family", "sans-serif"},
                  {"fill", "white"}},
                 names[i]);
    } else if (s.y(hi) - 18.0 > s.top) {  // room above, inside the site
      s.label(s.x(c), s.y(hi) - 5, names[i], 12);
    } else {
      s.label(s.x(c), s.y(lo) + 15, names[i], 12);
    }
  }
}

// Paths (alternatives first, so the shortest is on top) and named points.
void draw_paths_and_points(Svg& s, const activities::Scenario& sc,
                           const std::vector<PathResult>& paths) {
  for (std::size_t i = paths.size(); i-- > 0;) {
    if (paths[i].status != planning::PathStatus::found) continue;
    s.polyline(paths[i].points, i == 0 ? std::string(kPathStyle) : alt_style(i));
  }
  for (const auto& p : sc.site.points) {
    s.out.element("circle", {s.out.num("cx", s.x(p.xy)),
                             s.out.num("cy", s.y(p.xy)),
                             {"r", "4.5"},
                             {"fill", "black"},
                             {"stroke", "white"},
                             {"stroke-width", "1.5"}});
    s.label(s.x(p.xy) + 7, s.y(p.xy) - 7, p.name, 15, "start", "bold");
  }
}

// Scale bar: a round length close to a fifth of the site, with end ticks.
void draw_scale_bar(Svg& s, double site_width, const std::string& unit) {
  const double bar = std::pow(10.0, std::floor(std::log10(site_width / 5))) * 2;
  const double bx = s.pad, by = s.top + s.height + 25, bw = bar * s.scale;
  s.out.open("g", {{"id", "scale-bar"}});
  s.line(bx, by, bx + bw, by, "stroke:black;stroke-width:3");
  for (const double tx : {bx, bx + bw})
    s.line(tx, by - 6, tx, by + 6, "stroke:black;stroke-width:2");
  s.label(bx + bw + 8, by + 5, fmt(bar, bar < 1 ? 2 : 0) + " " + unit, 13, "start");
  s.out.close("g");
}

void draw_legend(Svg& s, const activities::Scenario& sc, double lx,
                 const std::vector<PathResult>& paths, double cmax, double min_clearance,
                 const std::string& unit) {
  int row = 0;
  auto entry = [&](const std::string& style, const std::string& text) {
    const double ly = s.top + 22.0 * row++;
    s.line(lx, ly, lx + 32, ly, style);
    s.label(lx + 40, ly + 4, text, 12, "start");
  };
  s.out.open("g", {{"id", "legend"}});
  if (!paths.empty() && paths.front().status == planning::PathStatus::found)
    entry(kPathStyle, "shortest path, " + fmt(paths.front().length) + " " + unit);
  for (std::size_t i = 1; i < paths.size(); ++i)
    entry(alt_style(i),
          "alternative " + std::to_string(i + 1) + ", " + fmt(paths[i].length) + " " + unit);
  if (!paths.empty() && paths.front().status != planning::PathStatus::found)
    entry("stroke:none", "no path: " + planning::to_string(paths.front().status));
  entry("stroke:" + ramp(0, 1) + ";stroke-width:2", "roadmap, clearance 0 " + unit);
  entry("stroke:" + ramp(0.5, 1) + ";stroke-width:2",
        "roadmap, clearance " + fmt(cmax / 2) + " " + unit);
  entry("stroke:" + ramp(1, 1) + ";stroke-width:2", "roadmap, clearance " + fmt(cmax) + " " + unit);
  entry(kNarrowStyle, "clearance < " + fmt(min_clearance, 2) + " " + unit + ": too narrow");
  std::vector<std::string> equipment, fleets;
  for (const auto& e : sc.equipment) equipment.push_back(e.id);
  for (const auto& f : sc.fleets)
    if (std::any_of(f.cycle.begin(), f.cycle.end(),
                    [](const auto& c) { return c.kind == activities::CycleStep::Kind::travel; }))
      fleets.push_back(f.id);
  if (!equipment.empty()) entry(kEquipmentRouteStyle, "equipment route: " + id_list(equipment));
  if (!fleets.empty()) entry(kFleetLegStyle, "fleet travel leg: " + id_list(fleets));
  std::vector<std::string> excavators, cranes;
  for (const auto& m : sc.machines) (m.crane ? cranes : excavators).push_back(m.id);
  if (!excavators.empty())
    entry("stroke:#f2b705;stroke-width:9;stroke-opacity:0.5",
          "excavator swing zone: " + id_list(excavators));
  if (!cranes.empty())
    entry(std::string(kDropBandStyle) + ";stroke-width:9",
          "crane drop zone while lifting: " + id_list(cranes));
  s.out.close("g");
}

// The site in the style of the paper's Figure 2: roadmap coloured by
// clearance, obstacles with their ids, path and alternatives, named points,
// equipment routes and fleet travel legs as bands under the roadmap, title,
// legend and scale bar.
std::string svg_text(const activities::Scenario& sc,
                     const std::vector<planning::Polygon>& obstacles,
                     const std::vector<std::string>& names, const Roadmap& r,
                     const std::vector<PathResult>& paths, double min_clearance,
                     const std::string& title) {
  Vec2 lo = sc.site.boundary[0], hi = lo;
  for (const Vec2& p : sc.site.boundary) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  Svg s;
  s.scale = 700.0 / std::max(hi.x() - lo.x(), hi.y() - lo.y());
  s.lo = lo;
  s.height = (hi.y() - lo.y()) * s.scale;
  const double w = (hi.x() - lo.x()) * s.scale + 2 * s.pad + 280, h = s.top + s.height + 60;
  s.out.open_svg({s.out.num("width", w), s.out.num("height", h)});
  s.out.element("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "white"}});
  s.label(s.pad, 30, title, 16, "start", "bold");
  s.polygon(sc.site.boundary, "fill:#f7f7f2;stroke:black;stroke-width:2");
  draw_routes(s, sc);
  draw_machines(s, sc);
  const double cmax = draw_roadmap(s, r, min_clearance);
  draw_obstacles(s, sc, obstacles, names);
  draw_paths_and_points(s, sc, paths);
  draw_scale_bar(s, hi.x() - lo.x(), sc.length_unit);
  draw_legend(s, sc, s.pad + (hi.x() - lo.x()) * s.scale + 25, paths, cmax, min_clearance,
              sc.length_unit);
  s.out.close("svg");
  return s.out.str();
}

// --- Which epoch (--epoch, --replication, --seed, --list-epochs) --------------
// The epochs of a run come from its schedule (replication R of seed S, as
// `sitesim plan` takes them); a scenario without layout changes needs no run.

struct EpochChoice {
  long long epoch = 0;
  bool list = false;
  int replication = 0;
  std::optional<std::uint64_t> seed;  ///< none: run.seed
};

EpochChoice epoch_choice(const Args& args) {
  EpochChoice c;
  c.epoch = args.integer("epoch", 0, 0);
  c.list = args.flag("list-epochs");
  if (args.value("seed")) c.seed = static_cast<std::uint64_t>(args.integer("seed", 0, 0));
  const long long replication = args.integer("replication", 0, 0);
  if (replication >= activities::limits::kMaxReplications)
    throw UsageError("--replication " + std::to_string(replication) +
                     ": replications are numbered 0.." +
                     std::to_string(activities::limits::kMaxReplications - 1));
  c.replication = static_cast<int>(replication);
  return c;
}

// One line per epoch: its number, start and the obstacles present.
std::string epoch_list(const activities::Scenario& sc,
                       const std::vector<activities::LayoutEpoch>& epochs) {
  std::ostringstream o;
  for (std::size_t i = 0; i < epochs.size(); ++i) {
    o << "epoch " << i << ": from t = " << epochs[i].start << " s, obstacles:";
    if (epochs[i].present.empty()) o << " none";
    for (std::size_t k = 0; k < epochs[i].present.size(); ++k)
      o << (k ? ", " : " ") << sc.site.obstacles[static_cast<std::size_t>(epochs[i].present[k])].id;
    o << "\n";
  }
  return o.str();
}

// The obstacles present in the chosen epoch (indices ascending); prints the
// list and returns nullopt for --list-epochs.
std::optional<std::vector<int>> epoch_layout(const activities::Scenario& sc, const EpochChoice& c) {
  // Without layout effects there is one epoch, the initial layout; with them
  // epoch 0 may already hold what activities change at t = 0 (one instant, one epoch).
  const bool changes = std::any_of(sc.activities.begin(), sc.activities.end(), [](const auto& a) {
    return !a.layout.empty() || !a.on_finish.empty();
  });
  if (c.epoch == 0 && !c.list && !changes) return activities::initial_layout(sc);
  const std::uint64_t seed = c.seed.value_or(sc.run.seed);
  const auto epochs = activities::layout_epochs(sc, seed, c.replication);
  const std::string run =
      "replication " + std::to_string(c.replication) + " (seed " + std::to_string(seed) + ")";
  if (c.list) {
    std::cout << "layout epochs of " << run << ":\n" << epoch_list(sc, epochs);
    return std::nullopt;
  }
  if (c.epoch >= static_cast<long long>(epochs.size()))
    throw UsageError("--epoch " + std::to_string(c.epoch) + ": " + run + " has epochs 0.." +
                     std::to_string(epochs.size() - 1) + ":\n" + epoch_list(sc, epochs));
  return epochs[static_cast<std::size_t>(c.epoch)].present;
}

// ---------------------------------------------------------------------------

int run_roadmap(const Args& args) {
  if (args.positional().size() != 1) throw UsageError("expects exactly one scenario file");
  const EpochChoice choice = epoch_choice(args);
  const std::string json_path = choice.list ? std::string() : args.required_output("json");
  const std::optional<std::string> svg_path = args.output("svg");
  if (args.value("from").has_value() != args.value("to").has_value())
    throw UsageError("--from and --to go together");
  const activities::Scenario sc = load_or_exit(args.positional()[0], args.flag("quiet"));
  const auto layout = epoch_layout(sc, choice);
  if (!layout) return kExitOk;  // --list-epochs
  const long long epoch = choice.epoch;
  std::vector<planning::Polygon> obstacles;
  std::vector<std::string> names;
  for (const int k : *layout) {
    obstacles.push_back(sc.site.obstacles[static_cast<std::size_t>(k)].polygon);
    names.push_back(sc.site.obstacles[static_cast<std::size_t>(k)].id);
  }
  const Roadmap r = planning::build_roadmap(sc.site.boundary, obstacles,
                                            {sc.planning.sample_spacing, sc.planning.convexify});
  const double radius = sc.workers.empty() ? 0.0 : sc.workers.front().radius;
  const double min_clearance = radius + sc.planning.margin;
  nlohmann::json out{{"epoch", epoch}, {"vertices", points_json(r.vertices())}};
  out["edges"] = nlohmann::json::array();
  for (const auto& e : r.edges())
    out["edges"].push_back(
        {{"a", e.a}, {"b", e.b}, {"length", e.length}, {"clearance", e.clearance}});
  std::vector<PathResult> paths;
  if (args.value("from")) {
    const planning::PathQuery q{parse_point(sc, *args.value("from"), "from"),
                                parse_point(sc, *args.value("to"), "to"), min_clearance};
    paths = planning::k_shortest_paths(r, q, std::max(1, sc.planning.alternatives));
    if (paths.front().status == planning::PathStatus::found) {
      out["path"] = path_json(paths.front());
      out["alternatives"] = nlohmann::json::array();
      for (std::size_t i = 1; i < paths.size(); ++i)
        out["alternatives"].push_back(path_json(paths[i]));
    } else {
      out["path"] = nullptr;
      out["alternatives"] = nlohmann::json::array();
      out["status"] = planning::to_string(paths.front().status);
    }
  }
  round_json_numbers(out);
  write_file_atomic(json_path, out.dump(1) + "\n");
  if (const auto& svg = svg_path) {
    std::string title = sc.name.empty() ? "roadmap" : sc.name;
    if (args.value("from")) title += ": " + *args.value("from") + " → " + *args.value("to");
    write_file_atomic(*svg, svg_text(sc, r.obstacles(), names, r, paths, min_clearance, title));
  }
  std::cout << "roadmap: " << r.vertices().size() << " vertices, " << r.edges().size() << " edges";
  if (!paths.empty()) {
    std::cout << "; path " << planning::to_string(paths.front().status);
    if (paths.front().status == planning::PathStatus::found)
      std::cout << ", length " << paths.front().length;
  }
  std::cout << "\n";
  return kExitOk;
}

}  // namespace

Command roadmap_command() {
  return {"roadmap",
          "sitesim roadmap FILE [--epoch N [--replication R] [--seed S] | --list-epochs] [--from P "
          "--to Q] "
          "--json OUT.json [--svg OUT.svg] [--quiet]",
          "the GVD roadmap of a layout and, with --from/--to, the shortest path and alternatives",
          "FILE",
          "the scenario file (YAML)",
          {{"--epoch", "N",
            "layout epoch N of a run (epochs.csv's numbering; default 0, the layout at t = 0)"},
           {"--replication", "R", "the replication whose epochs --epoch counts (default 0)"},
           {"--seed", "S", "the run's seed (default run.seed)"},
           {"--list-epochs", "", "print the run's epochs with their start and obstacles, and stop"},
           {"--from", "P", "start of a path: a name from site.points or x,y (with --to)"},
           {"--to", "Q", "goal of the path: a name from site.points or x,y (with --from)"},
           {"--json", "OUT.json", "the roadmap as JSON (required; docs/roadmap.md)"},
           {"--svg", "OUT.svg", "also draw the site, the roadmap and the paths"},
           {"-q,--quiet", "", "do not print the loader's warnings"}},
          run_roadmap};
}
}  // namespace sitesim::cli
