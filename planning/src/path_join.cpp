#include "path_join.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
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

void QueryGraph::add_arc(std::size_t a, std::size_t b, double clearance, bool connector) {
  const double length = (pos(a) - pos(b)).norm();
  extra_.emplace_back(a, Arc{b, length, clearance, connector});
  extra_.emplace_back(b, Arc{a, length, clearance, connector});
}

// Hides edge `edge` and adds its pieces through the first `count` feet
// (parameter t along the edge, overlay vertex), ordered along the edge.
void QueryGraph::split(const Roadmap::Impl& m, int edge, std::array<std::pair<double, std::size_t>, 2> feet,
                       int count) {
  const RoadmapEdge& e = m.edges[static_cast<std::size_t>(edge)];
  hidden_[hidden_[0] == ~0u ? 0 : 1] = static_cast<unsigned>(edge);
  if (count == 2 && feet[1].first < feet[0].first) std::swap(feet[0], feet[1]);
  std::size_t prev = static_cast<std::size_t>(e.a);
  for (int i = 0; i < count; ++i) {
    const std::size_t v = feet[static_cast<std::size_t>(i)].second;
    add_arc(prev, v, m.walls.clearance(Segment{pos(prev), pos(v)}), false);
    prev = v;
  }
  const auto b = static_cast<std::size_t>(e.b);
  add_arc(prev, b, m.walls.clearance(Segment{pos(prev), pos(b)}), false);
}

QueryGraph::QueryGraph(const Roadmap::Impl& m, const Vec2& start, const Attachment& at_start, const Vec2& goal,
                       const Attachment& at_goal)
    : m_(&m), n_(m.vertices.size()), extra_pos_{at_start.foot, at_goal.foot, start, goal} {
  const std::size_t foot_s = n_, foot_g = n_ + 1;
  if (at_start.edge == at_goal.edge) {
    split(m, at_start.edge, {{{at_start.t, foot_s}, {at_goal.t, foot_g}}}, 2);
  } else {
    split(m, at_start.edge, {{{at_start.t, foot_s}, {0.0, 0}}}, 1);
    split(m, at_goal.edge, {{{at_goal.t, foot_g}, {0.0, 0}}}, 1);
  }
  add_arc(this->start(), foot_s, m.walls.clearance(Segment{start, at_start.foot}), true);
  add_arc(foot_g, this->goal(), m.walls.clearance(Segment{at_goal.foot, goal}), true);
}

Arc QueryGraph::arc(std::size_t a, std::size_t b) const {
  std::optional<Arc> found;
  for_each_arc(a, [&](const Arc& x) {
    if (x.to == b) found = x;
  });
  if (!found) {
    std::fprintf(stderr, "%s:%d: QueryGraph::arc: no arc %zu -> %zu\n", __FILE__, __LINE__, a, b);
    std::abort();
  }
  return *found;
}

}  // namespace sitesim::planning::detail
