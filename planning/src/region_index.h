#pragma once
// The bodies of one trip window indexed once, so that the forbidden regions
// of many short paths (the roadmap search's arcs) cost what they meet, not a
// pass over every body piece per path as forbidden_regions makes.

#include "box_math.h"
#include "motion_pieces.h"

#include "sitesim/planning/forbidden_region.h"

#include <boost/geometry/index/rtree.hpp>

#include <utility>
#include <vector>

namespace sitesim::planning::detail {

class RegionIndex {
 public:
  /// `query.depart` is ignored (each call to regions() gives its own).
  RegionIndex(const std::vector<MovingBody>& bodies, const RegionQuery& query);

  /// forbidden_regions(path, bodies, query with depart and horizon `until`,
  /// at most the index's) exactly: the same pieces in the same (body,
  /// segment, piece) order, except that segments first reached after `until`
  /// get none (no plan arriving by `until` walks them).
  std::vector<RegionPiece> regions(const WorkerPath& path, double depart) const;
  std::vector<RegionPiece> regions(const WorkerPath& path, double depart, double until) const;
  /// The pieces of regions(path, depart, until) that regions(path, depart,
  /// after) does not give (after <= until), in the same order: the roadmap
  /// search widens an arc's window pass after pass without building it again.
  std::vector<RegionPiece> regions_after(const WorkerPath& path, double depart, double after, double until) const;
  /// The pieces that can meet the walk without stopping from `depart`:
  /// segment j's over [depart + s_j / v, depart + s_{j+1} / v] only (a subset
  /// of regions(path, depart), same order).
  std::vector<RegionPiece> walk_regions(const WorkerPath& path, double depart) const;

  /// True when bodies within their combined radius of p cover all of
  /// [t0, t1] (closed-form per motion piece; a scan of the pieces, so that a
  /// trip whose goal is covered never pays for the R-tree).
  bool blocked_throughout(const Vec2& p, double t0, double t1) const;

 private:
  struct Ref {
    std::size_t body, piece;
  };
  using Entry = std::pair<Box3, std::size_t>;  // index into refs_
  std::vector<std::vector<MotionPiece>> pieces_;
  std::vector<BodyShape> shapes_;
  std::vector<std::vector<Vec2>> headings_;  ///< per box body: its pieces' headings
  std::vector<std::vector<bool>> turning_;  ///< per body: its pieces that turn in place
  std::vector<Ref> refs_;
  using Tree = boost::geometry::index::rtree<Entry, boost::geometry::index::rstar<16>>;
  const Tree& tree() const;
  std::vector<RegionPiece> regions_after(const WorkerPath& path, double depart, double after, double until,
                                         bool walk) const;
  // The tree is built on first use (a trip whose goal is covered never needs
  // it), so the const queries are not thread-safe: one index per search.
  mutable std::vector<Entry> entries_;  // until the tree is built on first use
  mutable Tree tree_;
  mutable bool built_ = false;
  RegionQuery query_;
};

}  // namespace sitesim::planning::detail
