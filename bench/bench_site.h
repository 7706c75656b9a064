#pragma once
// The benchmarks' random site (roadmap_bench's): cells of 20 x 20 units on a
// square grid, each holding one jittered rectangle of 4..12 a side, so the
// area grows with the count at a fixed obstacle density; and the trip
// benches' trucks shuttling among the obstacles. Both draw from the caller's
// generator, the site first, so every bench that builds them sees the same.
#include "sitesim/planning/geometry.h"
#include "sitesim/planning/moving_body.h"

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace sitesim::bench {

/// A uniform draw in [0, 1) from the top 53 bits (the same on every library).
inline double unit(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

struct BenchSite {
  planning::Polygon boundary;
  std::vector<planning::Polygon> obstacles;
  double side = 0.0;
};

/// `n` obstacles, ceil(sqrt(n)) cells a row.
inline BenchSite random_site(int n, std::mt19937_64& g) {
  const int per_row = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  BenchSite s;
  s.side = 20.0 * per_row;
  s.boundary = {{0, 0}, {s.side, 0}, {s.side, s.side}, {0, s.side}};
  for (int i = 0; i < n; ++i) {
    const double cx = 20.0 * (i % per_row) + 10.0, cy = 20.0 * (i / per_row) + 10.0;
    const double w = 4 + 8 * unit(g), h = 4 + 8 * unit(g);
    const double dx = (unit(g) - 0.5) * (16 - w), dy = (unit(g) - 0.5) * (16 - h);
    const double x0 = cx + dx - w / 2, y0 = cy + dy - h / 2;
    s.obstacles.push_back({{x0, y0}, {x0 + w, y0}, {x0 + w, y0 + h}, {x0, y0 + h}});
  }
  return s;
}

/// `n` trucks ("truck0", ...; radius 1..2.5) driving back and forth at 2-5
/// m/s between a point in [40, 220]^2 and one up to 60 m off it, starting at
/// 0..60 s, over 4000 s.
inline std::vector<planning::MovingBody> random_trucks(int n, std::mt19937_64& g) {
  std::vector<planning::MovingBody> out;
  for (int b = 0; b < n; ++b) {
    planning::RouteMotion m;
    const planning::Vec2 a(40 + 180 * unit(g), 40 + 180 * unit(g));
    m.route = {a, a + planning::Vec2(120 * unit(g) - 60, 120 * unit(g) - 60)};
    m.speed = 2 + 3 * unit(g);
    m.pattern = planning::MotionPattern::back_and_forth;
    m.start = 60 * unit(g);
    out.push_back({"truck" + std::to_string(b), 1.0 + 1.5 * unit(g), route_trajectory(m, 4000.0)});
  }
  return out;
}

}  // namespace sitesim::bench
