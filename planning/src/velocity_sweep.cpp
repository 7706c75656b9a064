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
#include <utility>

namespace sitesim::planning::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kGap = 1e-9;       // tau gaps (s) narrower than this are closed
constexpr double kMargin = 2.5e-10;  // plan levels stay this far below a ceiling
constexpr double kTouch = 1e-12;     // a level may touch a floor by this much
constexpr double kPhi = 0.6180339887498949;
constexpr double kStartSlack = 1e-6;  // sweep_arrivals: a depart this far inside a chord's top waits it out

/// A chord in tau, empty when lo > hi.
struct Chord {
  double lo = kInf;
  double hi = -kInf;
  bool empty() const { return !(lo <= hi); }
};

/// A piece with its s-range, level bounds, end chords and argmax of hi.
struct Piece {
  const RegionPiece* rp = nullptr;
  double a = 0.0, b = 0.0;  // s-range (box, clipped to the segment and path)
  Chord ca, cb;             // closure chords at a and b
  double m = 0.0;           // argmax of hi on [a, b]
  bool m_done = false;
  std::uint32_t ka = 0, kb = 0;  // boundary indices of a and b
};

Chord raw_chord(const RegionPiece& p, double s, double v) {
  auto iv = p.t_interval(std::clamp(s, p.s0, p.s1));
  if (!iv) return {};
  return {iv->lo - s / v, iv->hi - s / v};
}

/// The closure chord at an end of the s-range: the open chord when it is not
/// empty (a clip edge), else the single point where the closure meets the
/// vertical: at fixed s, |e + u s - w t| is smallest at t = w.(e + u s)/|w|^2,
/// clamped to [t0, t1] (tangent point or clip corner).
Chord end_chord(const RegionPiece& p, double s, double v) {
  if (p.boxed()) {
    // A box's sides map to vertical edges (docs/spacetime.md, "Box bodies"):
    // at the s-range's end the closure chord is a segment, not a point.
    if (auto iv = p.closure_t_interval(std::clamp(s, p.s0, p.s1))) return {iv->lo - s / v, iv->hi - s / v};
  }
  Chord c = raw_chord(p, s, v);
  if (!c.empty()) return c;
  if (p.parked()) return {p.t0 - s / v, p.t1 - s / v};
  const Vec2 q = p.e + p.u * s;
  const double t = std::clamp(p.w.dot(q) / p.w.squaredNorm(), p.t0, p.t1);
  return {t - s / v, t - s / v};
}

struct Ctx {
  double v = 1.0;
  std::vector<Piece> ps;

  Chord chord(const Piece& P, double s) const {
    if (s <= P.a) return P.ca;
    if (s >= P.b) return P.cb;
    Chord c = raw_chord(*P.rp, s, v);
    if (c.empty()) return s - P.a < P.b - s ? P.ca : P.cb;  // rounding at an end
    return c;
  }
  double hi(const Piece& P, double s) const { return chord(P, s).hi; }
  double lo(const Piece& P, double s) const { return chord(P, s).lo; }

  /// argmax of the concave hi_P on [a, b], from closed-form candidates:
  /// between them hi_P is smooth (the ellipse's upper arc minus s/v, or the
  /// clip line t1 - s/v) without a stationary point, hence monotone, so the
  /// maximum is at one of them: the ends a, b, the ellipse's support point in
  /// direction (-1/v, 1) (the only stationary point of the arc), and the two
  /// places where the ellipse (or slanted band) meets the clip line t = t1
  /// (where hi switches between arc and clip line).
  double argmax(Piece& P) const {
    if (P.m_done) return P.m;
    P.m_done = true;
    const RegionPiece& p = *P.rp;
    if (p.parked()) return P.m = P.a;  // hi = t1 - s/v decreases
    if (p.boxed()) {
      // The rounded rectangle's preimage: its extreme point in direction (-1/v, 1).
      auto z = piece_argmax(p, -1.0 / v, 1.0);
      return P.m = z ? std::clamp(z->x(), P.a, P.b) : P.a;
    }
    double cand[5];
    int n = 0;
    cand[n++] = P.a;
    cand[n++] = P.b;
    const double det = -p.u.x() * p.w.y() + p.w.x() * p.u.y();
    if (std::abs(det) > 1e-9 * p.w.norm()) {
      const Vec2 row_s(-p.w.y() / det, p.w.x() / det), row_t(-p.u.y() / det, p.u.x() / det);
      const Vec2 g = row_s * (-1.0 / v) + row_t;  // J^-T n, n = (-1/v, 1)
      const double gn = g.norm();
      if (gn > 0.0) cand[n++] = -row_s.dot(p.e) + row_s.dot(g * (p.R / gn));
    }
    if (std::isfinite(p.t1)) {
      // |q + u s| = R with q = e - w t1 (u is a unit vector).
      const Vec2 q = p.e - p.w * p.t1;
      const double uq = p.u.dot(q), disc = uq * uq - q.squaredNorm() + p.R * p.R;
      if (disc >= 0.0) {
        cand[n++] = -uq - std::sqrt(disc);
        cand[n++] = -uq + std::sqrt(disc);
      }
    }
    double best = P.a, fbest = -kInf;
    for (int i = 0; i < n; ++i) {
      const double x = std::clamp(cand[i], P.a, P.b);
      const double f = hi(P, x);
      if (f > fbest) {
        fbest = f;
        best = x;
      }
    }
    return P.m = best;
  }
  /// max of hi_P on [sa, s] (sa <= s).
  double runmax(Piece& P, double sa, double s) {
    return hi(P, std::clamp(argmax(P), sa, s));
  }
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

/// True when the convex g dips below th somewhere on [a, b]. Golden section
/// with early exits: any value below th decides yes; the convexity lower bound
/// (secant lines through the four bracket points) at or above th decides no.
template <class G>
bool dips_below(G&& g, double a, double b, double th) {
  double fa = g(a);
  if (fa < th) return true;
  if (!(b > a)) return false;
  double fb = g(b);
  if (fb < th) return true;
  double x1 = b - kPhi * (b - a), x2 = a + kPhi * (b - a);
  double f1 = g(x1);
  if (f1 < th) return true;
  double f2 = g(x2);
  if (f2 < th) return true;
  for (int it = 0; it < 120; ++it) {
    if (std::isfinite(fa) && std::isfinite(f1) && std::isfinite(f2) && std::isfinite(fb) && x1 > a &&
        x2 > x1 && b > x2) {
      const double s12 = (f2 - f1) / (x2 - x1);
      const double left = std::min(f1, f1 + s12 * (a - x1));
      const double right = std::min(f2, f2 + s12 * (b - x2));
      const double mid = min_max_lines(a, fa, x1, f1, x2, f2, b, fb, x1, x2);
      if (std::min({left, right, mid}) >= th) return false;
    }
    if (b - a <= 1e-13 * (1.0 + std::abs(a) + std::abs(b))) break;
    if (f1 < f2 || (f1 == f2 && !std::isfinite(fa))) {
      b = x2;
      fb = f2;
      x2 = x1;
      f2 = f1;
      x1 = b - kPhi * (b - a);
      f1 = g(x1);
      if (f1 < th) return true;
    } else {
      a = x1;
      fa = f1;
      x1 = x2;
      f1 = f2;
      x2 = a + kPhi * (b - a);
      f2 = g(x2);
      if (f2 < th) return true;
    }
  }
  return std::min({fa, f1, f2, fb}) < th;
}

/// Sorted union of chords; chords closer than kGap merge.
void merge_into(std::vector<Chord>& v, std::vector<Chord>& out) {
  std::sort(v.begin(), v.end(), [](const Chord& x, const Chord& y) { return x.lo < y.lo; });
  out.clear();
  for (const Chord& c : v) {
    if (c.empty()) continue;
    if (!out.empty() && c.lo <= out.back().hi + kGap) {
      out.back().hi = std::max(out.back().hi, c.hi);
    } else {
      out.push_back(c);
    }
  }
}

/// One interval in one slab: floor at the slab start, at its end, and the
/// interval of the previous slab it came from.
struct Rec {
  std::int32_t parent = -1;
  double r0 = 0.0;
  double r_end = 0.0;
};

struct Live {
  double r;           // floor at the current boundary
  std::int32_t rec;   // record of the slab just finished (or -1 before s = 0)
};

/// Per lineage slab: floor pieces, ceiling pieces.
struct Slab {
  double a, b, r0;
  std::uint32_t b0, b1, c0, c1;  // ranges into the pools
};

/// The sweep with every level above `top_level` out of play: pieces entirely
/// above it are ignored and intervals whose floor exceeds it are dropped
/// (`cut` is set then). A plan found is optimal for the full problem too
/// (ignored pieces lie above every level of it); nullopt without `cut` means
/// no plan at all. Pieces of the bodies in `ignore` are left out.
/// With `finals` set, the plan is not built: every surviving interval at L is
/// stored instead (its floor and the lowest chord bottom above it, in tau).
std::optional<LevelPlan> sweep_core(const std::vector<RegionPiece>& pieces, double length, double v,
                                    double depart, double top_level, const std::vector<std::size_t>& ignore, bool& cut,
                                    std::vector<Interval>* finals = nullptr, double start_slack = 0.0) {
  cut = false;
  Ctx cx;
  cx.v = v;
  cx.ps.reserve(pieces.size());
  std::vector<double> bounds{0.0, length};
  bounds.reserve(2 * pieces.size() + 2);
  for (const RegionPiece& p : pieces) {
    if (std::find(ignore.begin(), ignore.end(), p.body) != ignore.end()) continue;
    Piece P;
    P.rp = &p;
    P.a = std::max({p.box.s_min, p.s0, 0.0});
    P.b = std::min({p.box.s_max, p.s1, length});
    if (!(P.a < P.b)) continue;
    const double ub = p.box.t_max - P.a / v, lb = p.box.t_min - P.b / v;
    if (ub <= depart || lb >= top_level) continue;  // never a floor or ceiling of a useful interval
    P.ca = end_chord(p, P.a, v);
    P.cb = end_chord(p, P.b, v);
    cx.ps.push_back(P);
    bounds.push_back(P.a);
    bounds.push_back(P.b);
  }
  std::sort(bounds.begin(), bounds.end());
  bounds.erase(std::unique(bounds.begin(), bounds.end()), bounds.end());
  const std::size_t nb = bounds.size();  // slabs 0 .. nb-2
  auto index_of = [&](double s) {
    return static_cast<std::uint32_t>(std::lower_bound(bounds.begin(), bounds.end(), s) - bounds.begin());
  };
  std::vector<std::uint32_t> order(cx.ps.size());
  for (std::size_t i = 0; i < cx.ps.size(); ++i) {
    cx.ps[i].ka = index_of(cx.ps[i].a);
    cx.ps[i].kb = index_of(cx.ps[i].b);
    order[i] = static_cast<std::uint32_t>(i);
  }
  std::sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) { return cx.ps[x].ka < cx.ps[y].ka; });

  // Scratch, reused across boundaries (no per-step allocation once grown).
  std::vector<std::uint32_t> active, ending;
  std::vector<Chord> act_chord, tmp, old_cl, new_cl;
  std::vector<double> act_mid2, act_up, act_dn, act_rm, up_max, dn_min;
  std::vector<std::uint32_t> by_mid;
  std::vector<Live> live, next_live;
  std::vector<Rec> recs;
  recs.reserve(4 * nb);
  std::vector<std::uint32_t> below;
  std::size_t next_piece = 0;

  // Active-set maintenance shared by the sweep and the reconstruction pass:
  // at boundary k, pieces with kb == k leave, pieces with ka == k join; the
  // chords of the new active set at bounds[k] land in act_chord.
  auto advance = [&](std::size_t k, std::size_t& next, std::vector<std::uint32_t>& act,
                     std::vector<std::uint32_t>* ended) {
    if (ended) ended->clear();
    std::size_t w = 0;
    for (std::uint32_t i : act) {
      if (cx.ps[i].kb == k) {
        if (ended) ended->push_back(i);
      } else {
        act[w++] = i;
      }
    }
    act.resize(w);
    for (; next < order.size() && cx.ps[order[next]].ka == k; ++next) act.push_back(order[next]);
    act_chord.resize(act.size());
    for (std::size_t j = 0; j < act.size(); ++j) act_chord[j] = cx.chord(cx.ps[act[j]], bounds[k]);
  };

  live.push_back({depart, -1});
  for (std::size_t k = 0; k + 1 < nb; ++k) {
    const double s = bounds[k];
    advance(k, next_piece, active, &ending);
    // Clusters before (spanning + ending) and after (spanning + starting) s.
    tmp.clear();
    for (std::size_t j = 0; j < active.size(); ++j) {
      if (cx.ps[active[j]].ka < k) tmp.push_back(act_chord[j]);
    }
    for (std::uint32_t i : ending) tmp.push_back(cx.ps[i].cb);
    merge_into(tmp, old_cl);
    tmp.assign(act_chord.begin(), act_chord.end());
    merge_into(tmp, new_cl);

    // New intervals: each old [r, C_old) minus the new clusters, by new gap.
    next_live.clear();
    std::size_t gap_of_last = SIZE_MAX;
    auto emit = [&](std::size_t gap, double g, std::int32_t parent) {
      if (!std::isfinite(g)) return;  // blocked for good (a body parks on the path)
      if (g > top_level) {
        cut = true;
        return;
      }
      if (gap == gap_of_last) return;  // same gap: the earlier (lower) floor wins
      gap_of_last = gap;
      recs.push_back({parent, g, g});
      next_live.push_back({g, static_cast<std::int32_t>(recs.size() - 1)});
    };
    for (const Live& L : live) {
      double C_old = kInf;
      if (k > 0) {
        bool dead = false;
        for (const Chord& c : old_cl) {
          if (c.hi <= L.r + kGap) continue;
          if (c.lo < L.r - kGap) dead = true;  // floor inside a chord (rounding at a pinch)
          C_old = c.lo;
          break;
        }
        if (dead) continue;
      }
      double x = L.r;
      std::size_t j = 0;
      while (j < new_cl.size() && new_cl[j].hi <= x) ++j;
      if (k == 0 && j < new_cl.size() && new_cl[j].lo < x && new_cl[j].hi - x <= start_slack) {
        x = new_cl[j].hi;  // a depart that rounding put just inside a chord's top: wait it out
        ++j;
      }
      for (;;) {
        const double end = j < new_cl.size() ? std::min(new_cl[j].lo, C_old) : C_old;
        if (end - x > kGap) emit(j, x, L.rec);
        if (k == 0) break;  // at s = 0 only the gap holding depart is reachable
        if (j >= new_cl.size() || new_cl[j].lo >= C_old) break;
        x = std::max(x, new_cl[j].hi);
        ++j;
        while (j < new_cl.size() && new_cl[j].hi <= x) ++j;
      }
    }
    if (next_live.empty()) return std::nullopt;

    // The slab [s, sb]: floors rise along Below pieces, Above pieces may pinch.
    const double sb = bounds[k + 1];
    // Per active piece: twice its chord's midpoint (Below / Above test), the
    // box bounds of hi and lo over the slab, and its runmax at sb (lazily).
    const std::size_t na = active.size();
    act_mid2.resize(na);
    act_up.resize(na);
    act_dn.resize(na);
    act_rm.assign(na, std::numeric_limits<double>::quiet_NaN());
    for (std::size_t j = 0; j < na; ++j) {
      const StBox& box = cx.ps[active[j]].rp->box;
      const double mid2 = act_chord[j].lo + act_chord[j].hi;
      act_mid2[j] = std::isnan(mid2) ? -kInf : mid2;  // a chord over all tau counts as Below (it lifts to +inf)
      act_up[j] = box.t_max - s / v;
      act_dn[j] = box.t_min - sb / v;
    }
    // The pieces by midpoint, with the running max of their upper bounds from
    // below and min of their lower bounds from above: an interval scans only
    // the Below pieces that can still lift it and the Above pieces that can
    // still come down to it, not every piece of a tall stack of gaps.
    by_mid.resize(na);
    for (std::size_t j = 0; j < na; ++j) by_mid[j] = static_cast<std::uint32_t>(j);
    std::sort(by_mid.begin(), by_mid.end(), [&](std::uint32_t x, std::uint32_t y) {
      return act_mid2[x] < act_mid2[y] || (act_mid2[x] == act_mid2[y] && x < y);
    });
    up_max.resize(na);
    dn_min.resize(na);
    for (std::size_t i = 0; i < na; ++i) up_max[i] = std::max(i ? up_max[i - 1] : -kInf, act_up[by_mid[i]]);
    for (std::size_t i = na; i-- > 0;) dn_min[i] = std::min(i + 1 < na ? dn_min[i + 1] : kInf, act_dn[by_mid[i]]);
    live.clear();
    for (const Live& L : next_live) {
      const double r0 = L.r;
      below.clear();
      double r_end = r0;
      // Above: midpoint over r0 (the chord is at or over the ceiling).
      const std::size_t first_above = static_cast<std::size_t>(
          std::upper_bound(by_mid.begin(), by_mid.end(), 2.0 * r0,
                           [&](double x, std::uint32_t j) { return x < act_mid2[j]; }) -
          by_mid.begin());
      for (std::size_t i = first_above; i-- > 0 && up_max[i] > r0;) {
        const std::uint32_t j = by_mid[i];
        if (act_up[j] <= r0) continue;  // can never lift the floor here
        if (std::isnan(act_rm[j])) act_rm[j] = cx.runmax(cx.ps[active[j]], s, sb);
        const double rm = act_rm[j];
        if (rm <= r0) continue;
        below.push_back(active[j]);
        r_end = std::max(r_end, rm);
      }
      if (!std::isfinite(r_end)) continue;  // blocked for good
      if (r_end > top_level) {
        cut = true;
        continue;
      }
      bool dies = false;
      for (std::size_t i = first_above; i < na && dn_min[i] < r_end + kGap && !dies; ++i) {
        const std::uint32_t j = by_mid[i];
        if (act_dn[j] >= r_end + kGap) continue;  // stays above the floor
        Piece& A = cx.ps[active[j]];
        auto loA = [&](double z) { return cx.lo(A, z); };
        if (!dips_below(loA, s, sb, r_end + kGap)) continue;
        if (dips_below([&](double z) { return loA(z) - r0; }, s, sb, kGap)) {
          dies = true;
          break;
        }
        for (std::size_t q = 0; q < below.size() && !dies; ++q) {
          Piece& P = cx.ps[below[q]];
          dies = dips_below([&](double z) { return loA(z) - cx.runmax(P, s, z); }, s, sb, kGap);
        }
      }
      if (dies) continue;
      recs[static_cast<std::size_t>(L.rec)].r_end = r_end;
      live.push_back({r_end, L.rec});
    }
    if (live.empty()) return std::nullopt;
  }

  if (finals) {
    // Every piece of the last slab ends at L: its closure chord there bounds the gaps.
    for (const Live& L : live) {
      double ceiling = kInf;
      for (std::uint32_t i : active) {
        const Chord& c = cx.ps[i].cb;
        if (!c.empty() && c.hi > L.r + kGap) ceiling = std::min(ceiling, c.lo);
      }
      finals->push_back({L.r, ceiling});
    }
    return std::nullopt;
  }
  // The answer: the lowest surviving floor at L (intervals are sorted by floor).
  const Live win = live.front();
  const double c_final = win.r;

  // Lineage, slab by slab.
  std::vector<std::int32_t> lin(nb - 1);
  {
    std::int32_t r = win.rec;
    for (std::size_t k = nb - 1; k-- > 0;) {
      lin[k] = r;
      r = recs[static_cast<std::size_t>(r)].parent;
    }
  }
  // Second pass: the floor and ceiling pieces of the lineage's interval per slab.
  std::vector<Slab> slabs(nb - 1);
  std::vector<std::uint32_t> floor_pool, ceil_pool;
  {
    std::vector<std::uint32_t> act;
    std::size_t next = 0;
    for (std::size_t k = 0; k + 1 < nb; ++k) {
      advance(k, next, act, nullptr);
      const double s = bounds[k], sb = bounds[k + 1];
      const double r0 = recs[static_cast<std::size_t>(lin[k])].r0;
      Slab& S = slabs[k];
      S.a = s;
      S.b = sb;
      S.r0 = r0;
      S.b0 = static_cast<std::uint32_t>(floor_pool.size());
      S.c0 = static_cast<std::uint32_t>(ceil_pool.size());
      for (std::size_t j = 0; j < act.size(); ++j) {
        const Chord& c = act_chord[j];
        Piece& P = cx.ps[act[j]];
        if (c.lo + c.hi > 2.0 * r0) {
          if (P.rp->box.t_min - sb / v < c_final + kGap) ceil_pool.push_back(act[j]);
        } else if (P.rp->box.t_max - s / v > r0 && cx.runmax(P, s, sb) > r0) {
          floor_pool.push_back(act[j]);
        }
      }
      S.b1 = static_cast<std::uint32_t>(floor_pool.size());
      S.c1 = static_cast<std::uint32_t>(ceil_pool.size());
    }
  }
  const std::size_t ns = slabs.size();
  auto floor_at = [&](std::size_t k, double s) {
    const Slab& S = slabs[k];
    double r = S.r0;
    for (std::uint32_t q = S.b0; q < S.b1; ++q) r = std::max(r, cx.runmax(cx.ps[floor_pool[q]], S.a, s));
    return r;
  };
  // Where the floor first exceeds level c, from (y, ky); done = reaches L.
  struct Reach {
    double y;
    std::size_t k;
    bool done;
  };
  auto reach = [&](double c, double y, std::size_t ky) -> Reach {
    for (std::size_t k = ky;; ++k) {
      const Slab& S = slabs[k];
      if (floor_at(k, S.b) <= c + kTouch) {
        if (k + 1 == ns) return {S.b, k, true};
        if (slabs[k + 1].r0 > c + kTouch) return {S.b, k, false};
        continue;
      }
      double lo = k == ky ? y : S.a, hi = S.b;
      for (int it = 0; it < 200 && hi - lo > 1e-14 * (1.0 + std::abs(hi)); ++it) {
        const double mid = 0.5 * (lo + hi);
        (floor_at(k, mid) <= c + kTouch ? lo : hi) = mid;
      }
      return {lo, k, false};
    }
  };
  // Level c from y on stays below every ceiling until the floor catches up.
  auto fits = [&](double c, double y, std::size_t ky) {
    const Reach R = reach(c, y, ky);
    for (std::size_t k = ky; k <= R.k; ++k) {
      const Slab& S = slabs[k];
      const double s0 = k == ky ? y : S.a, s1 = k == R.k ? R.y : S.b;
      for (std::uint32_t q = S.c0; q < S.c1; ++q) {
        Piece& A = cx.ps[ceil_pool[q]];
        if (A.rp->box.t_min - s1 / v >= c + kMargin) continue;
        if (dips_below([&](double z) { return cx.lo(A, z); }, s0, s1, c + kMargin)) return false;
      }
    }
    return true;
  };

  LevelPlan plan{{depart}, {}};
  double y = 0.0, c = depart;
  std::size_t ky = 0;
  for (int step = 0; step < 100000; ++step) {
    const Reach R = reach(c, y, ky);
    if (R.done) return plan;
    double next = c_final;
    if (!fits(c_final, R.y, R.k)) {
      // The highest level that fits, to 2 % of the climb (a slightly lower
      // step only costs another step; the bracket keeps lo feasible).
      double lo = c, hi = c_final;
      for (int it = 0; it < 100 && hi - lo > 0.02 * (hi - c) + 1e-13 * (1.0 + std::abs(hi)); ++it) {
        const double mid = 0.5 * (lo + hi);
        (fits(mid, R.y, R.k) ? lo : hi) = mid;
      }
      next = lo;
    }
    if (!(next > c)) break;  // no room in the channel (should not happen)
    plan.stops.push_back(R.y);
    plan.levels.push_back(next);
    y = R.y;
    ky = R.k;
    c = next;
  }
  // Fallback (not expected): step straight to the answer where the staircase stopped.
  if (plan.levels.back() < c_final) {
    plan.stops.push_back(y);
    plan.levels.push_back(c_final);
  }
  return plan;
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
  double max_bottom = depart;
  for (const RegionPiece& p : pieces) {
    const double lb = p.box.t_min - p.box.s_max / v;
    if (std::isfinite(lb)) max_bottom = std::max(max_bottom, lb);
  }
  for (double span = first_span;; span *= 2.0) {
    const double cutoff = depart + span >= max_bottom ? top_level : depart + span;
    bool cut = false;
    auto plan = sweep_core(pieces, length, v, depart, cutoff, ignore, cut);
    if (plan || !cut || cutoff >= top_level) return plan;
  }
}

}  // namespace sitesim::planning::detail

namespace sitesim::planning::detail {

std::vector<Interval> sweep_arrivals(const std::vector<RegionPiece>& pieces, double length, double v, double depart,
                                     double horizon) {
  std::vector<Interval> finals;
  const double top_level = horizon - length / v;
  if (!(depart <= top_level) || !(length > 0.0)) return finals;
  bool cut = false;
  // The depart is an arrival computed at the far end of another arc: there the
  // same chord, computed along another segment, may end a rounding later.
  sweep_core(pieces, length, v, depart, top_level, {}, cut, &finals, kStartSlack);
  return finals;
}

}  // namespace sitesim::planning::detail

namespace sitesim::planning::detail {

double gap_ceiling(const std::vector<RegionPiece>& pieces, double length, double v, double floor, double horizon) {
  // The pieces sweep_core keeps in its last slab (s-range ending at length,
  // not entirely below floor nor above the top level) and its rule for the
  // finals' ceilings.
  const double top_level = horizon - length / v;
  double ceiling = kInf;
  for (const RegionPiece& p : pieces) {
    const double a = std::max({p.box.s_min, p.s0, 0.0});
    const double b = std::min({p.box.s_max, p.s1, length});
    if (!(a < b) || b != length) continue;
    const double ub = p.box.t_max - a / v, lb = p.box.t_min - b / v;
    if (ub <= floor || lb >= top_level) continue;
    const Chord c = end_chord(p, b, v);
    if (!c.empty() && c.hi > floor + kGap) ceiling = std::min(ceiling, c.lo);
  }
  return ceiling;
}

}  // namespace sitesim::planning::detail
