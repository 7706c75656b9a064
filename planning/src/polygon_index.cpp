#include "sitesim/planning/polygon_index.h"

#include "segment_cuts.h"

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <boost/iterator/function_output_iterator.hpp>

#include <algorithm>
#include <array>
#include <vector>

namespace sitesim::planning {
namespace {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using BBox = bg::model::box<BPoint>;
using Item = std::pair<BBox, unsigned>;

BBox box(double x0, double y0, double x1, double y1) {
  return BBox(BPoint(std::min(x0, x1), std::min(y0, y1)),
              BPoint(std::max(x0, x1), std::max(y0, y1)));
}

}  // namespace

struct PolygonIndex::Impl {
  std::vector<Segment> edges;
  bgi::rtree<Item, bgi::rstar<16>> tree;
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;  ///< bounding box

  template <class F>
  void near(const BBox& b, F&& f) const {
    tree.query(bgi::intersects(b),
               boost::make_function_output_iterator([&](const Item& it) { f(edges[it.second]); }));
  }

  // Parity of the crossings of the shortest axis-parallel ray from p out of
  // the bounding box (p is farther than the tolerance from every edge).
  bool inside(const Vec2& p) const {
    const std::array<double, 4> reach{x1 - p.x(), p.x() - x0, y1 - p.y(), p.y() - y0};
    const int dir = static_cast<int>(std::min_element(reach.begin(), reach.end()) - reach.begin());
    const bool along_x = dir < 2;
    const BBox ray = dir == 0   ? box(p.x(), p.y(), x1, p.y())
                     : dir == 1 ? box(x0, p.y(), p.x(), p.y())
                     : dir == 2 ? box(p.x(), p.y(), p.x(), y1)
                                : box(p.x(), y0, p.x(), p.y());
    bool in = false;
    near(ray, [&](const Segment& e) {
      // u: the coordinate along the ray, v: across it (x-ray: u = x, v = y).
      const double av = along_x ? e.a.y() : e.a.x(), bv = along_x ? e.b.y() : e.b.x();
      const double au = along_x ? e.a.x() : e.a.y(), bu = along_x ? e.b.x() : e.b.y();
      const double pv = along_x ? p.y() : p.x(), pu = along_x ? p.x() : p.y();
      if ((av > pv) == (bv > pv)) return;
      const double cross_u = au + (pv - av) * (bu - au) / (bv - av);
      if (dir % 2 == 0 ? pu < cross_u : pu > cross_u) in = !in;
    });
    return in;
  }

  // Parameters in (0, 1) where s meets an edge near it (as crosses_interior).
  std::vector<double> cuts(const Segment& s) const {
    std::vector<double> out{0.0, 1.0};
    near(box(s.a.x(), s.a.y(), s.b.x(), s.b.y()),
         [&](const Segment& e) { detail::add_segment_cuts(s, e, out); });
    std::sort(out.begin(), out.end());
    return out;
  }
};

PolygonIndex::PolygonIndex(const Polygon& poly) : impl_(std::make_unique<Impl>()) {
  std::vector<Item> items;
  impl_->edges = edges(poly);
  for (unsigned i = 0; i < impl_->edges.size(); ++i) {
    const Segment& e = impl_->edges[i];
    items.emplace_back(box(e.a.x(), e.a.y(), e.b.x(), e.b.y()), i);
  }
  impl_->tree = decltype(impl_->tree)(items.begin(), items.end());  // packed (STR) construction
  if (!poly.empty()) {
    impl_->x0 = impl_->x1 = poly.front().x();
    impl_->y0 = impl_->y1 = poly.front().y();
  }
  for (const Vec2& p : poly) {
    impl_->x0 = std::min(impl_->x0, p.x());
    impl_->x1 = std::max(impl_->x1, p.x());
    impl_->y0 = std::min(impl_->y0, p.y());
    impl_->y1 = std::max(impl_->y1, p.y());
  }
}

PolygonIndex::~PolygonIndex() = default;
PolygonIndex::PolygonIndex(PolygonIndex&&) noexcept = default;
PolygonIndex& PolygonIndex::operator=(PolygonIndex&&) noexcept = default;

Side PolygonIndex::locate(const Vec2& p, double tol) const {
  bool on = false;
  impl_->near(box(p.x() - tol, p.y() - tol, p.x() + tol, p.y() + tol),
              [&](const Segment& e) { on = on || distance(p, e) <= tol; });
  if (on) return Side::boundary;
  if (p.x() < impl_->x0 || p.x() > impl_->x1 || p.y() < impl_->y0 || p.y() > impl_->y1)
    return Side::outside;
  return impl_->inside(p) ? Side::inside : Side::outside;
}

bool PolygonIndex::crosses_interior(const Segment& s) const {
  const Vec2 d = s.b - s.a;
  if (d.squaredNorm() == 0.0) return locate(s.a) == Side::inside;
  const std::vector<double> cuts = impl_->cuts(s);
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (cuts[i + 1] - cuts[i] <= 1e-12) continue;
    if (locate(s.a + 0.5 * (cuts[i] + cuts[i + 1]) * d, 1e-9) == Side::inside) return true;
  }
  return false;
}

bool PolygonIndex::covers(const Segment& s) const {
  if (locate(s.a) == Side::outside || locate(s.b) == Side::outside) return false;
  const Vec2 d = s.b - s.a;
  if (d.squaredNorm() == 0.0) return true;
  // Between two consecutive meetings with the boundary a piece is all inside or all outside.
  const std::vector<double> cuts = impl_->cuts(s);
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (cuts[i + 1] - cuts[i] <= 1e-12) continue;
    if (locate(s.a + 0.5 * (cuts[i] + cuts[i + 1]) * d, 1e-9) == Side::outside) return false;
  }
  return true;
}

}  // namespace sitesim::planning
