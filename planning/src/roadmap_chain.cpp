// The roadmaps of several layouts chained into one search graph
// (roadmap_chain.h): their edges snapped onto one vertex set (the GVD away
// from a changed obstacle is the same in every layout, so the layouts share
// those places), short links where they do not share one, walls of the
// obstacles common to all layouts.
#include "sitesim/planning/roadmap_chain.h"

#include "roadmap_impl.h"
#include "roadmap_vertex_snap.h"
#include "sitesim/planning/assert.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <iterator>
#include <set>

namespace sitesim::planning {
namespace {

using PointId = std::pair<detail::BPoint, unsigned>;
using PointTree = detail::bgi::rtree<PointId, detail::bgi::rstar<16>>;

std::vector<Polygon> hulls(std::vector<Polygon> polys, bool convexify) {
  if (convexify)
    for (Polygon& p : polys) p = convex_hull(p);
  return polys;
}

}  // namespace

Roadmap chain_roadmaps(const Polygon& boundary, const std::vector<Polygon>& common,
                       const std::vector<Polygon>& every, const std::vector<const Roadmap*>& parts,
                       const RoadmapOptions& options) {
  SITESIM_PLANNING_EXPECTS(!parts.empty() && parts.size() <= kMaxChainedLayouts,
                           "chain_roadmaps: between 1 and kMaxChainedLayouts parts");
  auto m = std::make_shared<Roadmap::Impl>();
  m->options = options;
  m->walls = detail::ObstacleIndex(boundary, hulls(common, options.convexify));
  m->thin_walls =
      std::make_shared<const detail::ObstacleIndex>(boundary, hulls(every, options.convexify));
  for (const Roadmap* p : parts) m->extent = std::max(m->extent, p->impl().extent);
  // The parts' own snap tolerance: a place two layouts share (the same
  // Voronoi vertex, or a clipped end on the same wall) becomes one vertex.
  detail::VertexSnap snap(1e-6 * std::max(m->extent, 1e-9));
  std::vector<std::uint64_t> in;  // per snapped vertex: the parts holding it
  std::set<std::pair<int, int>> seen;
  auto vertex = [&](const Vec2& p, std::size_t part) {
    const int v = snap.id(p);
    if (static_cast<std::size_t>(v) >= in.size()) in.resize(static_cast<std::size_t>(v) + 1, 0);
    in[static_cast<std::size_t>(v)] |= std::uint64_t{1} << part;
    return v;
  };
  auto add = [&](int a, int b) {
    if (a == b || !seen.insert({std::min(a, b), std::max(a, b)}).second) return;
    const Segment s{snap.point(a), snap.point(b)};
    if (!m->walls.is_free(s)) return;  // judged on the snapped segment, as build_roadmap does
    m->edges.push_back({a, b, (s.b - s.a).norm(), m->walls.clearance(s)});
  };
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const Roadmap::Impl& p = parts[k]->impl();
    for (const RoadmapEdge& e : p.edges) {
      const int a =
          vertex(p.vertices[static_cast<std::size_t>(e.a)], k);  // a first: ids in a fixed order
      add(a, vertex(p.vertices[static_cast<std::size_t>(e.b)], k));
    }
  }
  // Links: a vertex of some parts, within one sample spacing of a vertex of
  // another part it is not a vertex of, joins the nearest such vertex whose
  // segment is free in a layout of each end (the layouts diverge around a
  // changed obstacle and meet again a little apart).
  const std::size_t n = snap.points().size();
  std::vector<PointTree> trees(parts.size());
  for (std::size_t k = 0; k < parts.size(); ++k) {
    std::vector<PointId> pts;
    for (std::size_t v = 0; v < n; ++v) {
      if (!(in[v] >> k & 1u)) continue;
      const Vec2& p = snap.point(static_cast<int>(v));
      pts.emplace_back(detail::BPoint(p.x(), p.y()), static_cast<unsigned>(v));
    }
    trees[k] = PointTree(pts.begin(), pts.end());
  }
  const double reach = options.sample_spacing;
  for (std::size_t u = 0; u < n; ++u) {
    const Vec2 pu = snap.point(static_cast<int>(u));
    const std::size_t own = static_cast<std::size_t>(std::countr_zero(in[u]));  // a layout of u
    for (std::size_t k = 0; k < parts.size(); ++k) {
      if (in[u] >> k & 1u) continue;
      std::vector<PointId> near;
      const detail::BBox box(detail::BPoint(pu.x() - reach, pu.y() - reach),
                             detail::BPoint(pu.x() + reach, pu.y() + reach));
      trees[k].query(detail::bgi::intersects(box), std::back_inserter(near));
      std::vector<std::pair<double, unsigned>> order;
      for (const PointId& q : near) {
        const double d = (snap.point(static_cast<int>(q.second)) - pu).norm();
        if (d <= reach) order.emplace_back(d, q.second);
      }
      std::sort(order.begin(), order.end());
      for (const auto& [d, w] : order) {
        const Segment s{pu, snap.point(static_cast<int>(w))};
        if (!parts[own]->is_free(s) || !parts[k]->is_free(s)) continue;
        add(static_cast<int>(u), static_cast<int>(w));
        break;
      }
    }
  }
  detail::keep_used_vertices(*m, snap.points());
  detail::finish_graph(*m);
  return Roadmap(std::move(m));
}

}  // namespace sitesim::planning
