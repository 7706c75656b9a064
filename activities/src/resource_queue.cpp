#include "resource_queue.h"

#include "calendar_motion.h"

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

double QueueLine::drive(planning::Trajectory& tr, const std::vector<Vec2>& points, double speed,
                        double start, double at, double drive) const {
  if (!cal_) {
    double t = start;
    for (std::size_t j = 0; j + 1 < points.size(); ++j) {
      t += (points[j + 1] - points[j]).norm() / speed;
      push(tr, j + 2 == points.size() ? start + drive : t, points[j + 1]);
    }
    return start + drive;
  }
  // Leg by leg on the working clock: the unit stands through every gap.
  double t = at;
  for (std::size_t j = 0; j + 1 < points.size(); ++j)
    t = working_leg(*cal_, t, points[j], points[j + 1], (points[j + 1] - points[j]).norm() / speed,
                    tr.knots);
  return t;
}

void QueueLine::join(planning::Trajectory& trajectory, const Vec2& from, double speed, double now) {
  const Vec2 to = queue_place_point(q_, members_.size());
  const double drive_time = (to - from).norm() / speed;
  const double now_clock = clock(now);
  double start = now_clock;
  if (!members_.empty()) {
    start = std::max({now_clock, members_.back().start, members_.back().ready - drive_time});
  } else {
    // Into an empty line: not within a spacing of the place before the last leaver is a spacing away.
    start = std::max(now_clock, cleared_ - std::max(0.0, drive_time - q_.spacing / speed));
  }
  const double at = instant(now, now_clock, start);
  push(trajectory, now, from);
  push(trajectory, at, from);
  const double ready_at = drive(trajectory, {from, to}, speed, start, at, drive_time);
  members_.push_back({&trajectory, speed, start, start + drive_time, ready_at});
}

void QueueLine::leave(double now, double speed) {
  members_.pop_front();
  const double now_clock = clock(now);
  cleared_ = now_clock + q_.spacing / speed;
  double ahead_start = now_clock + q_.spacing / speed,
         ahead_ready = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < members_.size(); ++i) {
    Member& m = members_[i];
    const std::vector<Vec2> leg = queue_leg(q_, i);
    double len = 0.0;
    for (std::size_t j = 0; j + 1 < leg.size(); ++j) len += (leg[j + 1] - leg[j]).norm();
    const double drive_time = len / m.speed;
    const double start = std::max({now_clock, m.ready, ahead_start, ahead_ready - drive_time});
    const double at = instant(now, now_clock, start);
    push(*m.trajectory, at, leg.front());
    m.ready_at = drive(*m.trajectory, leg, m.speed, start, at, drive_time);
    m.start = start;
    m.ready = start + drive_time;
    ahead_start = m.start;
    ahead_ready = m.ready;
  }
}

}  // namespace sitesim::activities::detail
