#pragma once
// Generates a large project scenario for bench/project_bench.cpp: a site with
// two rows of buildings, two loaders feeding a truck fleet on a haul loop, and
// workers walking between buildings on recurring trips for `days` days.

#include <cstdio>
#include <sstream>
#include <string>

namespace sitesim::bench {

struct LargeProject {
  int trucks = 50;
  int workers = 200;
  int days = 30;
  int trip_every_min = 80;  ///< each worker departs every this many minutes
  /// 1: the paper's ranked paths (one candidate); 2: format 2's default, the
  /// roadmap search (docs/spacetime.md, "The roadmap search").
  int format = 1;
};

inline std::string large_project_yaml(const LargeProject& p) {
  std::ostringstream y;
  y << "sitesim: " << p.format << "\nname: Large generated project\n";
  y << "site:\n  boundary: [[0, 0], [400, 0], [400, 300], [0, 300]]\n  points:\n";
  y << "    pit: [40, 150]\n    dump: [360, 150]\n    north: [200, 280]\n    south: [200, 20]\n";
  // Two rows of four buildings on either side of the haul road (y = 150);
  // doors face the road, so every trip crosses it.
  y << "  obstacles:\n";
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 2; ++j) {
      const int x = 70 + i * 75, yb = j == 0 ? 60 : 200;
      y << "    - {id: b" << i << j << ", rect: {min: [" << x << ", " << yb << "], max: [" << x + 40
        << ", " << yb + 40 << "]}}\n";
    }
  }
  y << "resources: {loader: {capacity: 2}}\n";
  y << "fleets:\n  - id: trucks\n    count: " << p.trucks
    << "\n    radius: 2.5\n    speed: 6\n    start_at: pit\n"
    << "    cycle:\n      - {use: loader, duration: {exponential: {mean: 40}}}\n"
    << "      - {travel: [pit, [200, 150], dump]}\n      - {delay: {triangular: {min: 30, mode: "
       "45, max: 90}}}\n"
    << "      - {travel: [dump, [200, 150], pit]}\n";
  y << "workers:\n";
  for (int w = 0; w < p.workers; ++w) {
    const int i = w % 4, j = (w / 4) % 2;
    // Most workers cross the road to the building opposite; every fourth one
    // walks to another column, along the road for a stretch (the GVD's
    // medial axis between the rows is the road itself).
    const int x0 = 90 + i * 75, x1 = w % 4 == 3 ? 90 + ((i + 1) % 4) * 75 : x0;
    const int y0 = j == 0 ? 105 : 195, y1 = j == 0 ? 195 : 105;  // across the haul road
    y << "  - id: w" << w << "\n    radius: 0.5\n    speed: 1.3\n    trips:\n      - {from: [" << x0
      << ", " << y0 << "], to: [" << x1 << ", " << y1 << "], every: " << p.trip_every_min
      << "min, start: " << (w * 37) % 3600 << "}\n";
  }
  // Loader-bound production is about 2 loads / 40 s; enough cycles to keep the fleet busy for `days`.
  const long cycles = static_cast<long>(p.days) * 86400L / 20L;
  y << "activities:\n  - {id: earthworks, work: {fleet: trucks, cycles: " << cycles << "}}\n";
  y << (p.format == 1 ? "planning: {sample_spacing: 4, alternatives: 1}\n"
                      : "planning: {sample_spacing: 4}\n");
  y << "run: {seed: 1, horizon: " << p.days + 10 << "d}\n";
  return y.str();
}

}  // namespace sitesim::bench
