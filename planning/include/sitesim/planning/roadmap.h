#pragma once
/// The maximum-clearance roadmap of one site layout: an approximation of the
/// generalized Voronoi diagram (GVD) of the obstacles and the site boundary,
/// built from the point Voronoi diagram of samples along their edges (paper
/// section III.A, Algorithm 1 lines 1-12). Lengths are in the scenario's unit.

#include "sitesim/planning/geometry.h"

#include <memory>
#include <vector>

namespace sitesim::planning {

/// How the roadmap is built.
struct RoadmapOptions {
  /// Distance between consecutive sample points along every obstacle and
  /// boundary edge (length units, > 0; every polygon vertex is a sample too).
  /// Smaller spacing = closer to the exact GVD, more edges.
  double sample_spacing = 2.0;
  /// Replace every obstacle by its convex hull first (the paper's assumption).
  bool convexify = false;
};

/// One roadmap edge between vertices a != b.
struct RoadmapEdge {
  int a = 0;            ///< index into Roadmap::vertices()
  int b = 0;            ///< index into Roadmap::vertices()
  double length = 0.0;  ///< Euclidean length, > 0
  double clearance =
      0.0;  ///< smallest distance from the edge to any obstacle or boundary edge, >= 0
};

/// An immutable roadmap; cheap to copy (shared state), safe to query from
/// several threads at once.
/// Invariants: every edge is free (inside the boundary, never through an
/// obstacle's interior); no two vertices closer than the snap tolerance
/// (1e-6 of the site's extent); no duplicate or zero-length edges.
class Roadmap {
 public:
  /// An empty roadmap (no site, no edges).
  Roadmap();

  /// The roadmap's vertices (length units).
  const std::vector<Vec2>& vertices() const;
  /// The roadmap's edges, in a deterministic order for a given input.
  const std::vector<RoadmapEdge>& edges() const;
  /// The site boundary it was built for.
  const Polygon& boundary() const;
  /// The obstacles it was built for (convex hulls when options().convexify).
  const std::vector<Polygon>& obstacles() const;
  /// The options it was built with.
  const RoadmapOptions& options() const;

  /// Smallest distance from s to any obstacle or boundary edge (exact).
  double clearance(const Segment& s) const;
  /// True when p is inside the boundary (edges included) and in no obstacle's interior.
  bool is_free(const Vec2& p) const;
  /// True when every point of s is free (running along a wall is allowed).
  bool is_free(const Segment& s) const;

  /// Private state (graph, R-trees), defined in planning/src/roadmap_impl.h.
  struct Impl;
  /// For the module's own algorithms (path search); not part of the stable API.
  const Impl& impl() const { return *impl_; }
  /// Wraps built state; used by build_roadmap().
  explicit Roadmap(std::shared_ptr<const Impl> impl);

 private:
  std::shared_ptr<const Impl> impl_;
};

/// Builds the roadmap of a layout. `boundary`: simple polygon; `obstacles`:
/// simple polygons inside it, convex or not, possibly touching or overlapping
/// each other (touching/overlapping obstacles count as one obstacle for the
/// GVD's ownership rule) or the boundary. Deterministic for a given input.
Roadmap build_roadmap(const Polygon& boundary, const std::vector<Polygon>& obstacles,
                      const RoadmapOptions& options = {});

/// Most wall samples build_roadmap() accepts (memory and time grow with them;
/// callers check roadmap_sample_count() first). Also keeps the sample spacing
/// above 8e-6 of the site's extent (the boundary alone is at least twice the
/// extent long), well above the Voronoi input's quantisation step
/// (extent / 2^30), so distinct samples stay distinct.
inline constexpr double kMaxRoadmapSamples = 250000;

/// How many wall samples build_roadmap() would take at `spacing` (> 0): one per
/// started `spacing` of every boundary and obstacle edge, as a double (it may
/// exceed any integer type for absurd inputs).
double roadmap_sample_count(const Polygon& boundary, const std::vector<Polygon>& obstacles,
                            double spacing);

}  // namespace sitesim::planning
