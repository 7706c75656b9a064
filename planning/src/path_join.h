#pragma once
// Joining start and goal to the roadmap (paper Algorithm 1 lines 13-14): the
// perpendicular foot on the nearest usable roadmap edge that the point can
// reach along a free straight segment; if that one is hidden, the next nearest.
// The join is a per-query overlay on the shared, immutable roadmap graph: a
// query adds four virtual vertices and a handful of arcs and hides the (at most
// two) split edges, instead of copying a graph of tens of thousands of edges.

#include "roadmap_impl.h"

#include <array>
#include <optional>

namespace sitesim::planning::detail {

/// Where a point joins the roadmap: edge `edge` at foot = a + t (b - a).
struct Attachment {
  int edge = -1;
  double t = 0.0;  ///< in [0, 1]
  Vec2 foot{0.0, 0.0};
};

/// The nearest usable edge (clearance >= min_clearance) whose foot is visible
/// from p, ties broken by edge index; nullopt when there is none.
std::optional<Attachment> attach(const Roadmap::Impl& m, const Vec2& p, double min_clearance);

/// One arc seen by a query (a roadmap arc or an overlay arc).
struct Arc {
  std::size_t to = 0;
  double length = 0.0;     ///< length units
  double clearance = 0.0;  ///< exact clearance of the arc's segment (length units)
  bool connector = false;  ///< start/goal connector: usable whatever its clearance
};

/// The roadmap graph with start and goal joined, as one query sees it.
/// Vertices 0..n-1 are the roadmap's; n = foot of the start, n+1 = foot of the
/// goal, n+2 = start, n+3 = goal. The attached edges are hidden and replaced
/// by their pieces (at their own exact clearance). Holds a pointer to the
/// roadmap's state, which must outlive it. No two arcs join the same pair of
/// vertices, so a vertex pair names an arc.
class QueryGraph {
 public:
  QueryGraph(const Roadmap::Impl& m, const Vec2& start, const Attachment& at_start, const Vec2& goal,
             const Attachment& at_goal);

  std::size_t num_vertices() const { return n_ + 4; }
  std::size_t start() const { return n_ + 2; }
  std::size_t goal() const { return n_ + 3; }
  const Vec2& pos(std::size_t v) const { return v < n_ ? m_->vertices[v] : extra_pos_[v - n_]; }
  const Roadmap::Impl& roadmap() const { return *m_; }

  /// Calls f(const Arc&) for every arc leaving v (hidden edges skipped).
  template <class F>
  void for_each_arc(std::size_t v, F&& f) const {
    if (v < n_) {
      for (auto e : boost::make_iterator_range(boost::out_edges(v, m_->graph))) {
        const GraphArc& d = m_->graph[e];
        if (d.edge == hidden_[0] || d.edge == hidden_[1]) continue;
        f(Arc{boost::target(e, m_->graph), d.length, d.clearance, false});
      }
    }
    for (const auto& [from, arc] : extra_) {
      if (from == v) f(arc);
    }
  }

  /// The arc from a to b; precondition: it exists (aborts otherwise).
  Arc arc(std::size_t a, std::size_t b) const;

 private:
  void add_arc(std::size_t a, std::size_t b, double clearance, bool connector);
  void split(const Roadmap::Impl& m, int edge, std::array<std::pair<double, std::size_t>, 2> feet, int count);

  const Roadmap::Impl* m_;
  std::size_t n_;
  std::array<Vec2, 4> extra_pos_;
  /// Hidden roadmap edges (split at a foot); no edge has this index when unused.
  std::array<unsigned, 2> hidden_{~0u, ~0u};
  /// Overlay arcs (both directions) keyed by their source vertex; at most 10.
  std::vector<std::pair<std::size_t, Arc>> extra_;
};

}  // namespace sitesim::planning::detail
