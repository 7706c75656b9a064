#include "sitesim/planning/forbidden_region.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <tuple>
#include <vector>

namespace sitesim::planning {
namespace {

/// A body driving straight through (x0, y0) at time tc with velocity vel.
MovingBody straight(const Vec2& through, const Vec2& vel, double tc, double radius) {
  return {
      "b", radius, {{{tc - 100.0, through - vel * 100.0}, {tc + 100.0, through + vel * 100.0}}}};
}

TEST(ForbiddenRegion, CrossingBlocksTheCrossingPointFor2ROverV) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(0.3, 2.8), speed(0.5, 3.0), rad(0.5, 3.0);
  for (int i = 0; i < 100; ++i) {
    const double th = angle(rng), V = speed(rng), rb = rad(rng), rw = 0.5;
    const WorkerPath path({Vec2(0, 0), Vec2(200, 0)});
    const auto body = straight(Vec2(100, 0), Vec2(std::cos(th), std::sin(th)) * V, 50.0, rb);
    const auto pieces = forbidden_regions(path, {body}, {rw, 0.0, 1.0, -1e9, 1e9});
    ASSERT_EQ(pieces.size(), 1u);
    const double R = rw + rb;
    auto window = pieces[0].t_interval(100.0);
    ASSERT_TRUE(window);
    EXPECT_NEAR(window->hi - window->lo, 2.0 * R / V, 1e-9);
    EXPECT_NEAR(pieces[0].box.s_max - pieces[0].box.s_min, 2.0 * R / std::sin(th), 1e-7);
  }
}

TEST(ForbiddenRegion, ParallelMotionIsASlantedBand) {
  const WorkerPath path({Vec2(0, 0), Vec2(100, 0)});
  const MovingBody body{"b", 1.0, {{{0.0, Vec2(0, 1)}, {50.0, Vec2(100, 1)}}}};  // 2 u/s, offset 1
  const auto pieces = forbidden_regions(path, {body}, {1.0, 0.0, 1.0, -1e9, 1e9});
  ASSERT_FALSE(pieces.empty());
  const RegionPiece& p = pieces[1];  // the moving piece (0 is parked before t = 0)
  ASSERT_FALSE(p.parked());
  for (double s : {20.0, 50.0, 80.0}) {
    auto w = p.t_interval(s);
    ASSERT_TRUE(w);
    EXPECT_NEAR(w->hi - w->lo, 2.0 * std::sqrt(3.0) / 2.0, 1e-9);  // 2 sqrt(R^2 - h^2) / V
    EXPECT_NEAR(0.5 * (w->hi + w->lo), s / 2.0, 1e-9);
  }
}

TEST(ForbiddenRegion, AParkedBodyIsAVerticalBand) {
  const WorkerPath path({Vec2(0, 0), Vec2(100, 0)});
  const MovingBody body{"b", 2.0, {{{0.0, Vec2(40, 1)}}}};
  const auto pieces = forbidden_regions(path, {body}, {1.0, 0.0, 1.0, 0.0, 1e9});
  ASSERT_EQ(pieces.size(), 2u);  // parked before and after its only knot
  const double half = std::sqrt(9.0 - 1.0);
  EXPECT_NEAR(pieces[1].box.s_min, 40.0 - half, 1e-9);
  EXPECT_NEAR(pieces[1].box.s_max, 40.0 + half, 1e-9);
  EXPECT_TRUE(std::isinf(pieces[1].box.t_max));
  EXPECT_TRUE(pieces[1].contains(40.0, 1e6));
}

struct RandomCase {
  WorkerPath path;
  std::vector<MovingBody> bodies;
};

RandomCase random_case(std::mt19937& rng) {
  std::uniform_real_distribution<double> xy(0.0, 30.0), sp(0.3, 3.0), rad(0.5, 2.5), st(0.0, 10.0);
  std::vector<Vec2> pts;
  for (int k = 0; k < 4; ++k) pts.emplace_back(xy(rng), xy(rng));
  RandomCase c{WorkerPath(pts), {}};
  for (int b = 0; b < 3; ++b) {
    RouteMotion m{{Vec2(xy(rng), xy(rng)), Vec2(xy(rng), xy(rng)), Vec2(xy(rng), xy(rng))},
                  sp(rng),
                  MotionPattern::back_and_forth,
                  st(rng),
                  std::nullopt,
                  0.0};
    c.bodies.push_back({"b" + std::to_string(b), rad(rng), route_trajectory(m, 80.0)});
  }
  return c;
}

TEST(ForbiddenRegion, PiecesAgreeWithDirectDistanceOnRandomSamples) {
  std::mt19937 rng(11);
  int inside = 0;
  for (int i = 0; i < 60; ++i) {
    const RandomCase c = random_case(rng);
    const auto pieces = forbidden_regions(c.path, c.bodies, {0.5, 0.2, 1.0, -1e9, 1e9});
    std::uniform_real_distribution<double> s_of(0.0, c.path.length()), t_of(-5.0, 90.0);
    for (int k = 0; k < 400; ++k) {
      const double s = s_of(rng), t = t_of(rng);
      for (std::size_t b = 0; b < c.bodies.size(); ++b) {
        const double R = 0.5 + c.bodies[b].radius + 0.2;
        const double d = (c.path.position(s) - c.bodies[b].trajectory.position(t)).norm();
        if (std::abs(d - R) < 1e-7) continue;
        bool in = false, in_box = false;
        for (const RegionPiece& p : pieces) {
          if (p.body != b) continue;
          in = in || p.contains(s, t);
          in_box = in_box ||
                   (s >= p.box.s_min && s <= p.box.s_max && t >= p.box.t_min && t <= p.box.t_max);
        }
        EXPECT_EQ(in, d < R) << "case " << i << " s=" << s << " t=" << t;
        if (d < R) {
          EXPECT_TRUE(in_box);
        }
        inside += d < R;
      }
    }
  }
  EXPECT_GT(inside, 500);  // the samples do hit regions
}

TEST(ForbiddenRegion, IndexFindsEveryPieceAnAllPairsLoopFinds) {
  std::mt19937 rng(12);
  for (int i = 0; i < 60; ++i) {
    const RandomCase c = random_case(rng);
    const double depart = 3.0, v = 1.5;
    const auto pieces = forbidden_regions(c.path, c.bodies, {0.5, 0.0, v, depart, 1e9});
    std::size_t brute = 0;
    for (std::size_t b = 0; b < c.bodies.size(); ++b) {
      const auto& kn = c.bodies[b].trajectory.knots;
      const double R = 0.5 + c.bodies[b].radius;
      for (std::size_t j = 0; j < c.path.segment_count(); ++j) {
        const double reach = depart + c.path.cum()[j] / v;
        auto count = [&](const Vec2& pa, const Vec2& w, double ta, double tb) {
          if (tb >= reach && make_piece(c.path, j, pa, w, ta, tb, R)) ++brute;
        };
        count(kn.front().p, Vec2::Zero(), -INFINITY, kn.front().t);
        for (std::size_t k = 0; k + 1 < kn.size(); ++k) {
          if (kn[k + 1].t > kn[k].t)
            count(kn[k].p, (kn[k + 1].p - kn[k].p) / (kn[k + 1].t - kn[k].t), kn[k].t, kn[k + 1].t);
        }
        count(kn.back().p, Vec2::Zero(), kn.back().t, INFINITY);
      }
    }
    EXPECT_EQ(pieces.size(), brute) << "case " << i;
  }
}

// piece_range in a slanted direction: the level range [min, max] of
// tau = t - s/v, which gives the least-exposure fallback its candidate waits.
TEST(ForbiddenRegion, LevelRangeMatchesSampling) {
  std::mt19937 rng(13);
  int checked = 0;
  for (int i = 0; i < 40; ++i) {
    const RandomCase c = random_case(rng);
    const double v = 1.2;
    const auto pieces = forbidden_regions(c.path, c.bodies, {0.5, 0.0, v, -1e9, 1e9});
    for (const RegionPiece& p : pieces) {
      if (std::isinf(p.box.t_max) || std::isinf(p.box.t_min)) continue;
      auto range = piece_range(p, -1.0 / v, 1.0);
      double lo = INFINITY, hi = -INFINITY;
      for (int x = 0; x <= 300; ++x) {
        const double s = p.box.s_min + (p.box.s_max - p.box.s_min) * x / 300.0;
        for (int y = 0; y <= 300; ++y) {
          const double t = p.box.t_min + (p.box.t_max - p.box.t_min) * y / 300.0;
          if (p.contains(s, t)) lo = std::min(lo, t - s / v), hi = std::max(hi, t - s / v);
        }
      }
      if (lo > hi) continue;
      ASSERT_TRUE(range);
      EXPECT_LE(range->lo, lo + 1e-9);
      EXPECT_GE(range->hi, hi - 1e-9);
      const double cell =
          (p.box.t_max - p.box.t_min) / 150.0 + (p.box.s_max - p.box.s_min) / (150.0 * v);
      EXPECT_LT(lo - range->lo, cell + 1e-9);
      EXPECT_LT(range->hi - hi, cell + 1e-9);
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);
}

TEST(ForbiddenRegion, MergesOverlappingBoxesOfOneBody) {
  RegionPiece a, b, c;
  a.box = {0, 2, 0, 2};
  b.box = {1, 3, 1, 3};
  c.box = {10, 11, 0, 1};
  const auto comps = merge_regions({a, b, c});
  ASSERT_EQ(comps.size(), 2u);
  EXPECT_DOUBLE_EQ(comps[0].box.s_max, 3.0);
  EXPECT_DOUBLE_EQ(comps[0].box.t_max, 3.0);
}

// Components against a brute-force union over every pair of boxes (same
// body, overlapping or touching within 1e-9), on random sets where one body
// crosses the path many times (many pieces on one s-range, as a shuttle over
// a long window gives) and boxes touch exactly or reach to infinity.
TEST(ForbiddenRegion, MergeEqualsThePairwiseUnion) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int multi = 0;
  for (int inst = 0; inst < 300; ++inst) {
    std::vector<RegionPiece> ps;
    const int n = 1 + static_cast<int>(rng() % 60);
    for (int i = 0; i < n; ++i) {
      RegionPiece p;
      p.body = rng() % 3;
      const double s0 = std::floor(20.0 * u(rng)), t0 = std::floor(50.0 * u(rng));
      p.box = {s0, s0 + 1.0 + std::floor(4.0 * u(rng)), t0, t0 + 1.0 + std::floor(3.0 * u(rng))};
      if (u(rng) < 0.05) p.box.t_max = std::numeric_limits<double>::infinity();
      if (u(rng) < 0.05) p.box.t_min = -std::numeric_limits<double>::infinity();
      ps.push_back(p);
    }
    std::vector<std::size_t> root(ps.size());
    for (std::size_t i = 0; i < ps.size(); ++i) root[i] = i;
    auto find = [&](std::size_t i) {
      while (root[i] != i) i = root[i];
      return i;
    };
    for (std::size_t i = 0; i < ps.size(); ++i)
      for (std::size_t j = 0; j < ps.size(); ++j) {
        const StBox &a = ps[i].box, &b = ps[j].box;
        if (ps[i].body == ps[j].body && a.s_min <= b.s_max + 1e-9 && b.s_min <= a.s_max + 1e-9 &&
            a.t_min <= b.t_max + 1e-9 && b.t_min <= a.t_max + 1e-9)
          root[find(i)] = find(j);
      }
    std::vector<RegionComponent> want;
    std::vector<std::size_t> slot(ps.size(), SIZE_MAX);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const std::size_t r = find(i);
      if (slot[r] == SIZE_MAX) {
        slot[r] = want.size();
        want.push_back({ps[i].body, ps[i].box});
        continue;
      }
      StBox& box = want[slot[r]].box;
      box.s_min = std::min(box.s_min, ps[i].box.s_min);
      box.s_max = std::max(box.s_max, ps[i].box.s_max);
      box.t_min = std::min(box.t_min, ps[i].box.t_min);
      box.t_max = std::max(box.t_max, ps[i].box.t_max);
    }
    std::sort(want.begin(), want.end(), [](const RegionComponent& a, const RegionComponent& b) {
      return std::tie(a.body, a.box.s_min, a.box.t_min, a.box.s_max, a.box.t_max) <
             std::tie(b.body, b.box.s_min, b.box.t_min, b.box.s_max, b.box.t_max);
    });
    auto got = merge_regions(ps);
    std::sort(got.begin(), got.end(), [](const RegionComponent& a, const RegionComponent& b) {
      return std::tie(a.body, a.box.s_min, a.box.t_min, a.box.s_max, a.box.t_max) <
             std::tie(b.body, b.box.s_min, b.box.t_min, b.box.s_max, b.box.t_max);
    });
    ASSERT_EQ(got.size(), want.size()) << inst;
    for (std::size_t k = 0; k < got.size(); ++k) {
      EXPECT_EQ(got[k].body, want[k].body) << inst;
      EXPECT_EQ(got[k].box.s_min, want[k].box.s_min) << inst;
      EXPECT_EQ(got[k].box.s_max, want[k].box.s_max) << inst;
      EXPECT_EQ(got[k].box.t_min, want[k].box.t_min) << inst;
      EXPECT_EQ(got[k].box.t_max, want[k].box.t_max) << inst;
    }
    multi += got.size() + 1 < ps.size();
  }
  EXPECT_GT(multi, 100);  // merges happen
}

}  // namespace
}  // namespace sitesim::planning

namespace sitesim::planning {
namespace {

// The box of an unclipped ellipse comes from a closed form (the support values
// of the ellipse), a clipped one from the clip polygon: both must equal the
// exact extremes piece_max computes through the polygon on random pieces.
TEST(ForbiddenRegion, BoxEqualsTheExactExtremesClippedOrNot) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> xy(-10.0, 10.0), vel(-3.0, 3.0), len(2.0, 40.0),
      dur(1.0, 30.0);
  int unclipped = 0, clipped = 0;
  for (int i = 0; i < 2000; ++i) {
    const WorkerPath path({Vec2(0, 0), Vec2(len(rng), 0)});
    const double ta = xy(rng), tb = ta + dur(rng);
    auto p = make_piece(path, 0, Vec2(xy(rng), xy(rng)), Vec2(vel(rng), vel(rng)), ta, tb, 2.0);
    if (!p || p->parked()) continue;
    const bool inside = p->box.s_min > p->s0 && p->box.s_max < p->s1 && p->box.t_min > p->t0 &&
                        p->box.t_max < p->t1;
    (inside ? unclipped : clipped)++;
    const double tol = 1e-7 * (1.0 + std::abs(p->box.t_max) + std::abs(p->box.s_max));
    EXPECT_NEAR(p->box.s_max, *piece_max(*p, 1.0, 0.0), tol) << i;
    EXPECT_NEAR(p->box.s_min, -*piece_max(*p, -1.0, 0.0), tol) << i;
    EXPECT_NEAR(p->box.t_max, *piece_max(*p, 0.0, 1.0), tol) << i;
    EXPECT_NEAR(p->box.t_min, -*piece_max(*p, 0.0, -1.0), tol) << i;
  }
  EXPECT_GT(unclipped, 50);
  EXPECT_GT(clipped, 50);
}

}  // namespace
}  // namespace sitesim::planning
