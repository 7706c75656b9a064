// Walkway areas by Boost.Geometry: their union, and the length of a path
// inside it (the intersection of a linestring with a multipolygon).
#include "sitesim/planning/walkways.h"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/linestring.hpp>
#include <boost/geometry/geometries/multi_linestring.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

namespace sitesim::planning {

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint>;
using BMulti = bg::model::multi_polygon<BPolygon>;
using BLine = bg::model::linestring<BPoint>;

struct Walkways::Impl {
  BMulti area;
};

namespace {

BPolygon to_boost(const Polygon& p) {
  BPolygon out;
  for (const Vec2& v : p) out.outer().push_back({v.x(), v.y()});
  bg::correct(out);  // orientation and closing point
  return out;
}

}  // namespace

Walkways::Walkways(const std::vector<Polygon>& areas) {
  if (areas.empty()) return;
  auto impl = std::make_shared<Impl>();
  for (const Polygon& p : areas) {
    BMulti next;
    bg::union_(impl->area, to_boost(p), next);
    impl->area = std::move(next);
  }
  impl_ = std::move(impl);
}

double Walkways::off_length(const std::vector<Vec2>& polyline) const {
  BLine line;
  for (const Vec2& v : polyline) line.push_back({v.x(), v.y()});
  const double total = static_cast<double>(bg::length(line));
  if (!impl_ || polyline.size() < 2) return total;
  bg::model::multi_linestring<BLine> on;
  bg::intersection(line, impl_->area, on);
  return std::max(0.0, total - static_cast<double>(bg::length(on)));
}

std::vector<Polygon> walkway_outline(const std::vector<Vec2>& centreline, double width) {
  BLine line;
  for (const Vec2& v : centreline) line.push_back({v.x(), v.y()});
  BMulti out;
  bg::buffer(line, out, bg::strategy::buffer::distance_symmetric<double>(0.5 * width),
             bg::strategy::buffer::side_straight(), bg::strategy::buffer::join_miter(),
             bg::strategy::buffer::end_flat(), bg::strategy::buffer::point_square());
  std::vector<Polygon> polys;
  for (const BPolygon& p : out) {
    Polygon q;
    for (std::size_t i = 0; i + 1 < p.outer().size(); ++i)
      q.push_back({p.outer()[i].x(), p.outer()[i].y()});
    polys.push_back(std::move(q));
  }
  return polys;
}

}  // namespace sitesim::planning
