#include "path_join.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

namespace sitesim::planning::detail {
namespace {

Segment edge_segment(const Roadmap::Impl& m, int i) {
  const RoadmapEdge& e = m.edges[static_cast<std::size_t>(i)];
  return {m.vertices[static_cast<std::size_t>(e.a)], m.vertices[static_cast<std::size_t>(e.b)]};
}

struct Candidate {
  double dist;
  int edge;
};

// Edges whose distance from p is in (lo, hi], nearest first. Complete: an edge
// within hi of p has its box within hi of p in both axes.
std::vector<Candidate> candidates(const Roadmap::Impl& m, const Vec2& p, double lo, double hi) {
  std::vector<BoxId> hits;
  m.edge_tree.query(bgi::intersects(box_of(Segment{p, p}, hi)), std::back_inserter(hits));
  std::vector<Candidate> out;
  for (const BoxId& h : hits) {
    const int i = static_cast<int>(h.second);
    const double d = distance(p, edge_segment(m, i));
    if (d > lo && d <= hi) out.push_back({d, i});
  }
  std::sort(out.begin(), out.end(),
            [](const Candidate& a, const Candidate& b) { return std::tie(a.dist, a.edge) < std::tie(b.dist, b.edge); });
  return out;
}

}  // namespace

std::optional<Attachment> attach(const Roadmap::Impl& m, const Vec2& p, double min_clearance) {
  if (m.edges.empty()) return std::nullopt;
  // Rings of growing radius; the last one (4 x the extent) holds every edge.
  double lo = -1.0;
  double hi = std::max(4.0 * m.options.sample_spacing, 1e-9);
  const double last = 4.0 * std::max(m.extent, 1e-9) + (p - m.vertices.front()).norm();
  while (true) {
    for (const Candidate& c : candidates(m, p, lo, hi)) {
      const RoadmapEdge& e = m.edges[static_cast<std::size_t>(c.edge)];
      if (e.clearance < min_clearance) continue;
      const Segment s = edge_segment(m, c.edge);
      const Vec2 foot = closest_point(p, s);
      if (!m.walls.is_free(Segment{p, foot})) continue;
      const double len2 = (s.b - s.a).squaredNorm();
      const double t = len2 > 0.0 ? std::clamp((foot - s.a).dot(s.b - s.a) / len2, 0.0, 1.0) : 0.0;
      return Attachment{c.edge, t, foot};
    }
    if (hi >= last) return std::nullopt;
    lo = hi;
    hi = std::min(hi * 4.0, last);
  }
}

namespace {

struct Split {
  double t;
  std::size_t vertex;
};

void add(Graph& g, std::size_t a, std::size_t b, const std::vector<Vec2>& pos, double clearance, bool connector) {
  boost::add_edge(a, b, GraphEdge{(pos[a] - pos[b]).norm(), clearance, connector}, g);
}

// Replaces edge i by pieces through its feet, ordered along the edge.
void split_edge(const Roadmap::Impl& m, QueryGraph& q, int i, std::vector<Split> splits) {
  const RoadmapEdge& e = m.edges[static_cast<std::size_t>(i)];
  const auto u = static_cast<std::size_t>(e.a);
  const auto v = static_cast<std::size_t>(e.b);
  q.disabled.emplace_back(std::min(u, v), std::max(u, v));
  std::sort(splits.begin(), splits.end(), [](const Split& a, const Split& b) { return a.t < b.t; });
  std::size_t prev = u;
  for (const Split& s : splits) {
    add(q.g, prev, s.vertex, q.pos, m.walls.clearance(Segment{q.pos[prev], q.pos[s.vertex]}), false);
    prev = s.vertex;
  }
  add(q.g, prev, v, q.pos, m.walls.clearance(Segment{q.pos[prev], q.pos[v]}), false);
}

}  // namespace

QueryGraph join(const Roadmap::Impl& m, const Vec2& start, const Attachment& at_start, const Vec2& goal,
                const Attachment& at_goal) {
  QueryGraph q{m.graph, m.vertices, 0, 0, {}};
  auto add_vertex = [&](const Vec2& p) {
    q.pos.push_back(p);
    return boost::add_vertex(q.g);
  };
  const std::size_t foot_s = add_vertex(at_start.foot);
  const std::size_t foot_g = add_vertex(at_goal.foot);
  q.start = add_vertex(start);
  q.goal = add_vertex(goal);
  if (at_start.edge == at_goal.edge) {
    split_edge(m, q, at_start.edge, {{at_start.t, foot_s}, {at_goal.t, foot_g}});
  } else {
    split_edge(m, q, at_start.edge, {{at_start.t, foot_s}});
    split_edge(m, q, at_goal.edge, {{at_goal.t, foot_g}});
  }
  add(q.g, q.start, foot_s, q.pos, m.walls.clearance(Segment{start, at_start.foot}), true);
  add(q.g, foot_g, q.goal, q.pos, m.walls.clearance(Segment{at_goal.foot, goal}), true);
  return q;
}

}  // namespace sitesim::planning::detail
