#include "sitesim/planning/trajectory.h"

#include <algorithm>
#include <iterator>

namespace sitesim::planning {
namespace {

/// Index k of the last knot with knots[k].t <= t (knots non-empty, t inside the span).
std::size_t piece_index(const std::vector<Knot>& knots, double t) {
  auto it = std::upper_bound(knots.begin(), knots.end(), t,
                             [](double value, const Knot& k) { return value < k.t; });
  return static_cast<std::size_t>(std::distance(knots.begin(), it)) - 1;
}

}  // namespace

Vec2 Trajectory::position(double t) const {
  if (knots.empty()) return Vec2::Zero();
  // Strictly before: at the first knot's own time a jump there (several knots
  // at that time) has already happened, as at every other knot time.
  if (t < knots.front().t) return knots.front().p;
  if (t >= knots.back().t) return knots.back().p;
  const std::size_t k = piece_index(knots, t);
  const Knot& a = knots[k];
  const Knot& b = knots[k + 1];
  const double dt = b.t - a.t;
  if (dt <= 0.0) return b.p;
  return a.p + (b.p - a.p) * ((t - a.t) / dt);
}

Vec2 Trajectory::velocity(double t) const {
  if (knots.size() < 2 || t < knots.front().t || t >= knots.back().t) return Vec2::Zero();
  const std::size_t k = piece_index(knots, t);
  const double dt = knots[k + 1].t - knots[k].t;
  return dt > 0.0 ? Vec2((knots[k + 1].p - knots[k].p) / dt) : Vec2(Vec2::Zero());
}

double Trajectory::start_time() const { return knots.empty() ? 0.0 : knots.front().t; }
double Trajectory::end_time() const { return knots.empty() ? 0.0 : knots.back().t; }

WorkerPath::WorkerPath(const std::vector<Vec2>& points) {
  for (const Vec2& p : points) {
    if (!points_.empty() && (p - points_.back()).norm() <= 1e-12) continue;
    cum_.push_back(points_.empty() ? 0.0 : cum_.back() + (p - points_.back()).norm());
    points_.push_back(p);
  }
}

std::size_t WorkerPath::segment_at(double s) const {
  if (segment_count() == 0) return 0;
  auto it = std::upper_bound(cum_.begin(), cum_.end(), s);
  std::size_t i =
      it == cum_.begin() ? 0 : static_cast<std::size_t>(std::distance(cum_.begin(), it)) - 1;
  return std::min(i, segment_count() - 1);
}

Vec2 WorkerPath::position(double s) const {
  if (points_.empty()) return Vec2::Zero();
  if (segment_count() == 0 || s <= 0.0) return points_.front();
  if (s >= length()) return points_.back();
  const std::size_t i = segment_at(s);
  return points_[i] + direction(i) * (s - cum_[i]);
}

Vec2 WorkerPath::direction(std::size_t i) const {
  return (points_[i + 1] - points_[i]) / (cum_[i + 1] - cum_[i]);
}

}  // namespace sitesim::planning
