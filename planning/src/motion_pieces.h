#pragma once
// Private to the space-time code: a body's trajectory as linear motion pieces
// and the (x, y, t) boxes that the pair indexes of forbidden_regions and
// RegionIndex use.

#include "sitesim/planning/trajectory.h"

#include <boost/geometry.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace sitesim::planning::detail {
namespace bg = boost::geometry;

constexpr double kBigTime = 1e15;  // finite stand-in for +-inf inside an R-tree

using Point3 = bg::model::point<double, 3, bg::cs::cartesian>;
using Box3 = bg::model::box<Point3>;

inline double finite_time(double x) { return std::clamp(x, -kBigTime, kBigTime); }

/// The box of segment a-b grown by `grow` in x and y, over [t0, t1].
inline Box3 box3(const Vec2& a, const Vec2& b, double grow, double t0, double t1) {
  return Box3(
      Point3(std::min(a.x(), b.x()) - grow, std::min(a.y(), b.y()) - grow, finite_time(t0)),
      Point3(std::max(a.x(), b.x()) + grow, std::max(a.y(), b.y()) + grow, finite_time(t1)));
}

/// One motion piece of a body: from (ta, pa) with velocity w until tb;
/// `reverse`: it moves (w != 0) driven backwards (Knot::reverse of its first knot).
struct MotionPiece {
  double ta, tb;
  Vec2 pa, w;
  bool reverse = false;
  Vec2 end() const { return std::isinf(tb) || w.isZero() ? pa : Vec2(pa + w * (tb - ta)); }
};

/// The body's pieces: parked before its first knot, each knot-to-knot piece of
/// positive duration, parked after its last knot (index = position in list).
/// The list ends after the first piece starting after `stop` (a prefix).
inline std::vector<MotionPiece> motion_pieces(
    const Trajectory& tr, double stop = std::numeric_limits<double>::infinity()) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<MotionPiece> out;
  if (tr.knots.empty()) return out;
  out.push_back({-kInf, tr.knots.front().t, tr.knots.front().p, Vec2::Zero()});
  for (std::size_t k = 0; k + 1 < tr.knots.size(); ++k) {
    if (out.back().ta > stop) return out;
    const Knot& a = tr.knots[k];
    const Knot& b = tr.knots[k + 1];
    const double dt = b.t - a.t;
    if (dt <= 0.0) continue;
    const Vec2 w = (b.p - a.p) / dt;
    const bool moves = w.squaredNorm() >= 1e-24;
    out.push_back({a.t, b.t, a.p, moves ? w : Vec2(Vec2::Zero()), moves && a.reverse});
  }
  out.push_back({tr.knots.back().t, kInf, tr.knots.back().p, Vec2::Zero()});
  return out;
}

/// The heading (unit) of a box body on each of its pieces: the direction of
/// travel on a moving piece (its opposite when driven backwards: the body
/// faces away from its motion); a standing piece keeps the last travel's, and
/// before any travel takes the first travel's; +x for a body that never moves
/// (docs/spacetime.md, "Box bodies"), or `before` when given.
inline std::vector<Vec2> piece_headings(const std::vector<MotionPiece>& pieces,
                                        const std::optional<Vec2>& before = std::nullopt) {
  std::vector<Vec2> out(pieces.size(), Vec2(1.0, 0.0));
  std::size_t first = pieces.size();
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    if (pieces[k].w.isZero()) {
      if (k > 0) out[k] = out[k - 1];
      continue;
    }
    out[k] = pieces[k].reverse ? Vec2(-pieces[k].w.normalized()) : Vec2(pieces[k].w.normalized());
    if (first == pieces.size()) first = k;
  }
  for (std::size_t k = 0; k < first && (before || first < pieces.size()); ++k)
    out[k] = before ? *before : out[first];
  return out;
}

/// Which pieces are turns of a box that turns in place (MovingBody::
/// turns_in_place): a standing piece directly followed by a moving piece of
/// another heading. All false when `turns` is false.
inline std::vector<bool> turning_pieces(const std::vector<MotionPiece>& pieces,
                                        const std::vector<Vec2>& headings, bool turns) {
  std::vector<bool> out(pieces.size(), false);
  if (!turns || headings.size() != pieces.size()) return out;
  for (std::size_t k = 0; k + 1 < pieces.size(); ++k)
    out[k] = pieces[k].w.isZero() && !pieces[k + 1].w.isZero() &&
             (headings[k + 1] - headings[k]).norm() > 1e-9;
  return out;
}

}  // namespace sitesim::planning::detail
