#pragma once
// Joining start and goal to the roadmap (paper Algorithm 1 lines 13-14): the
// perpendicular foot on the nearest usable roadmap edge that the point can
// reach along a free straight segment; if that one is hidden, the next nearest.
// The join is a per-query overlay on the shared, immutable roadmap graph: a
// query adds four virtual vertices and a handful of arcs and hides the (at most
// two) split edges, instead of copying a graph of tens of thousands of edges.

#include "roadmap_impl.h"
#include "sitesim/planning/path_search.h"

#include <array>
#include <optional>
#include <variant>
#include <vector>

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

/// One arc seen by a query: a whole chain (a CSR arc) or an overlay arc.
struct Arc {
  std::size_t to = 0;
  double length = 0.0;     ///< length units
  double clearance = 0.0;  ///< smallest exact clearance along the arc (length units)
  bool connector = false;  ///< start/goal connector: usable whatever its clearance
  std::size_t id = 0;  ///< chain index, or chains.size() + k for overlay arc k (both directions)
};

/// A polyline through vertices of a QueryGraph with, per segment, its exact
/// clearance and whether it is a connector.
struct Trace {
  std::vector<std::size_t> vertices;
  std::vector<double> clearance;
  std::vector<bool> connector;
};

/// The search graph with start and goal joined, as one query sees it.
/// Vertices 0..n-1 are the roadmap's; n = foot of the start, n+1 = foot of the
/// goal, n+2 = start, n+3 = goal. The chains holding the attached edges are
/// hidden and replaced by overlay arcs from their junctions to the feet (and
/// between the feet when both lie on one chain), each piece of a roadmap edge
/// at its own exact clearance. Holds a pointer to the roadmap's state, which
/// must outlive it.
class QueryGraph {
 public:
  QueryGraph(const Roadmap::Impl& m, const Vec2& start, const Attachment& at_start,
             const Vec2& goal, const Attachment& at_goal);

  std::size_t num_vertices() const { return n_ + 4; }
  std::size_t start() const { return n_ + 2; }
  std::size_t goal() const { return n_ + 3; }
  const Vec2& pos(std::size_t v) const { return v < n_ ? m_->vertices[v] : extra_pos_[v - n_]; }
  const Roadmap::Impl& roadmap() const { return *m_; }

  /// Calls f(const Arc&) for every arc leaving v (hidden chains skipped).
  template <class F>
  void for_each_arc(std::size_t v, F&& f) const {
    if (v < n_) {
      for (auto e : boost::make_iterator_range(boost::out_edges(v, m_->graph))) {
        const GraphArc& d = m_->graph[e];
        if (d.chain == hidden_[0] || d.chain == hidden_[1]) continue;
        f(Arc{boost::target(e, m_->graph), d.length, d.clearance, false, d.chain});
      }
    }
    for (const Piece& p : pieces_) {
      if (p.trace.vertices.front() == v)
        f(Arc{p.trace.vertices.back(), p.length, p.clearance, p.connector, p.id});
      if (p.trace.vertices.back() == v)
        f(Arc{p.trace.vertices.front(), p.length, p.clearance, p.connector, p.id});
    }
  }

  /// Length of arc `id` (length units).
  double arc_length(std::size_t id) const;

  /// Appends arc `id`, walked from its end `from`, to `out` (which ends at `from`).
  void append(std::size_t from, std::size_t id, Trace& out) const;

 private:
  struct Piece {
    Trace trace;  ///< from one end to the other
    double length = 0.0, clearance = 0.0;
    bool connector = false;
    std::size_t id = 0;
  };
  struct Foot {
    double along =
        0.0;  ///< position along the chain: edge place + parameter in the chain's direction
    std::size_t vertex = 0;
    int place = 0;  ///< place of the edge in the chain
  };
  void add_piece(Trace trace, bool connector);
  void split(int chain, std::vector<Foot> feet);

  const Roadmap::Impl* m_;
  std::size_t n_;
  std::array<Vec2, 4> extra_pos_;
  /// Hidden chains (holding a foot); no chain has this index when unused.
  std::array<unsigned, 2> hidden_{~0u, ~0u};
  /// Overlay arcs: at most 5 (three pieces of chains, two connectors).
  std::vector<Piece> pieces_;
};

/// Joins query.start and query.goal to the roadmap (free ends, usable visible
/// edges), or says why it cannot.
std::variant<QueryGraph, PathStatus> join(const Roadmap& roadmap, const PathQuery& query);

}  // namespace sitesim::planning::detail
