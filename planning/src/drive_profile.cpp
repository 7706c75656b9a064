// A run between two stops as the fastest motion under speed limits and
// bounded acceleration (docs/spacetime.md, "Accelerating bodies").
#include "sitesim/planning/drive_profile.h"

#include "sitesim/planning/geometry.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace sitesim::planning {
namespace {

/// Parameters in (0, 1) where segment a-b crosses the polygon's edges.
void boundary_crossings(const Vec2& a, const Vec2& b, const Polygon& poly,
                        std::vector<double>& out) {
  const Vec2 d = b - a;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& p = poly[i];
    const Vec2 e = poly[(i + 1) % poly.size()] - p;
    const double den = d.x() * e.y() - d.y() * e.x();
    if (std::abs(den) <= 1e-15 * d.norm() * e.norm()) continue;  // parallel: no single crossing
    const Vec2 r = p - a;
    const double lam = (r.x() * e.y() - r.y() * e.x()) / den,
                 mu = (r.x() * d.y() - r.y() * d.x()) / den;
    if (lam > 1e-12 && lam < 1.0 - 1e-12 && mu >= 0.0 && mu <= 1.0) out.push_back(lam);
  }
}

}  // namespace

double sub_piece_seconds(double a) { return std::sqrt(8.0 * kChordSlack / a); }

std::vector<DriveSpan> speed_spans(const std::vector<Vec2>& points, double speed,
                                   const std::vector<SpeedZone>& zones) {
  std::vector<DriveSpan> out;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Vec2 a = points[i], b = points[i + 1];
    if ((b - a).norm() <= 1e-12) continue;
    std::vector<double> cuts{0.0, 1.0};
    for (const SpeedZone& z : zones) boundary_crossings(a, b, z.polygon, cuts);
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    bool first = true;
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      const Vec2 mid = a + (b - a) * (0.5 * (cuts[k] + cuts[k + 1]));
      double v = speed;
      for (const SpeedZone& z : zones)
        if (locate(mid, z.polygon) == Side::inside) v = std::min(v, z.limit);
      const Vec2 to = k + 2 == cuts.size() ? b : Vec2(a + (b - a) * cuts[k + 1]);
      if (!first && out.back().speed == v) {
        out.back().to = to;  // same leg, same limit: one span
        continue;
      }
      out.push_back({first ? a : out.back().to, to, v});
      first = false;
    }
  }
  return out;
}

std::vector<Knot> drive_run(const std::vector<DriveSpan>& spans, const DriveDynamics& dyn,
                            double t0) {
  std::vector<Knot> out;
  double t = t0;
  if (spans.empty()) return out;
  if (!dyn.accelerates()) {
    for (const DriveSpan& sp : spans) {
      t += (sp.to - sp.from).norm() / sp.speed;
      out.push_back({t, sp.to});
    }
    return out;
  }
  const double a = dyn.accel, d = dyn.decel > 0.0 ? dyn.decel : dyn.accel;
  const double dt_max = sub_piece_seconds(std::max(a, d));
  const std::size_t n = spans.size();
  // Speeds where spans meet: at most both limits, then reachable forwards
  // (from rest at the start) and backwards (to rest at the end).
  std::vector<double> len(n), b(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) len[i] = (spans[i].to - spans[i].from).norm();
  for (std::size_t i = 1; i < n; ++i) b[i] = std::min(spans[i - 1].speed, spans[i].speed);
  for (std::size_t i = 0; i < n; ++i)
    b[i + 1] = std::min(b[i + 1], std::sqrt(b[i] * b[i] + 2.0 * a * len[i]));
  for (std::size_t i = n; i-- > 0;)
    b[i] = std::min(b[i], std::sqrt(b[i + 1] * b[i + 1] + 2.0 * d * len[i]));
  for (std::size_t i = 0; i < n; ++i) {
    const DriveSpan& sp = spans[i];
    const double L = len[i], v0 = b[i], v1 = b[i + 1];
    const Vec2 dir = (sp.to - sp.from) / L;
    const std::size_t before = out.size();
    // Peak speed: the limit, or where the speed-up and slow-down curves meet.
    double p =
        std::min(sp.speed, std::sqrt((2.0 * a * d * L + d * v0 * v0 + a * v1 * v1) / (a + d)));
    p = std::max({p, v0, v1});
    const double la = (p * p - v0 * v0) / (2.0 * a), ld = (p * p - v1 * v1) / (2.0 * d);
    const double lc = std::max(0.0, L - la - ld);
    auto phase = [&](double s0, double u0, double acc, double dur) {
      // Sub-pieces of equal duration, at most dt_max each (a phase of constant acceleration).
      const auto pieces = static_cast<std::size_t>(std::max(1.0, std::ceil(dur / dt_max - 1e-9)));
      for (std::size_t k = 1; k <= pieces; ++k) {
        const double tau = dur * static_cast<double>(k) / static_cast<double>(pieces);
        const double s = std::min(L, s0 + u0 * tau + 0.5 * acc * tau * tau);
        out.push_back({t + tau, sp.from + dir * s});
      }
      t += dur;
    };
    if (p > v0) phase(0.0, v0, a, (p - v0) / a);
    if (lc > 0.0) {
      t += lc / p;
      out.push_back({t, sp.from + dir * (la + lc)});
    }
    if (p > v1) phase(la + lc, p, -d, (p - v1) / d);
    if (out.size() == before) out.push_back({t, sp.to});  // rounding: a span without a phase
    out.back().p = sp.to;                                 // the span ends exactly at its point
  }
  return out;
}

double turn_seconds(const Vec2& a, const Vec2& b, double rate) {
  if (!(rate > 0.0)) return 0.0;
  const double ang = std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
  return ang / rate;
}

}  // namespace sitesim::planning
