#include "path_join.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <tuple>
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
  std::sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) {
    return std::tie(a.dist, a.edge) < std::tie(b.dist, b.edge);
  });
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

void QueryGraph::add_piece(Trace trace, bool connector) {
  Piece p;
  p.clearance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < trace.vertices.size(); ++i) {
    p.length += (pos(trace.vertices[i + 1]) - pos(trace.vertices[i])).norm();
    p.clearance = std::min(p.clearance, trace.clearance[i]);
  }
  trace.connector.assign(trace.clearance.size(), connector);
  p.trace = std::move(trace);
  p.connector = connector;
  p.id = m_->chains.size() + pieces_.size();
  pieces_.push_back(std::move(p));
}

// Hides chain `chain` and adds its pieces between its junctions and the feet
// (sorted along it). Whole edges keep their clearance; the parts of the edges
// that hold a foot get their own exact one.
void QueryGraph::split(int chain, std::vector<Foot> feet) {
  const Chain& c = m_->chains[static_cast<std::size_t>(chain)];
  hidden_[hidden_[0] == ~0u ? 0 : 1] = static_cast<unsigned>(chain);
  std::sort(feet.begin(), feet.end(), [](const Foot& a, const Foot& b) {
    return std::tie(a.along, a.place) < std::tie(b.along, b.place);
  });
  Trace t{{static_cast<std::size_t>(c.vertices.front())}, {}, {}};
  auto exact_to = [&](std::size_t v) {
    t.clearance.push_back(m_->walls.clearance(Segment{pos(t.vertices.back()), pos(v)}));
    t.vertices.push_back(v);
  };
  std::size_t place = 0;  // t ends at c.vertices[place] (or at a foot on edge `place`)
  bool after_foot = false;
  auto step = [&] {  // on to c.vertices[place + 1]
    const auto v = static_cast<std::size_t>(c.vertices[place + 1]);
    if (after_foot) {
      exact_to(v);
    } else {
      t.vertices.push_back(v);
      t.clearance.push_back(m_->edges[static_cast<std::size_t>(c.edges[place])].clearance);
    }
    after_foot = false;
    ++place;
  };
  for (const Foot& f : feet) {
    while (place < static_cast<std::size_t>(f.place)) step();
    exact_to(f.vertex);
    add_piece(std::move(t), false);
    t = Trace{{f.vertex}, {}, {}};
    after_foot = true;
  }
  while (place < c.edges.size()) step();
  add_piece(std::move(t), false);
}

QueryGraph::QueryGraph(const Roadmap::Impl& m, const Vec2& start, const Attachment& at_start,
                       const Vec2& goal, const Attachment& at_goal)
    : m_(&m), n_(m.vertices.size()), extra_pos_{at_start.foot, at_goal.foot, start, goal} {
  auto foot = [&](const Attachment& a, std::size_t vertex) {
    const auto e = static_cast<std::size_t>(a.edge);
    const int place = m.place_in_chain[e];
    const Chain& c = m.chains[static_cast<std::size_t>(m.chain_of_edge[e])];
    const bool forward = c.vertices[static_cast<std::size_t>(place)] == m.edges[e].a;
    return Foot{place + (forward ? a.t : 1.0 - a.t), vertex, place};
  };
  const Foot fs = foot(at_start, n_), fg = foot(at_goal, n_ + 1);
  const int cs = m.chain_of_edge[static_cast<std::size_t>(at_start.edge)];
  const int cg = m.chain_of_edge[static_cast<std::size_t>(at_goal.edge)];
  if (cs == cg) {
    split(cs, {fs, fg});
  } else {
    split(cs, {fs});
    split(cg, {fg});
  }
  add_piece(Trace{{this->start(), n_}, {m.walls.clearance(Segment{start, at_start.foot})}, {}},
            true);
  add_piece(Trace{{n_ + 1, this->goal()}, {m.walls.clearance(Segment{at_goal.foot, goal})}, {}},
            true);
}

double QueryGraph::arc_length(std::size_t id) const {
  return id < m_->chains.size() ? m_->chains[id].length : pieces_[id - m_->chains.size()].length;
}

void QueryGraph::append(std::size_t from, std::size_t id, Trace& out) const {
  auto push = [&](std::size_t v, double clearance, bool connector) {
    out.vertices.push_back(v);
    out.clearance.push_back(clearance);
    out.connector.push_back(connector);
  };
  if (id < m_->chains.size()) {
    const Chain& c = m_->chains[id];
    const std::size_t k = c.edges.size();
    const bool forward = static_cast<std::size_t>(c.vertices.front()) == from;
    for (std::size_t i = 0; i < k; ++i) {
      const std::size_t j = forward ? i : k - 1 - i;
      push(static_cast<std::size_t>(c.vertices[forward ? j + 1 : j]),
           m_->edges[static_cast<std::size_t>(c.edges[j])].clearance, false);
    }
    return;
  }
  const Trace& t = pieces_[id - m_->chains.size()].trace;
  const std::size_t k = t.clearance.size();
  const bool forward = t.vertices.front() == from;
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t j = forward ? i : k - 1 - i;
    push(t.vertices[forward ? j + 1 : j], t.clearance[j], t.connector[j]);
  }
}

}  // namespace sitesim::planning::detail
