// site.dxf: obstacles and named points from the drawing's outlines and texts,
// and the YAML entries that add to them (docs/scenario-format.md, section 4.1).
#include "dxf_drawing.h"
#include "scenario_parser.h"

#include <set>

namespace sitesim::activities::detail {
namespace {

std::set<std::string> layer_keys(const std::vector<std::pair<std::string, Field>>& layers) {
  std::set<std::string> keys;
  for (const auto& l : layers) keys.insert(dxf_layer_key(l.first));
  return keys;
}

struct DrawnObstacle {
  const DxfShape* shape;
  Polygon poly;
  double area;
  const DxfLabel* label = nullptr;
};

}  // namespace

void ScenarioParser::drawn_obstacles(const DrawnSite& s) {
  const std::set<std::string> keys = layer_keys(s.layers.obstacles);
  std::vector<DrawnObstacle> items;
  for (const DxfShape& shape : s.content.shapes) {
    if (!keys.count(dxf_layer_key(shape.layer))) continue;
    if (auto poly = drawn_polygon(s, shape))
      items.push_back({&shape, *poly, std::abs(planning::signed_area(*poly))});
  }
  for (const DxfLabel& label : s.content.labels) {
    if (!keys.count(dxf_layer_key(label.layer))) continue;
    DrawnObstacle* best = nullptr;  // the smallest outline of its layer around it
    for (DrawnObstacle& item : items) {
      if (dxf_layer_key(item.shape->layer) != dxf_layer_key(label.layer)) continue;
      if (planning::locate(label.at, item.poly) == planning::Side::outside) continue;
      if (!best || item.area < best->area) best = &item;
    }
    if (!best) {
      r_.diags().warning(s.dxf.node, s.dxf.path,
                         s.name + ": text '" + label.text + "' (" + label.ref.describe() +
                             ") lies inside no outline of its layer; it names nothing");
    } else if (best->label) {
      r_.diags().error(s.dxf.node, s.dxf.path,
                       s.name + ": " + best->shape->ref.describe() + " holds two names, '" +
                           best->label->text + "' (" + best->label->ref.describe() + ") and '" +
                           label.text + "' (" + label.ref.describe() + ")");
    } else {
      best->label = &label;
    }
  }
  for (DrawnObstacle& item : items)
    add_drawn_obstacle(s, item.label ? item.label->text : item.shape->ref.handle,
                       item.label ? item.label->ref : item.shape->ref, item.poly);
}

void ScenarioParser::add_drawn_obstacle(const DrawnSite& s, const std::string& id,
                                        const DxfRef& named_by, const Polygon& poly) {
  const std::string where = s.name + ": " + named_by.describe();
  if (std::string defect = id_defect(id); !defect.empty()) {
    r_.diags().error(s.dxf.node, s.dxf.path, where + ": obstacle name: " + defect);
    return;
  }
  if (!ids_["obstacle"].add(id)) {
    r_.diags().error(s.dxf.node, s.dxf.path,
                     where + ": duplicate obstacle id '" + id + "' (also " + drawn_[id] + ")");
    return;
  }
  drawn_[id] = named_by.describe();
  if (!inside_site(poly)) {
    r_.diags().error(s.dxf.node, s.dxf.path,
                     where + ": obstacle '" + id + "' is not inside the site boundary");
    return;
  }
  obstacle_index_.emplace(id, sc_.site.obstacles.size());
  sc_.site.obstacles.push_back({id, poly, true, mark_of(s.dxf.node)});
}

void ScenarioParser::drawn_points(const DrawnSite& s) {
  if (!s.layers.points) return;
  const std::string key = dxf_layer_key(s.layers.points->first);
  for (const DxfLabel& label : s.content.labels) {
    if (dxf_layer_key(label.layer) != key) continue;
    const std::string where = s.name + ": " + label.ref.describe();
    Vec2 at = label.at;
    if (!std::isfinite(at.x()) || !std::isfinite(at.y()) || std::abs(at.x()) > 1e12 ||
        std::abs(at.y()) > 1e12) {
      r_.diags().error(s.dxf.node, s.dxf.path,
                       where + ": point '" + label.text + "' lies beyond 1e12 (site units)");
      continue;
    }
    if (std::string defect = id_defect(label.text); !defect.empty()) {
      r_.diags().error(s.dxf.node, s.dxf.path, where + ": point name: " + defect);
      continue;
    }
    if (auto it = drawn_points_.find(label.text); it != drawn_points_.end()) {
      r_.diags().error(
          s.dxf.node, s.dxf.path,
          where + ": duplicate point name '" + label.text + "' (also " + it->second + ")");
      continue;
    }
    drawn_points_[label.text] = label.ref.describe();
    if (planning::locate(at, sc_.site.boundary) == planning::Side::outside) {
      r_.diags().error(s.dxf.node, s.dxf.path,
                       where + ": point '" + label.text + "' lies outside the site boundary");
      continue;
    }
    sc_.site.points.push_back({label.text, at});
  }
}

void ScenarioParser::drawn_ignored(const DrawnSite& s) {
  if (s.content.ignored.empty()) return;
  std::string list;
  for (std::size_t i = 0; i < s.content.ignored.size() && i < 3; ++i)
    list += (i ? ", " : "") + s.content.ignored[i].describe();
  if (s.content.ignored.size() > 3) list += ", ...";
  r_.diags().warning(s.dxf.node, s.dxf.path,
                     s.name + ": " + std::to_string(s.content.ignored.size()) +
                         " entities on the listed layers are not closed polylines, texts or blocks "
                         "and are ignored: " +
                         list);
}

// A YAML obstacle whose id is drawn may only add attributes to it.
bool ScenarioParser::drawn_obstacle_entry(const Field& of) {
  const Field id = r_.child(of, "id");
  if (!of.node.IsMap() || !id.node.IsScalar()) return false;
  const auto drawn = drawn_.find(id.node.Scalar());
  const auto index = obstacle_index_.find(id.node.Scalar());
  if (drawn == drawn_.end() || index == obstacle_index_.end()) return false;
  for (const char* shape : {"polygon", "rect"}) {
    if (const Field g = r_.child(of, shape); g.present())
      r_.diags().error(g.node, g.path,
                       "obstacle '" + id.node.Scalar() + "' is drawn (" + drawn->second +
                           "); its entry here may only add attributes ('initially'), not a shape");
  }
  if (!r_.expect_map(of, "site.obstacles.*")) return true;
  if (const Field ini = r_.child(of, "initially"); ini.present()) {
    if (auto v = r_.choice(ini, {"present", "absent"}))
      sc_.site.obstacles[index->second].initially_present = *v == "present";
  }
  return true;
}

}  // namespace sitesim::activities::detail
