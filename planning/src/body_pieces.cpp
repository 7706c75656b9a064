// A body's linear pieces with their shapes (body_pieces.h).
#include "body_pieces.h"

#include "sitesim/planning/machine.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sitesim::planning::detail {

std::vector<BodyPiece> body_pieces(const MovingBody& body, double worker_radius, double buffer,
                                   double t_lo, double t_hi, double t_stop) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<BodyPiece> out;
  if (!body.machine) {
    const BodyShape shape = body_shape(body, worker_radius, buffer);
    // A box's headings read later pieces (before any travel: the first
    // travel's), so only a disk's list is cut.
    const std::vector<MotionPiece> pieces =
        motion_pieces(body.trajectory, shape.boxed ? kInf : t_stop);
    const std::vector<Vec2> headings =
        shape.boxed ? piece_headings(pieces, body.initial_heading) : std::vector<Vec2>();
    // A box turning in place is, for that piece, the disk of R + its
    // half-diagonal, which holds it at every angle (docs/spacetime.md,
    // "Turning in place"). An accelerating body's slack is in shape.R.
    const std::vector<bool> turning = turning_pieces(pieces, headings, body.turns_in_place);
    out.reserve(pieces.size());
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      if (turning[k]) {
        const double R = shape.R + std::hypot(shape.ha, shape.hb);
        out.push_back(
            {pieces[k], Vec2(1.0, 0.0), 0.0, 0.0, R, std::hypot(shape.ha, shape.hb), 0.0, R});
        continue;
      }
      const Vec2 h = shape.boxed ? headings[k] : Vec2(1.0, 0.0);
      out.push_back({pieces[k], h, shape.ha, shape.hb, shape.R, 0.0, 0.0,
                     shape.R + std::hypot(shape.ha, shape.hb)});
      // Driven backwards, the zone moves rigidly with the box (its heading is
      // constant on the piece): the same motion shifted behind the rear.
      if (!pieces[k].reverse || shape.zone_ha <= 0.0) continue;
      MotionPiece zone = pieces[k];
      zone.pa += h * shape.zone_offset;
      out.push_back({zone, h, shape.zone_ha, shape.hb, shape.R, 0.0, 0.0,
                     shape.R + std::hypot(shape.zone_ha, shape.hb), BodyPart::reversing_zone});
    }
    return out;
  }
  const Machine& m = *body.machine;
  const double base = worker_radius + buffer, whole = base + m.extent(body.part);
  const Vec2 pivot = m.pivot();
  auto envelope = [&](double ta, double tb) {
    out.push_back({{ta, tb, pivot, Vec2::Zero()},
                   Vec2(1.0, 0.0),
                   0.0,
                   0.0,
                   whole,
                   m.extent(body.part),
                   0.0,
                   whole});
  };
  const auto& knots = body.trajectory.knots;
  const double a = knots.empty() ? kInf : std::max(knots.front().t, t_lo);
  const double b = knots.empty() ? -kInf : std::min(knots.back().t, t_hi);
  if (!(a < b)) {
    envelope(-kInf, kInf);
    out.back().part = body.part;
    return out;
  }
  envelope(-kInf, a);
  for (const PartSlice& s : m.slices(body.part, a, b)) {
    const double R = base + s.pose.radius + s.grow;
    out.push_back({{s.t0, s.t1, s.pose.centre, s.velocity},
                   s.pose.heading,
                   s.pose.ha,
                   s.pose.hb,
                   R,
                   s.pose.radius,
                   s.grow,
                   R + std::hypot(s.pose.ha, s.pose.hb)});
  }
  envelope(b, kInf);
  for (BodyPiece& bp : out)
    bp.part = body.part;  // every piece is of that part (its conflicts, its regions)
  return out;
}

}  // namespace sitesim::planning::detail
