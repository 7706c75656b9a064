#include "region_index.h"

#include "box_math.h"

#include <algorithm>
#include <iterator>
#include <tuple>

namespace sitesim::planning::detail {
namespace bgi = boost::geometry::index;

RegionIndex::RegionIndex(const std::vector<MovingBody>& bodies, const RegionQuery& query) : query_(query) {
  std::vector<Entry>& entries = entries_;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const BodyShape shape = body_shape(bodies[b], query);
    const double R = shape.reach;
    shapes_.push_back(shape);
    pieces_.push_back(motion_pieces(bodies[b].trajectory));
    headings_.push_back(shape.boxed ? piece_headings(pieces_[b], bodies[b].initial_heading) : std::vector<Vec2>());
    for (std::size_t k = 0; k < pieces_[b].size(); ++k) {
      const MotionPiece& mp = pieces_[b][k];
      if (mp.ta > query.horizon) continue;
      entries.emplace_back(box3(mp.pa, mp.end(), R, mp.ta, mp.tb), refs_.size());
      refs_.push_back({b, k});
    }
  }
}

const RegionIndex::Tree& RegionIndex::tree() const {
  if (!built_) {
    tree_ = Tree(entries_.begin(), entries_.end());
    entries_ = {};
    built_ = true;
  }
  return tree_;
}

std::vector<RegionPiece> RegionIndex::regions(const WorkerPath& path, double depart) const {
  return regions(path, depart, query_.horizon);
}

std::vector<RegionPiece> RegionIndex::regions(const WorkerPath& path, double depart, double until) const {
  return regions_after(path, depart, -kBigTime * 2.0, until);
}

std::vector<RegionPiece> RegionIndex::walk_regions(const WorkerPath& path, double depart) const {
  return regions_after(path, depart, -kBigTime * 2.0, depart + path.length() / query_.worker_speed, true);
}

std::vector<RegionPiece> RegionIndex::regions_after(const WorkerPath& path, double depart, double after,
                                                    double until) const {
  return regions_after(path, depart, after, until, false);
}

std::vector<RegionPiece> RegionIndex::regions_after(const WorkerPath& path, double depart, double after, double until,
                                                    bool walk) const {
  std::vector<RegionPiece> out;
  std::vector<Entry> hits;
  for (std::size_t j = 0; j < path.segment_count(); ++j) {
    const Vec2& a = path.points()[j];
    const Vec2& b = path.points()[j + 1];
    const double reach = depart + path.cum()[j] / query_.worker_speed;
    hits.clear();
    if (reach > until) break;  // no piece that starts by `until` is reached later
    const double to = walk ? std::min(until, depart + path.cum()[j + 1] / query_.worker_speed) : until;
    tree().query(bgi::intersects(box3(a, b, 0.0, reach, to)), std::back_inserter(hits));
    // Hits of the window up to `after` too: every piece of the box whose time
    // starts by then (the box's time range meets [reach, after] as well).
    const bool seen = reach <= after;
    for (const Entry& h : hits) {
      if (seen && bg::get<bg::min_corner, 2>(h.first) <= after) continue;
      const Ref& ref = refs_[h.second];
      const MotionPiece& mp = pieces_[ref.body][ref.piece];
      const BodyShape& shape = shapes_[ref.body];
      if (distance(Segment{a, b}, Segment{mp.pa, mp.end()}) >= shape.reach) continue;
      PartCore parts[2];
      const int n = piece_parts(shape, shape.boxed ? headings_[ref.body][ref.piece] : Vec2(1.0, 0.0), mp.reverse, parts);
      for (int i = 0; i < n; ++i) {
        auto piece = part_piece(path, j, mp.pa, mp.w, mp.ta, mp.tb, shape, parts[i]);
        if (!piece) continue;
        piece->body = ref.body;
        piece->piece = ref.piece;
        out.push_back(*piece);
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const RegionPiece& x, const RegionPiece& y) {
    return std::tie(x.body, x.segment, x.piece, x.part) < std::tie(y.body, y.segment, y.piece, y.part);
  });
  return out;
}

bool RegionIndex::blocked_throughout(const Vec2& p, double t0, double t1) const {
  std::vector<std::pair<double, double>> spans;
  for (const Ref& ref : refs_) {
    const MotionPiece& mp = pieces_[ref.body][ref.piece];
    const BodyShape& shape = shapes_[ref.body];
    const double R = shape.R;
    // |d0 - w (t - ta)| < R with d0 = p - pa: an open interval of t.
    if (mp.tb < t0 || mp.ta > t1) continue;
    const Vec2 d0 = p - mp.pa;
    double lo = mp.ta, hi = mp.tb;
    const double ww = mp.w.squaredNorm();
    if (shape.boxed) {
      // dist(d0 - w (t - ta), part) < R: the rounded rectangle's chord, per part.
      PartCore parts[2];
      const int n = piece_parts(shape, headings_[ref.body][ref.piece], mp.reverse, parts);
      for (int i = 0; i < n; ++i) {
        auto c = core_chord(parts[i].core, R, d0 - parts[i].offset, -mp.w);
        if (!c) continue;
        double plo = mp.ta, phi = mp.tb;
        if (ww != 0.0) plo = std::max(plo, mp.ta + c->lo), phi = std::min(phi, mp.ta + c->hi);
        if (plo < phi) spans.emplace_back(plo, phi);
      }
      continue;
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
