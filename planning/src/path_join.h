#pragma once
// Joining start and goal to the roadmap (paper Algorithm 1 lines 13-14): the
// perpendicular foot on the nearest usable roadmap edge that the point can
// reach along a free straight segment; if that one is hidden, the next nearest.

#include "roadmap_impl.h"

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

/// A per-query copy of the roadmap graph with start and goal joined.
struct QueryGraph {
  Graph g;
  std::vector<Vec2> pos;  ///< position of every vertex of g
  std::size_t start = 0;
  std::size_t goal = 0;
  /// Roadmap edges (smaller vertex first) replaced by their pieces: not usable.
  std::vector<std::pair<std::size_t, std::size_t>> disabled;
};

/// Copies the roadmap graph, splits the attached edges at the feet (pieces at
/// their own exact clearance), adds start, goal and their connectors.
QueryGraph join(const Roadmap::Impl& m, const Vec2& start, const Attachment& at_start, const Vec2& goal,
                const Attachment& at_goal);

}  // namespace sitesim::planning::detail
