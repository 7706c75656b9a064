// site: boundary, named points, obstacles.
#include "scenario_parser.h"

#include "sitesim/planning/walkways.h"

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <algorithm>
#include <iterator>
#include <unordered_set>

namespace sitesim::activities::detail {

void ScenarioParser::site(const Field& f) {
  if (!r_.require(f) || !r_.expect_map(f, "site")) return;
  if (r_.child(f, "dxf").present()) {
    drawn_site(f);  // the drawing first: YAML points and obstacles add to it
  } else {
    for (const char* key : {"layers", "scale"})
      if (const Field k = r_.child(f, key); k.present())
        r_.diags().error(k.node, k.path,
                         std::string("'") + key + "' belongs to a drawn site; it needs 'dxf'");
    const Field boundary = r_.child(f, "boundary");
    if (r_.require(boundary)) {
      if (auto poly = r_.polygon(boundary, nullptr)) sc_.site.boundary = *poly;
    }
  }
  if (const Field pts = r_.child(f, "points"); pts.present()) named_points(pts);
  if (const Field obs = r_.child(f, "obstacles"); obs.present()) obstacles(obs);
  check_obstacle_overlaps();
  if (const Field geo = r_.child(f, "geo"); geo.present()) site_geo(geo);
  if (const Field z = r_.child(f, "zones"); z.present()) speed_zones(z);
  if (const Field w = r_.child(f, "walkways"); w.present()) walkways(w);
  if (const Field rd = r_.child(f, "roads"); rd.present()) roads(rd);  // roads_reader.cpp
}

void ScenarioParser::speed_zones(const Field& f) {
  if (!r_.expect_sequence(f)) return;
  for (std::size_t i = 0; i < f.node.size(); ++i) {
    const Field zf = r_.item(f, i);
    if (!r_.expect_map(zf, "site.zones.*")) continue;
    SpeedLimitZone z;
    z.mark = mark_of(zf.node);
    const Field id = r_.child(zf, "id"), poly = r_.child(zf, "polygon");
    std::optional<std::string> idv = r_.require(id) ? r_.id(id) : std::nullopt;
    std::optional<Polygon> shape = r_.require(poly) ? r_.polygon(poly, &sc_.site) : std::nullopt;
    positive_numbers(zf, {{"speed_limit", &z.speed_limit}});
    if (!idv || !shape || !(z.speed_limit > 0.0)) continue;
    if (!ids_["zone"].add(*idv)) {
      r_.diags().error(id.node, id.path, "duplicate zone id '" + *idv + "'");
      continue;
    }
    z.id = *idv;
    z.polygon = *shape;
    sc_.site.zones.push_back(std::move(z));
  }
}

bool ScenarioParser::inside_site(const Polygon& poly) {
  // Inside the (simply connected) site exactly when every edge is: O(edges log n)
  // with the boundary's index, however many vertices the boundary has.
  const auto edges = planning::edges(poly);
  return sc_.site.boundary.empty() ||
         std::all_of(edges.begin(), edges.end(),
                     [&](const planning::Segment& e) { return boundary_shape().covers(e); });
}

void ScenarioParser::named_points(const Field& f) {
  if (!f.node.IsMap()) {
    r_.diags().error(f.node, f.path, "expected a map of name: [x, y], found " + describe(f.node));
    return;
  }
  std::unordered_set<std::string> names;
  for (const auto& kv : f.node) {
    const std::string name = kv.first.IsScalar() ? kv.first.Scalar() : "";
    const Field pf{kv.second, f.path + "." + name, f.node};
    if (name.empty()) {
      r_.diags().error(kv.first, f.path, "expected a point name, found " + describe(kv.first));
      continue;
    }
    if (!r_.check_id(kv.first, pf.path, name)) continue;
    auto p = r_.point(pf, nullptr);
    if (!p) continue;
    if (!names.insert(name).second) {
      r_.diags().error(kv.first, pf.path, "duplicate point name '" + name + "'");
      continue;
    }
    if (auto drawn = drawn_points_.find(name); drawn != drawn_points_.end()) {
      const NamedPoint* same = sc_.site.point(name);
      if (!same || !(same->xy == *p))  // the same place again adds nothing; another is a conflict
        r_.diags().error(kv.first, pf.path,
                         "point '" + name + "' is drawn (" + drawn->second + ") at another place");
      continue;
    }
    if (!sc_.site.boundary.empty() && boundary_shape().locate(*p) == planning::Side::outside) {
      r_.diags().error(kv.second, pf.path, "point lies outside the site boundary");
    }
    sc_.site.points.push_back({name, *p});
  }
}

void ScenarioParser::obstacles(const Field& f) {
  if (!r_.expect_sequence(f)) return;
  for (std::size_t i = 0; i < f.node.size(); ++i) {
    const Field of = r_.item(f, i);
    if (drawn_obstacle_entry(of)) continue;
    auto o = obstacle(of);
    if (!o) continue;
    if (!ids_["obstacle"].add(o->id)) {
      r_.diags().error(r_.child(of, "id").node, of.path + ".id",
                       "duplicate obstacle id '" + o->id + "'");
      continue;
    }
    obstacle_index_.emplace(o->id, sc_.site.obstacles.size());
    sc_.site.obstacles.push_back(std::move(*o));
  }
}

// Walkways and crossings: areas the roadmap search prefers (planning.off_walkway_factor).
void ScenarioParser::walkways(const Field& f) {
  if (!r_.expect_sequence(f)) return;
  for (std::size_t i = 0; i < f.node.size(); ++i) {
    const Field wf = r_.item(f, i);
    if (!r_.expect_map(wf, "site.walkways.*")) continue;
    Walkway w;
    w.mark = mark_of(wf.node);
    const Field id = r_.child(wf, "id");
    std::optional<std::string> idv = r_.require(id) ? r_.id(id) : std::nullopt;
    if (idv && !ids_["walkway"].add(*idv)) {
      r_.diags().error(id.node, id.path, "duplicate walkway id '" + *idv + "'");
      idv.reset();
    }
    const Field poly = r_.child(wf, "polygon"), line = r_.child(wf, "polyline"),
                width = r_.child(wf, "width");
    if (poly.present() == line.present()) {
      r_.diags().error(wf.node, wf.path,
                       "a walkway needs exactly one of 'polygon' or 'polyline' (with 'width')");
      continue;
    }
    if (poly.present()) {
      if (width.present()) {
        r_.diags().error(width.node, width.path,
                         "'width' goes with 'polyline', not with 'polygon'");
        continue;
      }
      auto p = r_.polygon(poly, &sc_.site);
      if (!p) continue;
      if (!inside_site(*p)) {
        r_.diags().error(poly.node, poly.path, "the walkway is not inside the site boundary");
        continue;
      }
      w.area.push_back(*p);
    } else {
      auto pts = route(line);
      if (!r_.require(width)) continue;
      auto wv = r_.number(width);
      if (!pts || !wv || !r_.positive(width, *wv)) continue;
      w.area = planning::walkway_outline(
          *pts, *wv);  // may reach past the boundary: only its part on site matters
    }
    if (idv) {
      w.id = *idv;
      sc_.site.walkways.push_back(std::move(w));
    }
  }
}

std::optional<Obstacle> ScenarioParser::obstacle(const Field& f) {
  if (!r_.expect_map(f, "site.obstacles.*")) return std::nullopt;
  Obstacle o;
  o.mark = mark_of(f.node);
  const Field id = r_.child(f, "id");
  std::optional<std::string> idv = r_.require(id) ? r_.id(id) : std::nullopt;
  const Field poly = r_.child(f, "polygon");
  const Field rect = r_.child(f, "rect");
  std::optional<Polygon> shape;
  if (poly.present() == rect.present()) {
    r_.diags().error(f.node, f.path, "needs exactly one of 'polygon' or 'rect'");
  } else if (poly.present()) {
    shape = r_.polygon(poly, &sc_.site);
  } else if (r_.expect_map(rect, "site.obstacles.*.rect")) {
    const Field lo = r_.child(rect, "min");
    const Field hi = r_.child(rect, "max");
    auto a = r_.require(lo) ? r_.point(lo, &sc_.site) : std::nullopt;
    auto b = r_.require(hi) ? r_.point(hi, &sc_.site) : std::nullopt;
    if (a && b) {
      if (a->x() < b->x() && a->y() < b->y()) {
        shape = Polygon{*a, {b->x(), a->y()}, *b, {a->x(), b->y()}};
      } else {
        r_.diags().error(rect.node, rect.path, "needs min < max in both x and y");
      }
    }
  }
  if (const Field ini = r_.child(f, "initially"); ini.present()) {
    if (auto v = r_.choice(ini, {"present", "absent"})) o.initially_present = *v == "present";
  }
  if (const Field who = r_.child(f, "for"); who.present()) {
    if (auto v = r_.choice(who, {"all", "workers"})) o.workers_only = *v == "workers";
  }
  if (!idv || !shape) return std::nullopt;
  o.id = *idv;
  o.polygon = *shape;
  if (!inside_site(o.polygon)) {
    r_.diags().error(f.node, f.path, "obstacle '" + o.id + "' is not inside the site boundary");
    return std::nullopt;
  }
  return o;
}

namespace {
constexpr std::size_t kMaxOverlapTests = 200000;  // about half a second of exact tests
}  // namespace

void ScenarioParser::check_obstacle_overlaps() {
  namespace bg = boost::geometry;
  namespace bgi = boost::geometry::index;
  using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;
  using BBox = bg::model::box<BPoint>;
  // Only obstacles present together from the start are compared: one that
  // an activity adds (a building on its excavation's footprint) may replace
  // another, and planning merges whatever overlaps at run time anyway.
  std::vector<std::pair<BBox, std::size_t>> boxes;
  for (std::size_t i = 0; i < sc_.site.obstacles.size(); ++i) {
    if (!sc_.site.obstacles[i].initially_present) continue;
    BBox b;
    bg::assign_inverse(b);
    for (const Vec2& p : sc_.site.obstacles[i].polygon) bg::expand(b, BPoint(p.x(), p.y()));
    boxes.emplace_back(b, i);
  }
  // Only obstacles whose boxes overlap are compared (an R-tree query each).
  // Overlaps are only a warning, so the exact tests are bounded too:
  // thousands of long slivers all overlap each other's boxes.
  const bgi::rtree<std::pair<BBox, std::size_t>, bgi::rstar<16>> tree(boxes.begin(), boxes.end());
  std::size_t budget = kMaxOverlapTests;
  std::vector<std::pair<BBox, std::size_t>> hits;
  for (const auto& [box, i] : boxes) {
    hits.clear();
    tree.query(bgi::intersects(box), std::back_inserter(hits));
    std::sort(hits.begin(), hits.end(),
              [](const auto& x, const auto& y) { return x.second < y.second; });
    for (const auto& hit : hits) {
      const std::size_t j = hit.second;
      if (j <= i) continue;
      if (budget-- == 0) {
        r_.diags().warning_at(
            {}, "site.obstacles",
            "stopped checking obstacles for overlaps after " + std::to_string(kMaxOverlapTests) +
                " pairs with overlapping bounding boxes (overlaps are merged for planning anyway)");
        return;
      }
      const auto& a = sc_.site.obstacles[i];
      const auto& b = sc_.site.obstacles[j];
      if (planning::interiors_overlap(a.polygon, b.polygon)) {
        r_.diags().warning_at(
            b.mark, "site.obstacles",
            "obstacles '" + a.id + "' and '" + b.id + "' overlap; they are merged for planning");
      }
    }
  }
}

namespace bg = boost::geometry;
using BoxPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using Box = bg::model::box<BoxPoint>;

struct ScenarioParser::ObstacleBoxes {
  bg::index::rtree<std::pair<Box, std::size_t>, bg::index::rstar<16>> tree;
};

ScenarioParser::ScenarioParser(Diagnostics& diags, Scenario& out) : r_(diags), sc_(out) {}
ScenarioParser::~ScenarioParser() = default;

std::vector<std::size_t> ScenarioParser::obstacles_near(const Vec2& lo, const Vec2& hi) {
  if (!obstacle_boxes_) {
    std::vector<std::pair<Box, std::size_t>> boxes;
    for (std::size_t k = 0; k < sc_.site.obstacles.size(); ++k) {
      Box b;
      bg::assign_inverse(b);
      for (const Vec2& v : sc_.site.obstacles[k].polygon) bg::expand(b, BoxPoint(v.x(), v.y()));
      boxes.emplace_back(b, k);
    }
    obstacle_boxes_ = std::make_unique<ObstacleBoxes>(ObstacleBoxes{{boxes.begin(), boxes.end()}});
  }
  std::vector<std::size_t> near;
  const Box query(BoxPoint(lo.x(), lo.y()), BoxPoint(hi.x(), hi.y()));
  for (auto it = obstacle_boxes_->tree.qbegin(bg::index::intersects(query));
       it != obstacle_boxes_->tree.qend(); ++it)
    near.push_back(it->second);
  std::sort(near.begin(), near.end());
  return near;
}

std::vector<std::size_t> ScenarioParser::present_near(const Vec2& lo, const Vec2& hi,
                                                      const std::vector<std::string>& extra,
                                                      bool equipment) {
  std::vector<std::size_t> near = obstacles_near(lo, hi);
  // Equipment drives through worker no-go areas (`for: workers`).
  if (equipment)
    std::erase_if(near, [&](std::size_t k) { return sc_.site.obstacles[k].workers_only; });
  // `extra` first, in its order, then the initial ones by index (message order).
  std::vector<std::size_t> out;
  for (const auto& id : extra)
    if (auto it = obstacle_index_.find(id);
        it != obstacle_index_.end() && std::binary_search(near.begin(), near.end(), it->second))
      out.push_back(it->second);
  for (std::size_t k : near)
    if (sc_.site.obstacles[k].initially_present) out.push_back(k);
  return out;
}

const planning::PolygonIndex& ScenarioParser::boundary_shape() {
  if (!boundary_shape_)
    boundary_shape_ = std::make_unique<planning::PolygonIndex>(sc_.site.boundary);
  return *boundary_shape_;
}

const planning::PolygonIndex& ScenarioParser::obstacle_shape(std::size_t k) {
  if (obstacle_shapes_.size() <= k) obstacle_shapes_.resize(sc_.site.obstacles.size());
  if (!obstacle_shapes_[k])
    obstacle_shapes_[k] = std::make_unique<planning::PolygonIndex>(sc_.site.obstacles[k].polygon);
  return *obstacle_shapes_[k];
}

bool ScenarioParser::known(const Field& f, const std::string& name, const IdList& defined,
                           const char* what) {
  if (defined.has(name)) return true;
  const std::vector<std::string>& ids = defined.names;
  std::string msg = std::string("unknown ") + what + " '" + name + "'";
  if (auto hint = r_.hint(name, ids); !hint.empty())
    msg += " (did you mean '" + hint + "'?)";
  else if (ids.empty())
    msg += std::string(" (none defined)");
  else if (ids.size() <= 8) {
    std::string list;
    for (const auto& id : ids) list += (list.empty() ? "" : ", ") + id;
    msg += " (known: " + list + ")";
  }
  r_.diags().error(f.node, f.path, msg);
  return false;
}

}  // namespace sitesim::activities::detail
