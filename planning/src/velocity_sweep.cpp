// Exact earliest-arrival STOP/MOVE planning by a sweep over arc length s in
// the (s, tau = t - s/v) plane (docs/spacetime.md, "Exact sweep (sweep_levels)").
//
// Why it is exact (the short argument; the doc has it in full):
//  * A piece P is convex in (s, t), hence in (s, tau); its vertical chord at s is
//    the open interval (lo_P(s), hi_P(s)), lo_P convex, hi_P concave on the
//    piece's s-range [a_P, b_P] and non-empty inside it.
//  * The reachable set on the vertical at s is a union of intervals [r, C): a
//    reachable point can always go up until the lowest chord bottom C above it.
//  * Slabs: between consecutive values of {0, L, a_P, b_P} no piece starts or
//    ends, so every piece present spans the slab and its chord never vanishes
//    inside it. An interval's pieces are Below (chord <= r0 at the slab start)
//    or Above (chord >= C); a right/up path started in the gap stays above every
//    Below piece (it cannot cross a piece that is present all the way) and below
//    every Above piece. Hence the lowest reachable tau is
//    r(s) = max(r0, max_{P Below} runmax_P(s)), runmax_P(s) = max of hi_P on
//    [slab start, s] (the path that climbs along that curve is free as long as
//    it stays below every lo_A), and the interval dies exactly when
//    r(s) >= lo_A(s) for some A Above. As a max of maxima this needs no crossing
//    detection between Below pieces; per pair, lo_A - runmax_P is convex, so
//    "does it dip below 0 on the slab" is decided robustly from closed-form
//    chords (golden section with convexity lower bounds).
//  * No new gap opens inside a slab that is reachable: a gap opening between two
//    pieces that separate is bounded below by a piece present since the slab
//    start, so it is only reachable from above (impossible) or the left (it
//    does not exist there).
//  * At a slab boundary s_b: first the pieces starting at s_b are added (their
//    chords cut the intervals; a part above a new chord is reachable by going up
//    just before s_b), then the pieces ending at s_b are removed (an interval's
//    gap extends up to the next chord; intervals in one gap merge, the lower
//    floor wins). Adding first matters for pieces glued across a path vertex.
//  * At s = L the lowest surviving floor is tau*. Intervals never cross, so the
//    lowest one is the answer.
// The plan follows the winning interval's lineage: a staircase inside the
// channel between its floor r(s) and ceiling C(s) (go up as high as the
// channel allows, at most to tau*, move until the floor catches up, repeat);
// without a ceiling in the way this is "wait where the floor starts rising,
// until tau*, then move".
#include "velocity_internal.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace sitesim::planning::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Tolerances, in seconds of tau.
constexpr double kGap = 1e-9;        // tau gaps narrower than this are closed
constexpr double kMargin = 2.5e-10;  // plan levels stay this far below a ceiling
constexpr double kTouch = 1e-12;     // a level may touch a floor by this much
constexpr double kStartSlack =
    1e-6;  // sweep_arrivals: a depart this far inside a chord's top waits it out

// Limits of the numerics: iteration counts and the relative widths at which
// a bracket counts as closed.
constexpr double kPhi = 0.6180339887498949;  // golden-section ratio
constexpr int kGoldenSteps = 120;       // dips_below: steps before the bracket is read as it is
constexpr double kGoldenWidth = 1e-13;  // dips_below: bracket width, relative to 1 + |ends|
constexpr int kFloorBisections = 200;   // Staircase::reach: where the floor crosses a level
constexpr double kFloorWidth = 1e-14;   // ... relative to 1 + |s|
constexpr int kLevelBisections = 100;   // Staircase: the highest level that fits
constexpr double kLevelShare = 0.02;    // ... to this share of the climb
constexpr double kLevelWidth = 1e-13;   // ... or this width relative to 1 + |level|
constexpr int kMaxStairs = 100000;      // Staircase: steps before the fallback
constexpr double kSingularJacobian =
    1e-9;  // piece peak: (u, w) this close to parallel has no arc point

/// A chord in tau, empty when lo > hi.
struct Chord {
  double lo = kInf;
  double hi = -kInf;
  bool empty() const { return !(lo <= hi); }
};

Chord raw_chord(const RegionPiece& region, double s, double speed) {
  auto iv = region.t_interval(std::clamp(s, region.s0, region.s1));
  if (!iv) return {};
  return {iv->lo - s / speed, iv->hi - s / speed};
}

/// The closure chord at an end of the s-range: the open chord when it is not
/// empty (a clip edge), else the single point where the closure meets the
/// vertical: at fixed s, |e + u s - w t| is smallest at t = w.(e + u s)/|w|^2,
/// clamped to [t0, t1] (tangent point or clip corner).
Chord closure_chord(const RegionPiece& region, double s, double speed) {
  if (region.boxed()) {
    // A box's sides map to vertical edges (docs/spacetime.md, "Box bodies"):
    // at the s-range's end the closure chord is a segment, not a point.
    if (auto iv = region.closure_t_interval(std::clamp(s, region.s0, region.s1))) {
      return {iv->lo - s / speed, iv->hi - s / speed};
    }
  }
  Chord chord = raw_chord(region, s, speed);
  if (!chord.empty()) return chord;
  if (region.parked()) return {region.t0 - s / speed, region.t1 - s / speed};
  const Vec2 q = region.e + region.u * s;
  const double t = std::clamp(region.w.dot(q) / region.w.squaredNorm(), region.t0, region.t1);
  return {t - s / speed, t - s / speed};
}

/// The part of the path [0, length] where a piece can matter to intervals
/// whose floors lie in (floor, top_level): its box clipped to the segment and
/// the path, nullopt when that is empty, entirely below floor or entirely at
/// or above top_level.
struct SRange {
  double start, end;
};
std::optional<SRange> useful_range(const RegionPiece& region, double length, double speed,
                                   double floor, double top_level) {
  const SRange range{std::max({region.box.s_min, region.s0, 0.0}),
                     std::min({region.box.s_max, region.s1, length})};
  if (!(range.start < range.end)) return std::nullopt;
  const double highest_top = region.box.t_max - range.start / speed;
  const double lowest_bottom = region.box.t_min - range.end / speed;
  if (highest_top <= floor || lowest_bottom >= top_level) return std::nullopt;
  return range;
}

/// A piece in play: its s-range, the closure chords at its ends, the
/// boundaries they fall on and (once asked) where its chord top peaks.
struct Piece {
  const RegionPiece* region = nullptr;
  double start = 0.0, end = 0.0;
  Chord start_chord, end_chord;
  std::uint32_t first_boundary = 0, last_boundary = 0;
  double peak = 0.0;  // argmax of hi on [start, end], valid once peak_known
  bool peak_known = false;
};

/// Chords of the pieces in tau = t - s / speed.
class PieceChords {
 public:
  explicit PieceChords(double speed) : speed_(speed) {}
  double speed() const { return speed_; }

  Chord chord(const Piece& piece, double s) const {
    if (s <= piece.start) return piece.start_chord;
    if (s >= piece.end) return piece.end_chord;
    Chord c = raw_chord(*piece.region, s, speed_);
    if (c.empty())
      return s - piece.start < piece.end - s ? piece.start_chord
                                             : piece.end_chord;  // rounding at an end
    return c;
  }
  double hi(const Piece& piece, double s) const { return chord(piece, s).hi; }
  double lo(const Piece& piece, double s) const { return chord(piece, s).lo; }

  /// max of hi on [from, to] (from <= to): hi is concave, so it is hi at the
  /// peak clamped into the range.
  double running_max(Piece& piece, double from, double to) const {
    return hi(piece, std::clamp(peak(piece), from, to));
  }

 private:
  /// argmax of the concave hi on [start, end], from closed-form candidates:
  /// between them hi is smooth (the ellipse's upper arc minus s/v, or the
  /// clip line t1 - s/v) without a stationary point, hence monotone, so the
  /// maximum is at one of them: the ends, the ellipse's support point in
  /// direction (-1/v, 1) (the only stationary point of the arc), and the two
  /// places where the ellipse (or slanted band) meets the clip line t = t1
  /// (where hi switches between arc and clip line).
  double peak(Piece& piece) const {
    if (!piece.peak_known) {
      piece.peak = find_peak(piece);
      piece.peak_known = true;
    }
    return piece.peak;
  }
  double find_peak(const Piece& piece) const {
    const RegionPiece& region = *piece.region;
    if (region.parked()) return piece.start;  // hi = t1 - s/v decreases
    if (region.boxed()) {
      // The rounded rectangle's preimage: its extreme point in direction (-1/v, 1).
      auto extreme = piece_argmax(region, -1.0 / speed_, 1.0);
      return extreme ? std::clamp(extreme->x(), piece.start, piece.end) : piece.start;
    }
    double candidates[5];
    int count = 0;
    candidates[count++] = piece.start;
    candidates[count++] = piece.end;
    const Vec2& u = region.u;
    const Vec2& w = region.w;
    const double det = -u.x() * w.y() + w.x() * u.y();
    if (std::abs(det) > kSingularJacobian * w.norm()) {
      const Vec2 row_s(-w.y() / det, w.x() / det), row_t(-u.y() / det, u.x() / det);
      const Vec2 normal = row_s * (-1.0 / speed_) + row_t;  // J^-T n, n = (-1/v, 1)
      const double normal_length = normal.norm();
      if (normal_length > 0.0) {
        candidates[count++] = -row_s.dot(region.e) + row_s.dot(normal * (region.R / normal_length));
      }
    }
    if (std::isfinite(region.t1)) {
      // |q + u s| = R with q = e - w t1 (u is a unit vector).
      const Vec2 q = region.e - w * region.t1;
      const double uq = u.dot(q), disc = uq * uq - q.squaredNorm() + region.R * region.R;
      if (disc >= 0.0) {
        candidates[count++] = -uq - std::sqrt(disc);
        candidates[count++] = -uq + std::sqrt(disc);
      }
    }
    double best = piece.start, best_hi = -kInf;
    for (int i = 0; i < count; ++i) {
      const double s = std::clamp(candidates[i], piece.start, piece.end);
      const double value = hi(piece, s);
      if (value > best_hi) {
        best_hi = value;
        best = s;
      }
    }
    return best;
  }

  double speed_;
};

/// Lower bound over [x, y] of the max of two lines (through the given points).
double min_max_lines(double xa, double fa, double xb, double fb, double xc, double fc, double xd,
                     double fd, double x, double y) {
  const double s1 = (fb - fa) / (xb - xa), s2 = (fd - fc) / (xd - xc);
  auto h = [&](double z) { return std::max(fa + s1 * (z - xa), fc + s2 * (z - xc)); };
  double best = std::min(h(x), h(y));
  if (s1 != s2) {
    const double z = (fc - fa + s1 * xa - s2 * xc) / (s1 - s2);
    if (z > x && z < y) best = std::min(best, h(z));
  }
  return best;
}

/// True when the convex g dips below threshold somewhere on [a, b]. Golden
/// section with early exits: any value below threshold decides yes; the
/// convexity lower bound (secant lines through the four bracket points) at or
/// above threshold decides no.
template <class G>
bool dips_below(G&& g, double a, double b, double threshold) {
  double fa = g(a);
  if (fa < threshold) return true;
  if (!(b > a)) return false;
  double fb = g(b);
  if (fb < threshold) return true;
  double x1 = b - kPhi * (b - a), x2 = a + kPhi * (b - a);
  double f1 = g(x1);
  if (f1 < threshold) return true;
  double f2 = g(x2);
  if (f2 < threshold) return true;
  for (int step = 0; step < kGoldenSteps; ++step) {
    if (std::isfinite(fa) && std::isfinite(f1) && std::isfinite(f2) && std::isfinite(fb) &&
        x1 > a && x2 > x1 && b > x2) {
      const double s12 = (f2 - f1) / (x2 - x1);
      const double left = std::min(f1, f1 + s12 * (a - x1));
      const double right = std::min(f2, f2 + s12 * (b - x2));
      const double mid = min_max_lines(a, fa, x1, f1, x2, f2, b, fb, x1, x2);
      if (std::min({left, right, mid}) >= threshold) return false;
    }
    if (b - a <= kGoldenWidth * (1.0 + std::abs(a) + std::abs(b))) break;
    if (f1 < f2 || (f1 == f2 && !std::isfinite(fa))) {
      b = x2;
      fb = f2;
      x2 = x1;
      f2 = f1;
      x1 = b - kPhi * (b - a);
      f1 = g(x1);
      if (f1 < threshold) return true;
    } else {
      a = x1;
      fa = f1;
      x1 = x2;
      f1 = f2;
      x2 = a + kPhi * (b - a);
      f2 = g(x2);
      if (f2 < threshold) return true;
    }
  }
  return std::min({fa, f1, f2, fb}) < threshold;
}

/// Sorted union of chords; chords closer than kGap merge. `chords` is sorted in place.
void merge_into(std::vector<Chord>& chords, std::vector<Chord>& out) {
  std::sort(chords.begin(), chords.end(),
            [](const Chord& x, const Chord& y) { return x.lo < y.lo; });
  out.clear();
  for (const Chord& c : chords) {
    if (c.empty()) continue;
    if (!out.empty() && c.lo <= out.back().hi + kGap) {
      out.back().hi = std::max(out.back().hi, c.hi);
    } else {
      out.push_back(c);
    }
  }
}

/// What one sweep is asked. Every level above top_level is out of play:
/// pieces entirely above it are ignored and intervals whose floor exceeds it
/// are dropped (LevelSweep::cut() tells). At s = 0 a depart at most
/// start_slack below the top of a chord waits that top out.
struct SweepQuery {
  double length = 0.0;
  double speed = 1.0;
  double depart = 0.0;
  double top_level = kInf;
  double start_slack = 0.0;
};

/// The pieces present over the slab after a boundary, and their chords at
/// that boundary; next_joining indexes the pieces ordered by first boundary.
struct ActiveSet {
  std::vector<std::uint32_t> pieces;
  std::vector<Chord> chords;
  std::size_t next_joining = 0;
};

/// One interval in one slab: its floor at the slab start and the interval of
/// the previous slab it came from (-1 at s = 0).
struct IntervalRecord {
  std::int32_t parent = -1;
  double floor_start = 0.0;
};

/// An interval alive at the current boundary.
struct LiveInterval {
  double floor;
  std::int32_t record;  // record of the slab just finished (or -1 before s = 0)
};

/// A piece present over the slab being crossed: twice its chord's midpoint at
/// the slab start (Below / Above test), the box bounds of its chord's top
/// (at the start) and bottom (at the end) and, once asked, its running max
/// of hi at the slab end.
struct SlabPiece {
  double mid2;
  double top_bound;
  double bottom_bound;
  double running_max;
};

/// The winning interval's channel in one slab: its floor at the start, the
/// pieces that may lift that floor and those that may come down to a level.
struct ChannelSlab {
  double start, end, floor_start;
  std::uint32_t floors_begin, floors_end;      // into Channel::floor_pieces
  std::uint32_t ceilings_begin, ceilings_end;  // into Channel::ceiling_pieces
};

/// The sweep (docs/spacetime.md, "Exact sweep (sweep_levels)"), in phases:
/// the constructor gathers the pieces in play and the slab boundaries;
/// sweep() carries the reachable intervals boundary by boundary
/// (split_at_boundary) and slab by slab (cross_slab); then either
/// final_gaps() lists every surviving interval at s = length, or plan()
/// follows the lowest one's lineage back and builds its staircase.
class LevelSweep {
 public:
  LevelSweep(const std::vector<RegionPiece>& regions, const std::vector<std::size_t>& ignore,
             const SweepQuery& query);

  /// False when no interval reaches s = length.
  bool sweep();
  /// True when some interval was dropped for lying above top_level: a failed
  /// sweep then says nothing about the full problem.
  bool cut() const { return cut_; }
  /// After a successful sweep: every surviving interval at s = length (its
  /// floor and the lowest chord bottom above it, in tau).
  std::vector<Interval> final_gaps() const;
  /// After a successful sweep: the plan of the lowest surviving interval.
  LevelPlan plan();

 private:
  std::uint32_t boundary_of(double s) const;
  /// Boundary k: pieces whose last boundary is k leave (into `ended`), those
  /// whose first boundary is k join; their chords at the boundary are stored.
  void advance(std::size_t boundary, ActiveSet& set, std::vector<std::uint32_t>* ended) const;
  /// The intervals just after boundary k: each live one minus the chords of
  /// the pieces joining there. False when none is left.
  bool split_at_boundary(std::size_t boundary);
  void split_interval(const LiveInterval& interval, std::size_t boundary);
  void add_interval(std::size_t gap, double floor, std::int32_t parent);
  /// Across the slab after boundary k: floors rise along Below pieces, Above
  /// pieces may pinch an interval shut. False when none is left.
  bool cross_slab(std::size_t boundary);
  void measure_slab(double start, double end);
  /// The floor at the slab end, nullopt when the interval dies in the slab.
  std::optional<double> carry(double floor_start, double start, double end);
  bool pinched(Piece& above, double floor_start, double floor_end, double start, double end);

  SweepQuery query_;
  PieceChords chords_;
  std::vector<Piece> pieces_;
  std::vector<double> boundaries_;  // sorted {0, length, every piece's ends}: slabs lie between
  std::vector<std::uint32_t> by_first_;  // pieces ordered by first boundary
  bool cut_ = false;

  // Sweep state; scratch reused across boundaries (no per-step allocation once grown).
  ActiveSet active_;
  std::vector<std::uint32_t> ending_;
  std::vector<Chord> scratch_, old_clusters_, new_clusters_;
  std::vector<LiveInterval> live_, next_live_;
  std::vector<IntervalRecord> records_;
  std::size_t last_gap_ = 0;
  std::vector<SlabPiece> slab_pieces_;
  std::vector<std::uint32_t> by_mid_;       // slab pieces by midpoint
  std::vector<double> top_bound_below_;     // running max of top_bound over by_mid_ from below
  std::vector<double> bottom_bound_above_;  // running min of bottom_bound from above
  std::vector<std::uint32_t> lifting_;      // Below pieces lifting the interval being carried
};

LevelSweep::LevelSweep(const std::vector<RegionPiece>& regions,
                       const std::vector<std::size_t>& ignore, const SweepQuery& query)
    : query_(query), chords_(query.speed) {
  pieces_.reserve(regions.size());
  boundaries_ = {0.0, query.length};
  boundaries_.reserve(2 * regions.size() + 2);
  for (const RegionPiece& region : regions) {
    if (std::find(ignore.begin(), ignore.end(), region.body) != ignore.end()) continue;
    // Never a floor or ceiling of a useful interval otherwise.
    const auto range =
        useful_range(region, query.length, query.speed, query.depart, query.top_level);
    if (!range) continue;
    Piece piece;
    piece.region = &region;
    piece.start = range->start;
    piece.end = range->end;
    piece.start_chord = closure_chord(region, piece.start, query.speed);
    piece.end_chord = closure_chord(region, piece.end, query.speed);
    pieces_.push_back(piece);
    boundaries_.push_back(piece.start);
    boundaries_.push_back(piece.end);
  }
  std::sort(boundaries_.begin(), boundaries_.end());
  boundaries_.erase(std::unique(boundaries_.begin(), boundaries_.end()), boundaries_.end());
  by_first_.resize(pieces_.size());
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    pieces_[i].first_boundary = boundary_of(pieces_[i].start);
    pieces_[i].last_boundary = boundary_of(pieces_[i].end);
    by_first_[i] = static_cast<std::uint32_t>(i);
  }
  std::sort(by_first_.begin(), by_first_.end(), [&](std::uint32_t x, std::uint32_t y) {
    return pieces_[x].first_boundary < pieces_[y].first_boundary;
  });
  records_.reserve(4 * boundaries_.size());
}

std::uint32_t LevelSweep::boundary_of(double s) const {
  return static_cast<std::uint32_t>(std::lower_bound(boundaries_.begin(), boundaries_.end(), s) -
                                    boundaries_.begin());
}

void LevelSweep::advance(std::size_t boundary, ActiveSet& set,
                         std::vector<std::uint32_t>* ended) const {
  if (ended) ended->clear();
  std::size_t kept = 0;
  for (std::uint32_t i : set.pieces) {
    if (pieces_[i].last_boundary == boundary) {
      if (ended) ended->push_back(i);
    } else {
      set.pieces[kept++] = i;
    }
  }
  set.pieces.resize(kept);
  for (; set.next_joining < by_first_.size() &&
         pieces_[by_first_[set.next_joining]].first_boundary == boundary;
       ++set.next_joining) {
    set.pieces.push_back(by_first_[set.next_joining]);
  }
  set.chords.resize(set.pieces.size());
  for (std::size_t j = 0; j < set.pieces.size(); ++j) {
    set.chords[j] = chords_.chord(pieces_[set.pieces[j]], boundaries_[boundary]);
  }
}

bool LevelSweep::sweep() {
  cut_ = false;
  live_.push_back({query_.depart, -1});
  for (std::size_t boundary = 0; boundary + 1 < boundaries_.size(); ++boundary) {
    advance(boundary, active_, &ending_);
    if (!split_at_boundary(boundary)) return false;
    if (!cross_slab(boundary)) return false;
  }
  return true;
}

bool LevelSweep::split_at_boundary(std::size_t boundary) {
  // Clusters before (spanning + ending) and after (spanning + starting) the boundary.
  scratch_.clear();
  for (std::size_t j = 0; j < active_.pieces.size(); ++j) {
    if (pieces_[active_.pieces[j]].first_boundary < boundary) scratch_.push_back(active_.chords[j]);
  }
  for (std::uint32_t i : ending_) scratch_.push_back(pieces_[i].end_chord);
  merge_into(scratch_, old_clusters_);
  scratch_.assign(active_.chords.begin(), active_.chords.end());
  merge_into(scratch_, new_clusters_);

  next_live_.clear();
  last_gap_ = SIZE_MAX;
  for (const LiveInterval& interval : live_) split_interval(interval, boundary);
  return !next_live_.empty();
}

/// Each old [floor, ceiling) minus the new clusters, by new gap.
void LevelSweep::split_interval(const LiveInterval& interval, std::size_t boundary) {
  double old_ceiling = kInf;
  if (boundary > 0) {
    for (const Chord& c : old_clusters_) {
      if (c.hi <= interval.floor + kGap) continue;
      if (c.lo < interval.floor - kGap) return;  // floor inside a chord (rounding at a pinch)
      old_ceiling = c.lo;
      break;
    }
  }
  const std::vector<Chord>& clusters = new_clusters_;
  double floor = interval.floor;
  std::size_t gap = 0;
  while (gap < clusters.size() && clusters[gap].hi <= floor) ++gap;
  if (boundary == 0 && gap < clusters.size() && clusters[gap].lo < floor &&
      clusters[gap].hi - floor <= query_.start_slack) {
    floor = clusters[gap].hi;  // a depart that rounding put just inside a chord's top: wait it out
    ++gap;
  }
  for (;;) {
    const double gap_end =
        gap < clusters.size() ? std::min(clusters[gap].lo, old_ceiling) : old_ceiling;
    if (gap_end - floor > kGap) add_interval(gap, floor, interval.record);
    if (boundary == 0) break;  // at s = 0 only the gap holding depart is reachable
    if (gap >= clusters.size() || clusters[gap].lo >= old_ceiling) break;
    floor = std::max(floor, clusters[gap].hi);
    ++gap;
    while (gap < clusters.size() && clusters[gap].hi <= floor) ++gap;
  }
}

void LevelSweep::add_interval(std::size_t gap, double floor, std::int32_t parent) {
  if (!std::isfinite(floor)) return;  // blocked for good (a body parks on the path)
  if (floor > query_.top_level) {
    cut_ = true;
    return;
  }
  if (gap == last_gap_) return;  // same gap: the earlier (lower) floor wins
  last_gap_ = gap;
  records_.push_back({parent, floor});
  next_live_.push_back({floor, static_cast<std::int32_t>(records_.size() - 1)});
}

bool LevelSweep::cross_slab(std::size_t boundary) {
  const double start = boundaries_[boundary], end = boundaries_[boundary + 1];
  measure_slab(start, end);
  live_.clear();
  for (const LiveInterval& interval : next_live_) {
    if (const auto floor_end = carry(interval.floor, start, end))
      live_.push_back({*floor_end, interval.record});
  }
  return !live_.empty();
}

/// The slab pieces by midpoint, with the running max of their top bounds from
/// below and min of their bottom bounds from above: an interval scans only
/// the Below pieces that can still lift it and the Above pieces that can
/// still come down to it, not every piece of a tall stack of gaps.
void LevelSweep::measure_slab(double start, double end) {
  const std::size_t count = active_.pieces.size();
  slab_pieces_.resize(count);
  for (std::size_t j = 0; j < count; ++j) {
    const StBox& box = pieces_[active_.pieces[j]].region->box;
    const double mid2 = active_.chords[j].lo + active_.chords[j].hi;
    SlabPiece& sp = slab_pieces_[j];
    sp.mid2 =
        std::isnan(mid2) ? -kInf : mid2;  // a chord over all tau counts as Below (it lifts to +inf)
    sp.top_bound = box.t_max - start / query_.speed;
    sp.bottom_bound = box.t_min - end / query_.speed;
    sp.running_max = std::numeric_limits<double>::quiet_NaN();
  }
  by_mid_.resize(count);
  for (std::size_t j = 0; j < count; ++j) by_mid_[j] = static_cast<std::uint32_t>(j);
  std::sort(by_mid_.begin(), by_mid_.end(), [&](std::uint32_t x, std::uint32_t y) {
    return slab_pieces_[x].mid2 < slab_pieces_[y].mid2 ||
           (slab_pieces_[x].mid2 == slab_pieces_[y].mid2 && x < y);
  });
  top_bound_below_.resize(count);
  bottom_bound_above_.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    top_bound_below_[i] =
        std::max(i ? top_bound_below_[i - 1] : -kInf, slab_pieces_[by_mid_[i]].top_bound);
  }
  for (std::size_t i = count; i-- > 0;) {
    bottom_bound_above_[i] = std::min(i + 1 < count ? bottom_bound_above_[i + 1] : kInf,
                                      slab_pieces_[by_mid_[i]].bottom_bound);
  }
}

std::optional<double> LevelSweep::carry(double floor_start, double start, double end) {
  const std::size_t count = active_.pieces.size();
  lifting_.clear();
  double floor_end = floor_start;
  // Above: midpoint over floor_start (the chord is at or over the ceiling).
  const std::size_t first_above = static_cast<std::size_t>(
      std::upper_bound(by_mid_.begin(), by_mid_.end(), 2.0 * floor_start,
                       [&](double x, std::uint32_t j) { return x < slab_pieces_[j].mid2; }) -
      by_mid_.begin());
  for (std::size_t i = first_above; i-- > 0 && top_bound_below_[i] > floor_start;) {
    const std::uint32_t j = by_mid_[i];
    SlabPiece& sp = slab_pieces_[j];
    if (sp.top_bound <= floor_start) continue;  // can never lift the floor here
    if (std::isnan(sp.running_max))
      sp.running_max = chords_.running_max(pieces_[active_.pieces[j]], start, end);
    if (sp.running_max <= floor_start) continue;
    lifting_.push_back(active_.pieces[j]);
    floor_end = std::max(floor_end, sp.running_max);
  }
  if (!std::isfinite(floor_end)) return std::nullopt;  // blocked for good
  if (floor_end > query_.top_level) {
    cut_ = true;
    return std::nullopt;
  }
  for (std::size_t i = first_above; i < count && bottom_bound_above_[i] < floor_end + kGap; ++i) {
    const std::uint32_t j = by_mid_[i];
    if (slab_pieces_[j].bottom_bound >= floor_end + kGap) continue;  // stays above the floor
    if (pinched(pieces_[active_.pieces[j]], floor_start, floor_end, start, end))
      return std::nullopt;
  }
  return floor_end;
}

/// The interval dies when the floor r(s) = max(floor_start, running maxima of
/// the lifting pieces) meets the bottom of the Above piece: each difference is
/// convex, so each is a dips_below question.
bool LevelSweep::pinched(Piece& above, double floor_start, double floor_end, double start,
                         double end) {
  auto bottom = [&](double s) { return chords_.lo(above, s); };
  if (!dips_below(bottom, start, end, floor_end + kGap)) return false;
  if (dips_below([&](double s) { return bottom(s) - floor_start; }, start, end, kGap)) return true;
  for (std::uint32_t i : lifting_) {
    Piece& lifting = pieces_[i];
    if (dips_below([&](double s) { return bottom(s) - chords_.running_max(lifting, start, s); },
                   start, end, kGap)) {
      return true;
    }
  }
  return false;
}

std::vector<Interval> LevelSweep::final_gaps() const {
  // Every piece of the last slab ends at length: its closure chord there bounds the gaps.
  std::vector<Interval> finals;
  for (const LiveInterval& interval : live_) {
    double ceiling = kInf;
    for (std::uint32_t i : active_.pieces) {
      const Chord& c = pieces_[i].end_chord;
      if (!c.empty() && c.hi > interval.floor + kGap) ceiling = std::min(ceiling, c.lo);
    }
    finals.push_back({interval.floor, ceiling});
  }
  return finals;
}

/// The winning interval's channel, slab by slab, and the staircase inside it:
/// go up as high as the channel allows (at most to the answer), move until
/// the floor catches up, repeat.
class Staircase {
 public:
  Staircase(PieceChords& chords, std::vector<Piece>& pieces, double answer)
      : chords_(chords), pieces_(pieces), answer_(answer) {}

  void add_slab(double start, double end, double floor_start, const ActiveSet& active);
  LevelPlan build(double depart);

 private:
  /// Where the floor first exceeds a level, from (s, slab); at_end: it never
  /// does before s = length.
  struct Reach {
    double s;
    std::size_t slab;
    bool at_end;
  };
  double floor_at(std::size_t slab, double s) const;
  Reach reach(double level, double s, std::size_t slab) const;
  /// The level from (s, slab) on stays below every ceiling until the floor catches up.
  bool fits(double level, double s, std::size_t slab) const;

  PieceChords& chords_;
  std::vector<Piece>& pieces_;
  double answer_;
  std::vector<ChannelSlab> slabs_;
  std::vector<std::uint32_t> floor_pieces_, ceiling_pieces_;
};

void Staircase::add_slab(double start, double end, double floor_start, const ActiveSet& active) {
  ChannelSlab slab{start, end, floor_start, 0, 0, 0, 0};
  slab.floors_begin = static_cast<std::uint32_t>(floor_pieces_.size());
  slab.ceilings_begin = static_cast<std::uint32_t>(ceiling_pieces_.size());
  const double speed = chords_.speed();
  for (std::size_t j = 0; j < active.pieces.size(); ++j) {
    const Chord& c = active.chords[j];
    Piece& piece = pieces_[active.pieces[j]];
    if (c.lo + c.hi > 2.0 * floor_start) {
      if (piece.region->box.t_min - end / speed < answer_ + kGap)
        ceiling_pieces_.push_back(active.pieces[j]);
    } else if (piece.region->box.t_max - start / speed > floor_start &&
               chords_.running_max(piece, start, end) > floor_start) {
      floor_pieces_.push_back(active.pieces[j]);
    }
  }
  slab.floors_end = static_cast<std::uint32_t>(floor_pieces_.size());
  slab.ceilings_end = static_cast<std::uint32_t>(ceiling_pieces_.size());
  slabs_.push_back(slab);
}

double Staircase::floor_at(std::size_t slab, double s) const {
  const ChannelSlab& cs = slabs_[slab];
  double floor = cs.floor_start;
  for (std::uint32_t q = cs.floors_begin; q < cs.floors_end; ++q) {
    floor = std::max(floor, chords_.running_max(pieces_[floor_pieces_[q]], cs.start, s));
  }
  return floor;
}

Staircase::Reach Staircase::reach(double level, double s, std::size_t slab) const {
  for (std::size_t k = slab;; ++k) {
    const ChannelSlab& cs = slabs_[k];
    if (floor_at(k, cs.end) <= level + kTouch) {
      if (k + 1 == slabs_.size()) return {cs.end, k, true};
      if (slabs_[k + 1].floor_start > level + kTouch) return {cs.end, k, false};
      continue;
    }
    double below = k == slab ? s : cs.start, above = cs.end;
    for (int step = 0;
         step < kFloorBisections && above - below > kFloorWidth * (1.0 + std::abs(above)); ++step) {
      const double mid = 0.5 * (below + above);
      (floor_at(k, mid) <= level + kTouch ? below : above) = mid;
    }
    return {below, k, false};
  }
}

bool Staircase::fits(double level, double s, std::size_t slab) const {
  const Reach caught = reach(level, s, slab);
  const double speed = chords_.speed();
  for (std::size_t k = slab; k <= caught.slab; ++k) {
    const ChannelSlab& cs = slabs_[k];
    const double from = k == slab ? s : cs.start, to = k == caught.slab ? caught.s : cs.end;
    for (std::uint32_t q = cs.ceilings_begin; q < cs.ceilings_end; ++q) {
      Piece& ceiling = pieces_[ceiling_pieces_[q]];
      if (ceiling.region->box.t_min - to / speed >= level + kMargin) continue;
      if (dips_below([&](double z) { return chords_.lo(ceiling, z); }, from, to, level + kMargin))
        return false;
    }
  }
  return true;
}

LevelPlan Staircase::build(double depart) {
  LevelPlan plan{{depart}, {}};
  double s = 0.0, level = depart;
  std::size_t slab = 0;
  for (int stair = 0; stair < kMaxStairs; ++stair) {
    const Reach caught = reach(level, s, slab);
    if (caught.at_end) return plan;
    double next = answer_;
    if (!fits(answer_, caught.s, caught.slab)) {
      // The highest level that fits, to kLevelShare of the climb (a slightly
      // lower step only costs another step; the bracket keeps `low` feasible).
      double low = level, high = answer_;
      for (int step = 0;
           step < kLevelBisections &&
           high - low > kLevelShare * (high - level) + kLevelWidth * (1.0 + std::abs(high));
           ++step) {
        const double mid = 0.5 * (low + high);
        (fits(mid, caught.s, caught.slab) ? low : high) = mid;
      }
      next = low;
    }
    if (!(next > level)) break;  // no room in the channel (should not happen)
    plan.stops.push_back(caught.s);
    plan.levels.push_back(next);
    s = caught.s;
    slab = caught.slab;
    level = next;
  }
  // Fallback (not expected): step straight to the answer where the staircase stopped.
  if (plan.levels.back() < answer_) {
    plan.stops.push_back(s);
    plan.levels.push_back(answer_);
  }
  return plan;
}

LevelPlan LevelSweep::plan() {
  // The answer: the lowest surviving floor at length (intervals are sorted by floor).
  const LiveInterval winner = live_.front();
  const std::size_t slab_count = boundaries_.size() - 1;
  std::vector<std::int32_t> lineage(slab_count);
  for (std::int32_t record = winner.record, k = static_cast<std::int32_t>(slab_count); k-- > 0;) {
    lineage[static_cast<std::size_t>(k)] = record;
    record = records_[static_cast<std::size_t>(record)].parent;
  }
  // Second pass: the floor and ceiling pieces of the lineage's interval per slab.
  Staircase stairs(chords_, pieces_, winner.floor);
  ActiveSet active;
  for (std::size_t k = 0; k < slab_count; ++k) {
    advance(k, active, nullptr);
    stairs.add_slab(boundaries_[k], boundaries_[k + 1],
                    records_[static_cast<std::size_t>(lineage[k])].floor_start, active);
  }
  return stairs.build(query_.depart);
}

}  // namespace

std::optional<LevelPlan> sweep_levels(const std::vector<RegionPiece>& pieces, double length,
                                      double v, double depart, double horizon,
                                      const std::vector<std::size_t>& ignore, double first_span) {
  // A worker that starts inside a region has no plan: at s = 0 only the gap
  // holding depart is reachable, and there is none when depart lies inside an
  // open chord (a chord that merely ends at depart, a body that jumps away at
  // that instant, does not block it).
  const double top_level = horizon - length / v;  // highest useful floor
  if (!(depart <= top_level)) return std::nullopt;
  if (!(length > 0.0)) return LevelPlan{{depart}, {}};
  // Iterative deepening on the level: most plans wait little, and a cutoff
  // drops every piece and interval above it (the pieces of a long horizon).
  // Past the highest piece bottom a cutoff ignores nothing: then top_level.
  // The cutoff doubles: a pass costs about what its band of levels holds, so
  // the passes together cost at most twice the last, and the last at most
  // twice the band the plan needs (with steps of 4, up to four times: a
  // trip among swinging machines whose plan waits 36 s swept a 120 s band).
  // A plan found under a cutoff is optimal for the full problem too (ignored
  // pieces lie above every level of it).
  double max_bottom = depart;
  for (const RegionPiece& p : pieces) {
    const double lb = p.box.t_min - p.box.s_max / v;
    if (std::isfinite(lb)) max_bottom = std::max(max_bottom, lb);
  }
  for (double span = first_span;; span *= 2.0) {
    const double cutoff = depart + span >= max_bottom ? top_level : depart + span;
    LevelSweep sweep(pieces, ignore,
                     {.length = length, .speed = v, .depart = depart, .top_level = cutoff});
    if (sweep.sweep()) return sweep.plan();
    if (!sweep.cut() || cutoff >= top_level) return std::nullopt;
  }
}

std::vector<Interval> sweep_arrivals(const std::vector<RegionPiece>& pieces, double length,
                                     double v, double depart, double horizon) {
  const double top_level = horizon - length / v;
  if (!(depart <= top_level) || !(length > 0.0)) return {};
  // The depart is an arrival computed at the far end of another arc: there the
  // same chord, computed along another segment, may end a rounding later.
  LevelSweep sweep(pieces, {},
                   {.length = length,
                    .speed = v,
                    .depart = depart,
                    .top_level = top_level,
                    .start_slack = kStartSlack});
  if (!sweep.sweep()) return {};
  return sweep.final_gaps();
}

double gap_ceiling(const std::vector<RegionPiece>& pieces, double length, double v, double floor,
                   double horizon) {
  // The pieces LevelSweep keeps in its last slab (s-range ending at length,
  // not entirely below floor nor above the top level) and final_gaps()'s rule
  // for the ceilings.
  const double top_level = horizon - length / v;
  double ceiling = kInf;
  for (const RegionPiece& p : pieces) {
    const auto range = useful_range(p, length, v, floor, top_level);
    if (!range || range->end != length) continue;
    const Chord c = closure_chord(p, range->end, v);
    if (!c.empty() && c.hi > floor + kGap) ceiling = std::min(ceiling, c.lo);
  }
  return ceiling;
}

}  // namespace sitesim::planning::detail
