#include "region_index.h"

#include "body_pieces.h"
#include "box_math.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <tuple>

namespace sitesim::planning::detail {
namespace bgi = boost::geometry::index;

namespace {

// The times of [ta, tb] at which the body's reference point is within `reach`
// of the box [lo, hi] in both coordinates (a slab test, grown by a relative
// 1e-9 so that rounding never drops a time it holds); empty when lo > hi.
// Every time at which the body is within `reach` of a point of the box is in it.
Interval near_box(const MotionPiece& mp, const Vec2& lo, const Vec2& hi, double reach) {
  const double r = reach * (1.0 + 1e-9) + 1e-9;
  Interval t{mp.ta, mp.tb};
  for (int c = 0; c < 2; ++c) {
    const double a = lo[c] - r - mp.pa[c], b = hi[c] + r - mp.pa[c];  // offsets of the slab
    if (mp.w[c] == 0.0) {
      if (a > 0.0 || b < 0.0) return {1.0, 0.0};
      continue;
    }
    const double t0 = a / mp.w[c], t1 = b / mp.w[c];
    const double slack = 1e-9 * (1.0 + std::abs(mp.ta));
    t.lo = std::max(t.lo, mp.ta + std::min(t0, t1) - slack);
    t.hi = std::min(t.hi, mp.ta + std::max(t0, t1) + slack);
  }
  return t;
}

}  // namespace

// The tree's time axis is clamped to [depart - 1, horizon + 1]: a monotone
// map of both the entries' and the queries' times keeps every overlap (it may
// add some, which the exact tests below drop). Clamped to +-kBigTime instead,
// the pieces parked before a body's first knot or after its last ones have
// centres 1e15 s apart, and the packing then splits the entries along time
// only (its axis is the longest edge of the centres' box): every leaf a time
// slab over the whole site, no spatial pruning at all.
Box3 RegionIndex::clamp_time(Box3 box) const {
  namespace bg = boost::geometry;
  bg::set<bg::min_corner, 2>(box, std::clamp(bg::get<bg::min_corner, 2>(box), t_lo_, t_hi_));
  bg::set<bg::max_corner, 2>(box, std::clamp(bg::get<bg::max_corner, 2>(box), t_lo_, t_hi_));
  return box;
}

RegionIndex::RegionIndex(const std::vector<MovingBody>& bodies, const RegionQuery& query)
    : t_lo_(finite_time(query.depart - 1.0)),
      t_hi_(std::max(t_lo_, finite_time(query.horizon + 1.0))),
      query_(query) {
  std::vector<Entry>& entries = entries_;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    pieces_.push_back(body_pieces(bodies[b], query.worker_radius, query.safety_buffer, -kBigTime,
                                  query.horizon, query.horizon));
    for (std::size_t k = 0; k < pieces_[b].size(); ++k) {
      const BodyPiece& bp = pieces_[b][k];
      const MotionPiece& mp = bp.mp;
      if (mp.ta > query.horizon) continue;
      entries.emplace_back(clamp_time(box3(mp.pa, mp.end(), bp.reach, mp.ta, mp.tb)), refs_.size());
      refs_.push_back({b, k});
    }
  }
}

void RegionIndex::query(const Box3& box, std::vector<Entry>& hits) const {
  namespace bg = boost::geometry;
  const double t0 = bg::get<bg::min_corner, 2>(box), t1 = bg::get<bg::max_corner, 2>(box);
  // Pack the entries starting by t1 (no later one meets the box), a quarter
  // of the window at least at a time (few bands to query).
  if (packed_ < entries_.size() && !(packed_until_ >= t1)) {
    packed_until_ = std::max(t1, (bands_.empty() ? t_lo_ : packed_until_) + 0.25 * (t_hi_ - t_lo_));
    const double until = packed_until_;
    const auto first = entries_.begin() + static_cast<std::ptrdiff_t>(packed_);
    const auto last = std::partition(first, entries_.end(), [until](const Entry& e) {
      return bg::get<bg::min_corner, 2>(e.first) <= until;
    });
    const std::size_t end = static_cast<std::size_t>(last - entries_.begin());
    Band band;
    for (auto it = first; it != last; ++it)
      band.max_end = std::max(band.max_end, bg::get<bg::max_corner, 2>(it->first));
    if (end > packed_) {
      band.tree = Tree(entries_.begin() + static_cast<std::ptrdiff_t>(packed_),
                       entries_.begin() + static_cast<std::ptrdiff_t>(end));
      bands_.push_back(std::move(band));
      packed_ = end;
    }
  }
  for (const Band& b : bands_)
    if (b.max_end >= t0) b.tree.query(bgi::intersects(box), std::back_inserter(hits));
}

std::vector<RegionPiece> RegionIndex::regions(const WorkerPath& path, double depart) const {
  return regions(path, depart, query_.horizon);
}

std::vector<RegionPiece> RegionIndex::regions(const WorkerPath& path, double depart,
                                              double until) const {
  return regions_after(path, depart, -kBigTime * 2.0, until);
}

std::vector<RegionPiece> RegionIndex::walk_regions(const WorkerPath& path, double depart) const {
  return regions_after(path, depart, -kBigTime * 2.0, depart + path.length() / query_.worker_speed,
                       0.0);
}

std::vector<RegionPiece> RegionIndex::regions_arriving_by(const WorkerPath& path, double depart,
                                                          double arrive) const {
  const double late = arrive - depart - path.length() / query_.worker_speed;
  return regions_after(path, depart, -kBigTime * 2.0, std::min(arrive, query_.horizon),
                       std::max(late, 0.0));
}

std::vector<RegionPiece> RegionIndex::regions_after(const WorkerPath& path, double depart,
                                                    double after, double until) const {
  return regions_after(path, depart, after, until, kBigTime * 2.0);
}

std::vector<RegionPiece> RegionIndex::regions_after(const WorkerPath& path, double depart,
                                                    double after, double until, double late) const {
  std::vector<RegionPiece> out;
  std::vector<Entry> hits;
  for (std::size_t j = 0; j < path.segment_count(); ++j) {
    const Vec2& a = path.points()[j];
    const Vec2& b = path.points()[j + 1];
    const double reach = depart + path.cum()[j] / query_.worker_speed;
    hits.clear();
    if (reach > until) break;  // no piece that starts by `until` is reached later
    // The worker leaves segment j by its walk's end + `late` at the latest.
    const double to = std::min(until, depart + path.cum()[j + 1] / query_.worker_speed + late);
    query(clamp_time(box3(a, b, 0.0, reach, to)), hits);
    const Vec2 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
    for (const Entry& h : hits) {
      const Ref& ref = refs_[h.second];
      const BodyPiece& bp = pieces_[ref.body][ref.piece];
      const MotionPiece& mp = bp.mp;
      // Only a piece whose body comes near the segment while the worker can be
      // on it: a region entirely before `reach` or after `to` meets no plan
      // (docs/spacetime.md, "The roadmap search"). A hit of the window up to
      // `after` as well was given by that call.
      const Interval near = near_box(mp, lo, hi, bp.reach);
      const double from = std::max(near.lo, reach);
      if (!(from <= std::min(near.hi, to))) continue;
      if (reach <= after && from <= std::min(near.hi, after)) continue;
      if (distance(Segment{a, b}, Segment{mp.pa, mp.end()}) >= bp.reach) continue;
      auto piece = bp.boxed()
                       ? make_piece(path, j, mp.pa, mp.w, mp.ta, mp.tb, bp.R, bp.h, bp.ha, bp.hb)
                       : make_piece(path, j, mp.pa, mp.w, mp.ta, mp.tb, bp.R);
      if (!piece) continue;
      piece->body = ref.body;
      piece->piece = ref.piece;
      piece->part = bp.part;
      out.push_back(*piece);
    }
  }
  std::sort(out.begin(), out.end(), [](const RegionPiece& x, const RegionPiece& y) {
    return std::tie(x.body, x.segment, x.piece) < std::tie(y.body, y.segment, y.piece);
  });
  return out;
}

bool RegionIndex::blocked_throughout(const Vec2& p, double t0, double t1) const {
  std::vector<std::pair<double, double>> spans;
  for (const Ref& ref : refs_) {
    const BodyPiece& bp = pieces_[ref.body][ref.piece];
    const MotionPiece& mp = bp.mp;
    const double R = bp.R;
    // |d0 - w (t - ta)| < R with d0 = p - pa: an open interval of t.
    if (mp.tb < t0 || mp.ta > t1) continue;
    const Vec2 d0 = p - mp.pa;
    double lo = mp.ta, hi = mp.tb;
    const double ww = mp.w.squaredNorm();
    if (bp.boxed()) {
      // dist(d0 - w (t - ta), box) < R: the rounded rectangle's chord.
      auto c = core_chord(bp.core(), R, d0, -mp.w);
      if (!c) continue;
      if (ww != 0.0) lo = std::max(lo, mp.ta + c->lo), hi = std::min(hi, mp.ta + c->hi);
    } else if (ww == 0.0) {
      if (d0.squaredNorm() >= R * R) continue;
    } else {
      const double mid = d0.dot(mp.w) / ww, perp2 = d0.squaredNorm() - mid * mid * ww;
      const double disc = (R * R - perp2) / ww;
      if (disc <= 0.0) continue;
      lo = std::max(lo, mp.ta + mid - std::sqrt(disc));
      hi = std::min(hi, mp.ta + mid + std::sqrt(disc));
    }
    if (lo < hi) spans.emplace_back(lo, hi);
  }
  std::sort(spans.begin(), spans.end());
  double covered = t0;
  for (const auto& [lo, hi] : spans) {
    if (!(lo < covered)) break;  // a free instant (open sets: touching ends leave one)
    covered = std::max(covered, hi);
    if (covered > t1) return true;
  }
  return false;
}

}  // namespace sitesim::planning::detail
