#include "resource_queue.h"

#include <algorithm>
#include <limits>

namespace sitesim::activities::detail {
namespace {

// The point at arc length s along the line and the index of the segment holding it.
std::pair<Vec2, std::size_t> along(const std::vector<Vec2>& line, double s) {
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const double len = (line[i + 1] - line[i]).norm();
    if (s <= len || i + 2 == line.size()) {
      const double f = len > 0.0 ? std::min(s / len, 1.0) : 0.0;
      return {line[i] + (line[i + 1] - line[i]) * f, i};
    }
    s -= len;
  }
  return {line.front(), 0};
}

}  // namespace

double queue_line_length(const QueuePlace& q) {
  double len = 0.0;
  for (std::size_t i = 0; i + 1 < q.line.size(); ++i) len += (q.line[i + 1] - q.line[i]).norm();
  return len;
}

Vec2 queue_place_point(const QueuePlace& q, std::size_t k) {
  return along(q.line, static_cast<double>(k) * q.spacing).first;
}

Vec2 queue_place_heading(const QueuePlace& q, std::size_t k) {
  // A place on a vertex takes the segment towards `at` (the one it arrives on).
  const double s = static_cast<double>(k) * q.spacing;
  const std::size_t i = k == 0 ? 0 : along(q.line, s).second;
  const Vec2 d = q.line[i] - q.line[i + 1];
  return d.norm() > 0.0 ? Vec2(d.normalized()) : Vec2(1.0, 0.0);
}

std::vector<Vec2> queue_leg(const QueuePlace& q, std::size_t k) {
  const double s0 = static_cast<double>(k) * q.spacing, s1 = s0 + q.spacing;
  std::vector<Vec2> out{queue_place_point(q, k + 1)};
  double s = 0.0;  // arc length at line[i]
  std::vector<Vec2> between;
  for (std::size_t i = 0; i + 1 < q.line.size(); ++i) {
    s += (q.line[i + 1] - q.line[i]).norm();
    if (i + 2 < q.line.size() && s > s0 && s < s1) between.push_back(q.line[i + 1]);
  }
  out.insert(out.end(), between.rbegin(), between.rend());
  out.push_back(queue_place_point(q, k));
  return out;
}

void QueueLine::push(planning::Trajectory& tr, double t, const Vec2& p) {
  auto& k = tr.knots;
  if (!k.empty() && k.back().t == t && k.back().p == p) return;
  k.push_back({t, p});
}

void QueueLine::join(planning::Trajectory& trajectory, const Vec2& from, double speed, double now) {
  const Vec2 to = queue_place_point(q_, members_.size());
  const double drive = (to - from).norm() / speed;
  double start = now;
  if (!members_.empty()) {
    start = std::max({now, members_.back().start, members_.back().ready - drive});
  } else {
    // Into an empty line: not within a spacing of the place before the last leaver is a spacing away.
    start = std::max(now, cleared_ - std::max(0.0, drive - q_.spacing / speed));
  }
  push(trajectory, now, from);
  push(trajectory, start, from);
  push(trajectory, start + drive, to);
  members_.push_back({&trajectory, speed, start, start + drive});
}

void QueueLine::leave(double now, double speed) {
  members_.pop_front();
  cleared_ = now + q_.spacing / speed;
  double ahead_start = now + q_.spacing / speed, ahead_ready = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < members_.size(); ++i) {
    Member& m = members_[i];
    const std::vector<Vec2> leg = queue_leg(q_, i);
    double len = 0.0;
    for (std::size_t j = 0; j + 1 < leg.size(); ++j) len += (leg[j + 1] - leg[j]).norm();
    const double drive = len / m.speed;
    const double start = std::max({now, m.ready, ahead_start, ahead_ready - drive});
    push(*m.trajectory, start, leg.front());
    double t = start;
    for (std::size_t j = 0; j + 1 < leg.size(); ++j) {
      t += (leg[j + 1] - leg[j]).norm() / m.speed;
      push(*m.trajectory, j + 2 == leg.size() ? start + drive : t, leg[j + 1]);
    }
    m.start = start;
    m.ready = start + drive;
    ahead_start = m.start;
    ahead_ready = m.ready;
  }
}

}  // namespace sitesim::activities::detail
