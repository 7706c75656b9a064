#include "geojson_writer.h"

#include "number_format.h"

#include "sitesim/planning/roadmap.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>

namespace sitesim::cli {
namespace {

using activities::Vec2;
using nlohmann::ordered_json;

// A number as the CSVs write it, read back: the property equals the cell.
double cell(double v) {
  const std::string s = format_number(v);
  double out = 0.0;
  std::from_chars(s.data(), s.data() + s.size(), out);
  return out;
}

ordered_json optional_cell(const std::optional<double>& v) {
  return v ? ordered_json(cell(*v)) : ordered_json(nullptr);
}

ordered_json position(const SiteProjection& proj, const Vec2& p) {
  const auto q = proj(p);
  return ordered_json::array({q[0], q[1]});
}

ordered_json line(const SiteProjection& proj, const std::vector<Vec2>& pts) {
  ordered_json c = ordered_json::array();
  for (const Vec2& p : pts) c.push_back(position(proj, p));
  return {{"type", "LineString"}, {"coordinates", c}};
}

// RFC 7946 3.1.6: a closed ring, the exterior counter-clockwise. The
// projection keeps orientation (a rotation, then an azimuthal projection),
// so the site-coordinate orientation decides.
ordered_json polygon(const SiteProjection& proj, const planning::Polygon& poly) {
  double area2 = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    area2 += a.x() * b.y() - b.x() * a.y();
  }
  std::vector<Vec2> ring(poly.begin(), poly.end());
  if (area2 < 0) std::reverse(ring.begin(), ring.end());
  ring.push_back(ring.front());
  ordered_json c = ordered_json::array();
  for (const Vec2& p : ring) c.push_back(position(proj, p));
  return {{"type", "Polygon"}, {"coordinates", ordered_json::array({c})}};
}

ordered_json feature(ordered_json geometry, ordered_json properties) {
  return {{"type", "Feature"},
          {"geometry", std::move(geometry)},
          {"properties", std::move(properties)}};
}

std::string header(const activities::Scenario& sc, const SiteProjection& proj, GeojsonMode mode) {
  ordered_json top{{"type", "FeatureCollection"}};
  if (proj.geographic()) {
    top["sitesim:crs"] = "WGS84 longitude, latitude in degrees (RFC 7946), to 1e-9 degree";
    top["sitesim:geo"] = {{"origin", {sc.site.geo->lat, sc.site.geo->lon}},
                          {"rotation", sc.site.geo->rotation},
                          {"projection", proj.pipeline()}};
  } else {
    top["sitesim:crs"] = "local site coordinates";  // not RFC 7946: no site.geo
    top["sitesim:length_unit"] = sc.length_unit;
  }
  top["sitesim:replications"] = mode == GeojsonMode::all ? "all" : "report";
  std::string text = top.dump();
  text.pop_back();  // the closing brace: the features follow
  return text + ",\n\"features\":[\n";
}

std::string ids_of(const activities::Scenario& sc, const std::vector<int>& present) {
  std::string ids;
  for (int i : present)
    ids += (ids.empty() ? "" : ";") + sc.site.obstacles[static_cast<std::size_t>(i)].id;
  return ids;
}

}  // namespace

const std::vector<std::string> kGeojsonFiles{"site.geojson", "paths.geojson", "conflicts.geojson"};

std::optional<GeojsonMode> parse_geojson_mode(const std::string& text) {
  if (text == "report") return GeojsonMode::report;
  if (text == "all") return GeojsonMode::all;
  if (text == "none") return GeojsonMode::none;
  return std::nullopt;
}

GeojsonStream::GeojsonStream(const activities::Scenario& sc, const std::string& dir,
                             GeojsonMode mode, int shown)
    : sc_(sc), mode_(mode), shown_(shown), proj_(sc.site.geo) {
  const std::string head = header(sc, proj_, mode);
  for (const auto& name : kGeojsonFiles)
    files_.push_back({StreamedFile(dir + "/" + name, head), true});
  // The parts of the site every replication shares.
  emit(0, feature(polygon(proj_, sc.site.boundary), {{"kind", "boundary"}}).dump());
  for (const auto& p : sc.site.points) {
    emit(0, feature({{"type", "Point"}, {"coordinates", position(proj_, p.xy)}},
                    {{"kind", "point"}, {"name", p.name}})
                .dump());
  }
  for (const auto& e : sc.equipment) {
    std::vector<Vec2> route = e.route;
    if (e.pattern == activities::Pattern::loop) route.push_back(route.front());
    emit(0, feature(line(proj_, route),
                    {{"kind", "route"}, {"id", e.id}, {"body", "equipment"}, {"leg", 0}})
                .dump());
  }
  for (const auto& f : sc.fleets) {
    int leg = 0;
    for (const auto& step : f.cycle) {
      if (step.kind != activities::CycleStep::Kind::travel) continue;
      emit(0, feature(line(proj_, step.route),
                      {{"kind", "route"}, {"id", f.id}, {"body", "fleet"}, {"leg", leg++}})
                  .dump());
    }
  }
}

void GeojsonStream::emit(std::size_t file, const std::string& json) {
  Collection& c = files_[file];
  c.file.write((c.empty ? "" : ",\n") + json);
  c.empty = false;
}

// The roadmap of a layout seen for the first time is written right away, so
// that no replication's features wait in memory (paper III.A: one GVD per layout).
int GeojsonStream::layout(const std::vector<int>& present) {
  std::vector<int> key = present;
  std::sort(key.begin(), key.end());
  if (auto it = layouts_.find(key); it != layouts_.end()) return it->second;
  const int id = static_cast<int>(layouts_.size());
  layouts_.emplace(key, id);
  std::vector<planning::Polygon> polys;
  for (int i : key) polys.push_back(sc_.site.obstacles[static_cast<std::size_t>(i)].polygon);
  const planning::Roadmap rm = planning::build_roadmap(
      sc_.site.boundary, polys, {sc_.planning.sample_spacing, sc_.planning.convexify});
  const std::string ids = ids_of(sc_, key);
  for (const auto& e : rm.edges()) {
    const std::vector<Vec2> seg{rm.vertices()[static_cast<std::size_t>(e.a)],
                                rm.vertices()[static_cast<std::size_t>(e.b)]};
    emit(0, feature(line(proj_, seg), {{"kind", "roadmap"},
                                       {"layout", id},
                                       {"obstacles", ids},
                                       {"a", e.a},
                                       {"b", e.b},
                                       {"length", cell(e.length)},
                                       {"clearance", cell(e.clearance)}})
                .dump());
  }
  return id;
}

void GeojsonStream::add(const activities::ReplicationResult& rep) {
  if (mode_ == GeojsonMode::none || (mode_ == GeojsonMode::report && rep.replication != shown_))
    return;
  const int r = rep.replication;
  for (std::size_t e = 0; e < rep.epochs.size(); ++e) {
    const auto& ep = rep.epochs[e];
    const int lay = layout(ep.present);
    // The last epoch lasts to the end of the schedule, as report.html draws it.
    const double end =
        e + 1 < rep.epochs.size() ? rep.epochs[e + 1].start : std::max(rep.makespan, ep.start);
    for (int i : ep.present) {
      const auto& o = sc_.site.obstacles[static_cast<std::size_t>(i)];
      emit(0, feature(polygon(proj_, o.polygon), {{"kind", "obstacle"},
                                                  {"id", o.id},
                                                  {"replication", r},
                                                  {"epoch", e},
                                                  {"start", cell(ep.start)},
                                                  {"end", cell(end)},
                                                  {"layout", lay}})
                  .dump());
    }
  }
  for (std::size_t i = 0; i < rep.trips.size(); ++i) {
    const auto& t = rep.trips[i];
    // The trips.csv row, in its column order, numbers as its cells.
    ordered_json p{{"replication", r},
                   {"trip", t.index},
                   {"worker", t.worker},
                   {"source", t.source},
                   {"activity", t.activity},
                   {"epoch", t.epoch},
                   {"depart", cell(t.depart)},
                   {"status", activities::to_string(t.status)},
                   {"reason", t.reason},
                   {"length", cell(t.length)},
                   {"arrive", cell(t.arrive)},
                   {"wait", cell(t.wait)},
                   {"naive_arrive", cell(t.naive_arrive)},
                   {"alternatives", t.alternatives},
                   {"naive_conflicts", t.naive_conflicts},
                   {"residual_conflicts", t.residual_conflicts},
                   {"exposure", cell(t.exposure)},
                   {"min_clearance", cell(t.min_clearance)},
                   {"shortest_length", cell(t.shortest_length)},
                   {"shortest_arrive", optional_cell(t.shortest_arrive)},
                   {"detour", cell(t.detour)}};
    // With a calendar, trips.csv's wall-clock columns too (null where its cell is empty).
    if (sc_.calendar) {
      p["depart_clock"] = sc_.calendar->wall_clock(t.depart);
      p["arrive_clock"] = t.status != planning::PlanStatus::unreachable
                              ? ordered_json(sc_.calendar->wall_clock(t.arrive))
                              : ordered_json(nullptr);
    }
    // The executed plan's knots (trajectories.csv): positions here, times beside.
    ordered_json geometry = nullptr;
    ordered_json times = ordered_json::array();
    if (i < rep.trajectories.size() && !rep.trajectories[i].knots.empty()) {
      const auto& knots = rep.trajectories[i].knots;
      std::vector<Vec2> pts;
      for (const auto& k : knots) {
        pts.push_back(k.p);
        times.push_back(cell(k.t));
      }
      geometry = pts.size() >= 2 ? line(proj_, pts)
                                 : ordered_json{{"type", "Point"},
                                                {"coordinates", position(proj_, pts.front())}};
    }
    p["knot_times"] = std::move(times);
    emit(1, feature(std::move(geometry), std::move(p)).dump());
  }
  for (const auto& c : rep.conflicts) {
    ordered_json p{{"replication", r},
                   {"trip", c.trip},
                   {"worker", c.worker},
                   {"body", c.body},
                   {"kind", c.residual ? "residual" : "naive"},
                   {"begin", cell(c.begin)},
                   {"end", cell(c.end)},
                   {"min_separation", cell(c.min_separation)},
                   {"x", cell(c.at.x())},
                   {"y", cell(c.at.y())},
                   {"ttc", optional_cell(c.ttc)},
                   {"pet", optional_cell(c.pet)},
                   {"part", c.part}};
    emit(2,
         feature({{"type", "Point"}, {"coordinates", position(proj_, c.at)}}, std::move(p)).dump());
  }
}

void GeojsonStream::finish() {
  for (auto& c : files_) {
    c.file.write("\n]}\n");
    c.file.commit();
  }
}

}  // namespace sitesim::cli
