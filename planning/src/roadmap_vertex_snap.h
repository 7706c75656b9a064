#pragma once
// Merges near-duplicate roadmap vertices: nearly co-circular samples (regular
// spacing along parallel walls) give Voronoi vertices a rounding error apart,
// and clipped edges end on the boundary at the same point from two sides.

#include "sitesim/planning/geometry.h"

#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace sitesim::planning::detail {

/// Assigns ids to points; a point within `tol` (length units, > 0) of an
/// already-seen point gets that point's id. Ids are dense, in first-seen order.
class VertexSnap {
 public:
  explicit VertexSnap(double tol) : tol_(tol) {}

  /// The id of p (new or an existing one within tol).
  int id(const Vec2& p) {
    const std::int64_t cx = cell(p.x());
    const std::int64_t cy = cell(p.y());
    // A point within tol lies in one of the 3x3 neighbouring cells of side tol.
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = grid_.find(key(cx + dx, cy + dy));
        if (it == grid_.end()) continue;
        for (int i : it->second) {
          if ((points_[static_cast<std::size_t>(i)] - p).norm() <= tol_) return i;
        }
      }
    }
    const int i = static_cast<int>(points_.size());
    points_.push_back(p);
    grid_[key(cx, cy)].push_back(i);
    return i;
  }

  /// The point stored under id i.
  const Vec2& point(int i) const { return points_[static_cast<std::size_t>(i)]; }
  /// All points by id.
  const std::vector<Vec2>& points() const { return points_; }

 private:
  std::int64_t cell(double v) const { return static_cast<std::int64_t>(std::floor(v / tol_)); }
  static std::uint64_t key(std::int64_t x, std::int64_t y) {
    return (static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ULL) ^ static_cast<std::uint64_t>(y);
  }

  double tol_;
  std::vector<Vec2> points_;
  // Lookups only (never iterated), so hash order cannot reach the output.
  std::unordered_map<std::uint64_t, std::vector<int>> grid_;
};

}  // namespace sitesim::planning::detail
