// Roadmap construction (paper section III.A, Algorithm 1 lines 1-12, done
// without its all-edges x all-obstacle-edges loop): samples -> point Voronoi
// diagram (Boost.Polygon) -> GVD edges by ownership -> clip to the site, drop
// edges through obstacles (R-tree) -> snap vertices -> exact clearances -> graph.

#include "quantize.h"
#include "sitesim/planning/assert.h"
#include "roadmap_impl.h"
#include "roadmap_samples.h"
#include "roadmap_vertex_snap.h"

#include <boost/polygon/voronoi.hpp>

#include <algorithm>
#include <cmath>
#include <set>

namespace sitesim::planning {
namespace {

namespace bp = boost::polygon;
using detail::Sample;
using IPoint = bp::point_data<std::int32_t>;

struct QuantisedSites {
  std::vector<IPoint> points;
  std::vector<int> owner;  ///< owner group of points[i]
};

// Quantise and remove duplicate grid points (Boost.Polygon would drop all but
// an unspecified one; keeping the smallest owner id makes the choice ours and
// deterministic).
QuantisedSites quantise(const std::vector<Sample>& samples, const detail::Quantizer& q) {
  struct Keyed {
    std::int32_t x, y;
    int owner;
  };
  std::vector<Keyed> keyed;
  keyed.reserve(samples.size());
  for (const Sample& s : samples) keyed.push_back({q.x(s.p.x()), q.y(s.p.y()), s.owner});
  std::sort(keyed.begin(), keyed.end(), [](const Keyed& a, const Keyed& b) {
    return std::tie(a.x, a.y, a.owner) < std::tie(b.x, b.y, b.owner);
  });
  QuantisedSites out;
  for (const Keyed& k : keyed) {
    if (!out.points.empty() && out.points.back().x() == k.x && out.points.back().y() == k.y)
      continue;
    out.points.emplace_back(k.x, k.y);
    out.owner.push_back(k.owner);
  }
  return out;
}

// The segment of a Voronoi edge in site coordinates; an infinite end is
// extended far beyond the site (it is clipped to the boundary afterwards).
// Direction convention as in Boost.Polygon's voronoi_visualizer.
Segment edge_segment(const bp::voronoi_edge<double>& e, const QuantisedSites& sites,
                     const detail::Quantizer& q, double far) {
  if (e.is_finite()) {
    return {q.to_site(e.vertex0()->x(), e.vertex0()->y()),
            q.to_site(e.vertex1()->x(), e.vertex1()->y())};
  }
  const IPoint& p1 = sites.points[e.cell()->source_index()];
  const IPoint& p2 = sites.points[e.twin()->cell()->source_index()];
  const Vec2 a(p1.x(), p1.y());
  const Vec2 b(p2.x(), p2.y());
  const Vec2 dir = Vec2(a.y() - b.y(), b.x() - a.x()).normalized() * far * q.scale();
  const Vec2 mid = 0.5 * (a + b);
  const Vec2 v0 = e.vertex0() ? Vec2(e.vertex0()->x(), e.vertex0()->y()) : Vec2(mid - dir);
  const Vec2 v1 = e.vertex1() ? Vec2(e.vertex1()->x(), e.vertex1()->y()) : Vec2(mid + dir);
  return {q.to_site(v0.x(), v0.y()), q.to_site(v1.x(), v1.y())};
}

// GVD candidates: Voronoi edges whose two generating samples have different
// owners (paper: bisectors b(O_i, O_j)); for point sites every edge is primary.
std::vector<Segment> gvd_segments(const QuantisedSites& sites, const detail::Quantizer& q,
                                  double far) {
  bp::voronoi_diagram<double> vd;
  bp::construct_voronoi(sites.points.begin(), sites.points.end(), &vd);
  std::vector<Segment> out;
  for (const auto& e : vd.edges()) {
    if (&e > e.twin()) continue;  // each undirected edge once, in storage order
    const int o1 = sites.owner[e.cell()->source_index()];
    const int o2 = sites.owner[e.twin()->cell()->source_index()];
    if (o1 == o2) continue;
    out.push_back(edge_segment(e, sites, q, far));
  }
  return out;
}

}  // namespace

Roadmap::Roadmap() : impl_(std::make_shared<Impl>()) {}
Roadmap::Roadmap(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
const std::vector<Vec2>& Roadmap::vertices() const { return impl_->vertices; }
const std::vector<RoadmapEdge>& Roadmap::edges() const { return impl_->edges; }
const Polygon& Roadmap::boundary() const { return impl_->walls.boundary(); }
const std::vector<Polygon>& Roadmap::obstacles() const { return impl_->walls.obstacles(); }
const RoadmapOptions& Roadmap::options() const { return impl_->options; }
double Roadmap::clearance(const Segment& s) const { return impl_->walls.clearance(s); }
bool Roadmap::is_free(const Vec2& p) const { return impl_->walls.is_free(p); }
bool Roadmap::is_free(const Segment& s) const { return impl_->walls.is_free(s); }

namespace {

void add_edge(Roadmap::Impl& m, detail::VertexSnap& snap, std::set<std::pair<int, int>>& seen,
              const Segment& piece) {
  const int a = snap.id(piece.a);
  const int b = snap.id(piece.b);
  if (a == b) return;
  if (!seen.insert({std::min(a, b), std::max(a, b)}).second) return;
  const Segment s{snap.point(a), snap.point(b)};
  // Judged on the snapped segment: that is the one the roadmap reports.
  if (!m.walls.is_free(s)) return;
  m.edges.push_back({a, b, (s.b - s.a).norm(), m.walls.clearance(s)});
}

}  // namespace

namespace detail {
void keep_used_vertices(Roadmap::Impl& m, const std::vector<Vec2>& points) {
  std::vector<int> remap(points.size(), -1);
  std::vector<Vec2> kept;
  for (RoadmapEdge& e : m.edges) {
    for (int* v : {&e.a, &e.b}) {
      int& r = remap[static_cast<std::size_t>(*v)];
      if (r < 0) {
        r = static_cast<int>(kept.size());
        kept.push_back(points[static_cast<std::size_t>(*v)]);
      }
      *v = r;
    }
  }
  m.vertices = std::move(kept);
}

void finish_graph(Roadmap::Impl& m) {
  std::vector<detail::BoxId> boxes;
  boxes.reserve(m.edges.size());
  for (std::size_t i = 0; i < m.edges.size(); ++i) {
    const RoadmapEdge& e = m.edges[i];
    const Segment s{m.vertices[static_cast<std::size_t>(e.a)],
                    m.vertices[static_cast<std::size_t>(e.b)]};
    boxes.emplace_back(detail::box_of(s), static_cast<unsigned>(i));
  }
  m.edge_tree = detail::BoxTree(boxes.begin(), boxes.end());
  detail::build_search_graph(m);
}

}  // namespace detail

Roadmap build_roadmap(const Polygon& boundary, const std::vector<Polygon>& obstacles,
                      const RoadmapOptions& options) {
  SITESIM_PLANNING_EXPECTS(options.sample_spacing > 0.0 && std::isfinite(options.sample_spacing),
                           "build_roadmap: sample spacing must be finite and > 0");
  SITESIM_PLANNING_EXPECTS(boundary.size() >= 3,
                           "build_roadmap: the boundary needs at least 3 vertices");
  auto m = std::make_shared<Roadmap::Impl>();
  m->options = options;
  std::vector<Polygon> used = obstacles;
  if (options.convexify) {
    for (Polygon& p : used) p = convex_hull(p);
  }
  m->walls = detail::ObstacleIndex(boundary, std::move(used));
  Vec2 lo = boundary[0], hi = boundary[0];
  for (const Vec2& p : boundary) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  for (const Polygon& poly : m->walls.obstacles()) {
    for (const Vec2& p : poly) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  m->extent = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  const detail::Quantizer q(lo, hi);
  const auto groups = detail::ownership_groups(m->walls);
  const QuantisedSites sites =
      quantise(detail::sample_walls(m->walls, groups, options.sample_spacing), q);
  detail::VertexSnap snap(1e-6 * std::max(m->extent, 1e-9));
  std::set<std::pair<int, int>> seen;
  for (const Segment& s : gvd_segments(sites, q, 2.0 * m->extent)) {
    for (const Segment& piece : m->walls.clip_to_site(s)) add_edge(*m, snap, seen, piece);
  }
  // Edges through obstacles were dropped after snapping: their ends may be unused.
  detail::keep_used_vertices(*m, snap.points());
  detail::finish_graph(*m);
  return Roadmap(std::move(m));
}

}  // namespace sitesim::planning
