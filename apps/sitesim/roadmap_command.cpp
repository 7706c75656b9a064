// sitesim roadmap FILE [--epoch N] [--from P --to Q] --json OUT.json [--svg OUT.svg]
// The GVD roadmap of a layout and, with --from/--to, the shortest path and
// alternatives (CLI_AND_OUTPUTS.md "roadmap --json"). The SVG is in the style of
// the paper's Figure 2: site, labelled obstacles, roadmap coloured by
// clearance, path and alternatives, named points, legend and scale bar.
#include "cli_util.h"
#include "command.h"

#include "sitesim/planning/path_search.h"
#include "sitesim/planning/roadmap.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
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
  return {{"length", p.length}, {"points", points_json(p.points)}, {"min_clearance", p.min_clearance},
          {"mean_clearance", p.mean_clearance}, {"connector_clearance", p.connector_clearance}};
}

// Minimal SVG writer: y axis flipped so that north is up.
struct Svg {
  double scale, height, pad = 40.0;
  Vec2 lo;
  std::ostringstream out;
  double x(const Vec2& p) const { return pad + (p.x() - lo.x()) * scale; }
  double y(const Vec2& p) const { return pad + height - (p.y() - lo.y()) * scale; }
  void polygon(const planning::Polygon& poly, const std::string& style) {
    out << "<polygon points=\"";
    for (const Vec2& p : poly) out << x(p) << ',' << y(p) << ' ';
    out << "\" style=\"" << style << "\"/>\n";
  }
  void polyline(const std::vector<Vec2>& pts, const std::string& style) {
    out << "<polyline fill=\"none\" points=\"";
    for (const Vec2& p : pts) out << x(p) << ',' << y(p) << ' ';
    out << "\" style=\"" << style << "\"/>\n";
  }
  void text(const Vec2& p, const std::string& s, int size = 12, const char* anchor = "middle") {
    out << "<text x=\"" << x(p) << "\" y=\"" << y(p) << "\" font-size=\"" << size << "\" text-anchor=\"" << anchor
        << "\" font-family=\"sans-serif\">" << s << "</text>\n";
  }
};

// Clearance colour ramp: red (0) -> yellow -> green (>= cmax).
std::string ramp(double c, double cmax) {
  const double t = std::clamp(c / std::max(cmax, 1e-9), 0.0, 1.0);
  const int r = static_cast<int>(255 * std::min(1.0, 2.0 * (1.0 - t)));
  const int g = static_cast<int>(200 * std::min(1.0, 2.0 * t));
  return "rgb(" + std::to_string(r) + "," + std::to_string(g) + ",0)";
}

std::string svg_text(const activities::Scenario& sc, const std::vector<planning::Polygon>& obstacles,
                     const std::vector<std::string>& names, const Roadmap& r, const std::vector<PathResult>& paths,
                     double min_clearance) {
  Vec2 lo = sc.site.boundary[0], hi = lo;
  for (const Vec2& p : sc.site.boundary) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  Svg s{700.0 / std::max(hi.x() - lo.x(), hi.y() - lo.y()), 0.0, 40.0, lo, {}};
  s.height = (hi.y() - lo.y()) * s.scale;
  const double w = (hi.x() - lo.x()) * s.scale + 2 * s.pad + 180, h = s.height + 2 * s.pad + 30;
  s.out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h << "\">\n"
        << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s.polygon(sc.site.boundary, "fill:#f7f7f2;stroke:black;stroke-width:2");
  double cmax = 0.0;
  for (const auto& e : r.edges()) cmax = std::max(cmax, e.clearance);
  for (const auto& e : r.edges()) {
    const bool usable = e.clearance >= min_clearance;
    s.polyline({r.vertices()[static_cast<std::size_t>(e.a)], r.vertices()[static_cast<std::size_t>(e.b)]},
               "stroke:" + ramp(e.clearance, cmax) + ";stroke-width:" + (usable ? "1.5" : "0.6") +
                   (usable ? "" : ";stroke-dasharray:2,2"));
  }
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    s.polygon(obstacles[i], "fill:#8a8a8a;stroke:#333;stroke-width:1");
    Vec2 c(0, 0);
    for (const Vec2& p : obstacles[i]) c += p;
    s.text(c / static_cast<double>(obstacles[i].size()), names[i], 12);
  }
  for (std::size_t i = paths.size(); i-- > 0;) {
    if (paths[i].status != planning::PathStatus::found) continue;
    s.polyline(paths[i].points, i == 0 ? "stroke:#d00000;stroke-width:3.5" : "stroke:#1f5fbf;stroke-width:2;stroke-dasharray:6,3;opacity:0.8");
  }
  for (const auto& p : sc.site.points) {
    s.out << "<circle cx=\"" << s.x(p.xy) << "\" cy=\"" << s.y(p.xy) << "\" r=\"4\" fill=\"black\"/>\n";
    s.text(p.xy + Vec2(0, 8.0 / s.scale), p.name, 14);
  }
  // Scale bar (a round length close to a fifth of the site) and legend.
  const double bar = std::pow(10.0, std::floor(std::log10((hi.x() - lo.x()) / 5))) * 2;
  const double bx = s.pad, by = s.pad + s.height + 20;
  s.out << "<line x1=\"" << bx << "\" y1=\"" << by << "\" x2=\"" << bx + bar * s.scale << "\" y2=\"" << by
        << "\" stroke=\"black\" stroke-width=\"3\"/>\n<text x=\"" << bx + bar * s.scale + 6 << "\" y=\"" << by + 4
        << "\" font-size=\"12\" font-family=\"sans-serif\">" << bar << " " << sc.length_unit << "</text>\n";
  const double lx = s.pad + (hi.x() - lo.x()) * s.scale + 20;
  auto legend = [&](int row, const std::string& style, const std::string& label) {
    const double ly = s.pad + 20.0 * row;
    s.out << "<line x1=\"" << lx << "\" y1=\"" << ly << "\" x2=\"" << lx + 30 << "\" y2=\"" << ly << "\" style=\""
          << style << "\"/>\n<text x=\"" << lx + 36 << "\" y=\"" << ly + 4
          << "\" font-size=\"12\" font-family=\"sans-serif\">" << label << "</text>\n";
  };
  legend(0, "stroke:#d00000;stroke-width:3.5", "shortest path");
  legend(1, "stroke:#1f5fbf;stroke-width:2;stroke-dasharray:6,3", "alternatives");
  legend(2, "stroke:" + ramp(0, 1) + ";stroke-width:1.5", "roadmap, clearance 0");
  legend(3, "stroke:" + ramp(1, 1) + ";stroke-width:1.5", "clearance " + std::to_string(static_cast<int>(cmax)));
  legend(4, "stroke:#888;stroke-width:0.6;stroke-dasharray:2,2", "too narrow for the worker");
  s.out << "</svg>\n";
  return s.out.str();
}

int run_roadmap(const std::vector<std::string>& argv) {
  const Args args(argv, {"epoch", "from", "to", "json", "svg"}, {"quiet"}, {{"-q", "--quiet"}});
  if (args.positional().size() != 1) throw UsageError("expects exactly one scenario file");
  const long long epoch = args.integer("epoch", 0, 0);
  const std::string json_path = args.required("json");
  if (args.value("from").has_value() != args.value("to").has_value())
    throw UsageError("--from and --to go together");
  const activities::Scenario sc = load_or_exit(args.positional()[0], args.flag("quiet"));
  if (epoch != 0) {
    std::cerr << "sitesim roadmap: --epoch " << epoch
              << ": only epoch 0 (the initial layout) is available here; later epochs come from `sitesim run`\n";
    return kExitBadInput;
  }
  std::vector<planning::Polygon> obstacles;
  std::vector<std::string> names;
  for (const auto& o : sc.site.obstacles) {
    if (!o.initially_present) continue;
    obstacles.push_back(o.polygon);
    names.push_back(o.id);
  }
  const Roadmap r = planning::build_roadmap(sc.site.boundary, obstacles,
                                            {sc.planning.sample_spacing, sc.planning.convexify});
  const double radius = sc.workers.empty() ? 0.0 : sc.workers.front().radius;
  const double min_clearance = radius + sc.planning.margin;
  nlohmann::json out{{"epoch", epoch}, {"vertices", points_json(r.vertices())}};
  out["edges"] = nlohmann::json::array();
  for (const auto& e : r.edges())
    out["edges"].push_back({{"a", e.a}, {"b", e.b}, {"length", e.length}, {"clearance", e.clearance}});
  std::vector<PathResult> paths;
  if (args.value("from")) {
    const planning::PathQuery q{parse_point(sc, *args.value("from"), "from"), parse_point(sc, *args.value("to"), "to"),
                                min_clearance};
    paths = planning::k_shortest_paths(r, q, std::max(1, sc.planning.alternatives));
    if (paths.front().status == planning::PathStatus::found) {
      out["path"] = path_json(paths.front());
      out["alternatives"] = nlohmann::json::array();
      for (std::size_t i = 1; i < paths.size(); ++i) out["alternatives"].push_back(path_json(paths[i]));
    } else {
      out["path"] = nullptr;
      out["status"] = planning::to_string(paths.front().status);
    }
  }
  write_file_atomic(json_path, out.dump(1) + "\n");
  if (auto svg = args.value("svg")) write_file_atomic(*svg, svg_text(sc, r.obstacles(), names, r, paths, min_clearance));
  std::cout << "roadmap: " << r.vertices().size() << " vertices, " << r.edges().size() << " edges";
  if (!paths.empty()) {
    std::cout << "; path " << planning::to_string(paths.front().status);
    if (paths.front().status == planning::PathStatus::found) std::cout << ", length " << paths.front().length;
  }
  std::cout << "\n";
  return kExitOk;
}

const CommandRegistrar registrar{
    {"roadmap", "sitesim roadmap FILE [--epoch N] [--from P --to Q] --json OUT.json [--svg OUT.svg]",
     "the GVD roadmap of a layout and, with --from/--to, the shortest path and alternatives", run_roadmap}};

}  // namespace
}  // namespace sitesim::cli
