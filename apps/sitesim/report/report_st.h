#pragma once
// The (s, t) diagram data of one trip for report.html: the exact forbidden
// region pieces (paper III.B) as outline polygons, computed in C++ from the
// trip's path and the bodies, so the page needs no geometry code.

#include "sitesim/activities/results.h"

#include <array>
#include <cstddef>
#include <vector>

namespace sitesim::cli::report {

/// One forbidden piece's outline in the (s, t) plane (s in length units, t in s).
struct RegionOutline {
  std::size_t body = 0;                   ///< index into the bodies given
  std::vector<std::array<double, 2>> st;  ///< closed polygon, (s, t) vertices
};

/// What the outlines are computed for.
struct StQuery {
  double worker_radius = 0.5;    ///< length units, > 0
  double worker_speed = 1.0;     ///< length/s, > 0
  double safety_buffer = 0.0;    ///< length units, >= 0
  double t_min = 0.0;            ///< s: the diagram's time range; outlines are clipped to it
  double t_max = 0.0;            ///< s, > t_min
  std::size_t max_pieces = 400;  ///< at most this many pieces (the earliest in t are kept)
  int samples = 12;              ///< s samples per piece, >= 2
};

/// The outlines of the forbidden pieces of `path` against `bodies` over
/// [t_min, t_max]; bodies are cut to that window first, so a month-long
/// trajectory costs no more than the trip's own time span. An outline samples
/// the piece's exact t-interval at `samples` arc lengths across its s-extent,
/// so it under-approximates the ellipse between samples by at most the chord
/// sagitta. Sorted by (t of first vertex, body).
std::vector<RegionOutline> trip_region_outlines(const std::vector<planning::Vec2>& path,
                                                const std::vector<planning::MovingBody>& bodies,
                                                const StQuery& query);

}  // namespace sitesim::cli::report
