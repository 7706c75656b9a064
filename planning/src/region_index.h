#pragma once
// The bodies of one trip window indexed once, so that the forbidden regions
// of many short paths (the roadmap search's arcs) cost what they meet, not a
// pass over every body piece per path as forbidden_regions makes.

#include "body_pieces.h"

#include "sitesim/planning/forbidden_region.h"

#include <boost/geometry/index/rtree.hpp>

#include <limits>
#include <utility>
#include <vector>

namespace sitesim::planning::detail {

class RegionIndex {
 public:
  /// `query.depart` is ignored (each call to regions() gives its own).
  RegionIndex(const std::vector<MovingBody>& bodies, const RegionQuery& query);

  /// The pieces of forbidden_regions(path, bodies, query with depart and
  /// horizon `until`, at most the index's) that a plan from `depart` arriving
  /// by `until` can meet, with the same values in the same (body, segment,
  /// piece) order: segment j's pieces whose body comes within reach of the
  /// segment at some time of [depart + s_j / v, until]. Every piece left out
  /// lies entirely before the worker can reach its segment (below the level
  /// depart) or after `until`, so the sweep ignores it; segments first
  /// reached after `until` get none.
  std::vector<RegionPiece> regions(const WorkerPath& path, double depart) const;
  std::vector<RegionPiece> regions(const WorkerPath& path, double depart, double until) const;
  /// The pieces of regions(path, depart, until) that regions(path, depart,
  /// after) does not give (after <= until), in the same order: the roadmap
  /// search widens an arc's window pass after pass without building it again.
  std::vector<RegionPiece> regions_after(const WorkerPath& path, double depart, double after,
                                         double until) const;
  /// The pieces that can meet the walk without stopping from `depart`:
  /// segment j's over [depart + s_j / v, depart + s_{j+1} / v] only (a subset
  /// of regions(path, depart), same order).
  std::vector<RegionPiece> walk_regions(const WorkerPath& path, double depart) const;
  /// The pieces that can meet a plan from `depart` arriving by `arrive`:
  /// segment j's over [depart + s_j / v, arrive - (L - s_{j+1}) / v] only (a
  /// subset of regions(path, depart), same order). A piece left out lies
  /// entirely below the level depart or above arrive - L / v in t - s / v.
  std::vector<RegionPiece> regions_arriving_by(const WorkerPath& path, double depart,
                                               double arrive) const;

  /// True when bodies within their combined radius of p cover all of
  /// [t0, t1] (closed-form per motion piece; a scan of the pieces, so that a
  /// trip whose goal is covered never pays for the R-tree).
  bool blocked_throughout(const Vec2& p, double t0, double t1) const;

 private:
  struct Ref {
    std::size_t body, piece;
  };
  using Entry = std::pair<Box3, std::size_t>;   // index into refs_
  std::vector<std::vector<BodyPiece>> pieces_;  ///< per body: its pieces with their shapes
  std::vector<Ref> refs_;
  using Tree = boost::geometry::index::rtree<Entry, boost::geometry::index::rstar<16>>;
  // The entries in bands of their start time, each band's tree packed when a
  // query first reaches it: the roadmap search's passes end far before the
  // window does, and the pieces starting later are never packed.
  struct Band {
    double max_end =
        -std::numeric_limits<double>::infinity();  ///< latest (clamped) end of its entries
    Tree tree;
  };
  void query(const Box3& box, std::vector<Entry>& hits) const;
  Box3 clamp_time(Box3 box) const;  // the tree's time axis (region_index.cpp)
  double t_lo_, t_hi_;
  // Segment j's pieces over [depart + s_j / v, min(until, depart + s_{j+1} / v + late)].
  std::vector<RegionPiece> regions_after(const WorkerPath& path, double depart, double after,
                                         double until, double late) const;
  // The bands are built on use (a trip whose goal is covered needs none), so
  // the const queries are not thread-safe: one index per search.
  mutable std::vector<Entry> entries_;  // [packed_, end): not packed yet
  mutable std::vector<Band> bands_;
  mutable std::size_t packed_ = 0;     // entries_[0, packed_) are in bands_
  mutable double packed_until_ = 0.0;  // every entry starting by it is packed
  RegionQuery query_;
};

}  // namespace sitesim::planning::detail
