// site.dxf: the boundary, obstacles and named points drawn in a DXF file
// (docs/scenario-format.md, section 4.1).
#include "dxf_drawing.h"
#include "scenario_parser.h"

#include <cmath>
#include <filesystem>
#include <set>

namespace sitesim::activities::detail {
namespace {

// Metres per unit of $INSUNITS 1 to 21 (0 is "unitless").
double insunits_metres(int code) {
  static const double m[] = {0,
                             0.0254,
                             0.3048,
                             1609.344,
                             0.001,
                             0.01,
                             1,
                             1000,
                             2.54e-8,
                             2.54e-5,
                             0.9144,
                             1e-10,
                             1e-9,
                             1e-6,
                             0.1,
                             10,
                             100,
                             1e9,
                             1.495978707e11,
                             9.4607304725808e15,
                             3.0856775814913673e16,
                             1200.0 / 3937.0};
  return code >= 1 && code <= 21 ? m[code] : 0.0;
}

const char* insunits_name(int code) {
  static const char* const n[] = {
      "unitless",    "in",   "ft", "mi",          "mm",      "cm",          "m",  "km",
      "microinches", "mils", "yd", "angstroms",   "nm",      "um",          "dm", "dam",
      "hm",          "Gm",   "AU", "light years", "parsecs", "US survey ft"};
  return code >= 0 && code <= 21 ? n[code] : "unknown";
}

}  // namespace

// Metres per scenario length unit, 0 when the label is not a unit we know
// (also site.geo's conversion to metres, site_geo.cpp).
double label_metres(const std::string& label) {
  static const std::pair<const char*, double> units[] = {{"m", 1},
                                                         {"meter", 1},
                                                         {"meters", 1},
                                                         {"metre", 1},
                                                         {"metres", 1},
                                                         {"mm", 0.001},
                                                         {"cm", 0.01},
                                                         {"dm", 0.1},
                                                         {"km", 1000},
                                                         {"ft", 0.3048},
                                                         {"foot", 0.3048},
                                                         {"feet", 0.3048},
                                                         {"in", 0.0254},
                                                         {"inch", 0.0254},
                                                         {"yd", 0.9144},
                                                         {"mi", 1609.344},
                                                         {"us-ft", 1200.0 / 3937.0}};
  for (const auto& [name, metres] : units)
    if (label == name) return metres;
  return 0.0;
}

namespace {

// Coordinates nearer 0 than 1e-12 are rounding noise of the drawing (the
// YAML rule rejects them): 0. False when one is beyond 1e12 or not finite.
bool tidy(Vec2& p) {
  for (int k = 0; k < 2; ++k) {
    if (!std::isfinite(p[k]) || std::abs(p[k]) > 1e12) return false;
    if (std::abs(p[k]) < 1e-12) p[k] = 0.0;
  }
  return true;
}

}  // namespace

std::optional<ScenarioParser::DxfLayers> ScenarioParser::dxf_layers(const Field& f) {
  if (!r_.require(f) || !r_.expect_map(f, "site.layers")) return std::nullopt;
  DxfLayers l;
  bool ok = true;
  const Field b = r_.child(f, "boundary");
  if (auto v = r_.require(b) ? r_.string(b) : std::nullopt)
    l.boundary = {*v, b};
  else
    ok = false;
  if (const Field o = r_.child(f, "obstacles"); o.present()) {
    if (o.node.IsScalar()) {
      if (auto v = r_.string(o)) l.obstacles.push_back({*v, o});
    } else if (r_.expect_sequence(o)) {
      for (std::size_t i = 0; i < o.node.size(); ++i)
        if (auto v = r_.string(r_.item(o, i))) l.obstacles.push_back({*v, r_.item(o, i)});
    }
  }
  if (const Field p = r_.child(f, "points"); p.present()) {
    if (auto v = r_.string(p)) l.points = {{*v, p}};
  }
  // One role per layer: a text on it either names an obstacle or is a point.
  std::set<std::string> seen{dxf_layer_key(l.boundary.first)};
  const auto once = [&](const std::pair<std::string, Field>& layer) {
    if (seen.insert(dxf_layer_key(layer.first)).second) return;
    r_.diags().error(layer.second.node, layer.second.path,
                     "layer '" + layer.first + "' is listed twice (one role per layer)");
    ok = false;
  };
  for (const auto& o : l.obstacles) once(o);
  if (l.points) once(*l.points);
  return ok ? std::optional<DxfLayers>(l) : std::nullopt;
}

std::optional<double> ScenarioParser::dxf_scale(const Field& site, const Field& dxf,
                                                const DxfDrawing& d, const std::string& shown) {
  if (const Field s = r_.child(site, "scale"); s.present()) {
    auto v = r_.number(s);
    return v && r_.positive(s, *v) ? v : std::nullopt;
  }
  const int code = d.insunits.value_or(0);
  if (code == 0) {
    r_.diags().warning(dxf.node, dxf.path,
                       shown + " states no drawing units ($INSUNITS " +
                           (d.insunits ? std::string("0, unitless") : std::string("absent")) +
                           "): its coordinates are taken as " + sc_.length_unit +
                           "; give site.scale to say so");
    return 1.0;
  }
  const double from = insunits_metres(code), to = label_metres(sc_.length_unit);
  if (from == 0.0) {
    r_.diags().error(dxf.node, dxf.path,
                     shown + ": unknown drawing units $INSUNITS " + std::to_string(code) +
                         " (0 to 21 are defined); give site.scale");
    return std::nullopt;
  }
  if (to == 0.0) {
    r_.diags().error(dxf.node, dxf.path,
                     shown + " is drawn in " + insunits_name(code) + " ($INSUNITS " +
                         std::to_string(code) +
                         "), which cannot be converted to the scenario's length unit '" +
                         sc_.length_unit + "'; give site.scale (scenario units per drawing unit)");
    return std::nullopt;
  }
  return from / to;
}

bool ScenarioParser::dxf_layers_exist(const DxfLayers& l, const DxfDrawing& d,
                                      const std::string& shown) {
  std::set<std::string> have;
  std::vector<std::string> names = d.layers;
  for (const auto& n : d.layers) have.insert(dxf_layer_key(n));
  const auto note = [&](const DxfRef& r) {
    if (have.insert(dxf_layer_key(r.layer)).second) names.push_back(r.layer);
  };
  const auto note_all = [&](const DxfEntities& e) {
    for (const auto& x : e.polylines) note(x.ref);
    for (const auto& x : e.texts) note(x.ref);
    for (const auto& x : e.inserts) note(x.ref);
    for (const auto& x : e.others) note(x);
  };
  note_all(d.model);
  for (const auto& [name, block] : d.blocks) note_all(block.entities);
  std::vector<std::pair<std::string, Field>> all{l.boundary};
  all.insert(all.end(), l.obstacles.begin(), l.obstacles.end());
  if (l.points) all.push_back(*l.points);
  bool ok = true;
  for (const auto& [layer, field] : all) {
    if (have.count(dxf_layer_key(layer))) continue;
    std::string msg = "layer '" + layer + "' is not in " + shown;
    if (auto h = r_.hint(layer, names); !h.empty())
      msg += " (did you mean '" + h + "'?)";
    else if (names.size() <= 12) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      msg += " (its layers: " + (list.empty() ? std::string("none") : list) + ")";
    }
    r_.diags().error(field.node, field.path, msg);
    ok = false;
  }
  return ok;
}

void ScenarioParser::drawn_site(const Field& site) {
  const Field dxf = r_.child(site, "dxf");
  if (const Field b = r_.child(site, "boundary"); b.present())
    r_.diags().error(b.node, b.path,
                     "the boundary comes from site.dxf (layers.boundary); give one or the other");
  auto name = r_.string(dxf);
  auto layers = dxf_layers(r_.child(site, "layers"));
  if (!name || !layers) return;
  namespace fs = std::filesystem;
  const fs::path path =
      fs::path(*name).is_absolute() ? fs::path(*name) : fs::path(sc_.file).parent_path() / *name;
  std::string error;
  auto drawing = read_dxf(path.string(), error);
  if (!drawing) {
    r_.diags().error(dxf.node, dxf.path, *name + ": " + error);
    return;
  }
  sc_.inputs.push_back(path.string());
  auto scale = dxf_scale(site, dxf, *drawing, *name);
  if (!scale || !dxf_layers_exist(*layers, *drawing, *name)) return;
  std::vector<std::string> listed{layers->boundary.first};
  for (const auto& o : layers->obstacles) listed.push_back(o.first);
  if (layers->points) listed.push_back(layers->points->first);
  DxfContent content = explode_dxf(*drawing, listed, *scale);
  if (!content.error.empty()) {
    r_.diags().error(dxf.node, dxf.path, *name + ": " + content.error);
    return;
  }
  DrawnSite drawn{dxf, *name, *layers, std::move(content)};
  if (!drawn_boundary(drawn)) return;
  drawn_obstacles(drawn);
  drawn_points(drawn);
  drawn_ignored(drawn);
}

// A shape as a simple polygon, or an error naming its entity.
std::optional<Polygon> ScenarioParser::drawn_polygon(const DrawnSite& s, const DxfShape& shape) {
  const auto fail = [&](const std::string& why) {
    r_.diags().error(s.dxf.node, s.dxf.path, s.name + ": " + shape.ref.describe() + " " + why);
    return std::nullopt;
  };
  if (!shape.defect.empty()) return fail(shape.defect);
  Polygon poly;
  for (Vec2 p : shape.outline) {
    if (!tidy(p)) return fail("has a coordinate beyond 1e12 (site units, after scale)");
    if (poly.empty() || !(poly.back() == p))
      poly.push_back(p);  // CAD repeats vertices; they add nothing
  }
  while (poly.size() > 1 && poly.front() == poly.back()) poly.pop_back();
  if (poly.size() < 3) return fail("has fewer than 3 distinct vertices");
  if (auto defect = planning::simple_polygon_defect(poly))
    return fail("is not a simple polygon: it " + *defect);
  return poly;
}

bool ScenarioParser::drawn_boundary(const DrawnSite& s) {
  const std::string key = dxf_layer_key(s.layers.boundary.first);
  const DxfShape* found = nullptr;
  for (const DxfShape& shape : s.content.shapes) {
    if (dxf_layer_key(shape.layer) != key) continue;
    if (found) {
      r_.diags().error(s.layers.boundary.second.node, s.layers.boundary.second.path,
                       "layer '" + s.layers.boundary.first + "' of " + s.name +
                           " holds more than one outline (" + found->ref.describe() + " and " +
                           shape.ref.describe() + "); the boundary is one");
      return false;
    }
    found = &shape;
  }
  if (!found) {
    r_.diags().error(s.layers.boundary.second.node, s.layers.boundary.second.path,
                     "layer '" + s.layers.boundary.first + "' of " + s.name +
                         " holds no closed polyline for the boundary");
    return false;
  }
  auto poly = drawn_polygon(s, *found);
  if (!poly) return false;
  sc_.site.boundary = *poly;
  return true;
}

}  // namespace sitesim::activities::detail
