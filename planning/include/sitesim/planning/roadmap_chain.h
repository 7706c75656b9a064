#pragma once
/// The roadmaps of the layouts a trip's window sees, chained into one search
/// graph (docs/runner.md, "Layout changes during a trip"): the union of their
/// edges, joined where they share a place (a vertex of one within the snap
/// tolerance of a vertex of another) and by short straight links free in
/// both layouts. Its walls are the obstacles present in every layout, so each
/// edge is free there; an edge of one layout that an obstacle of another
/// cuts is usable only while that obstacle is absent, which the caller
/// enforces with space-time obstacles.

#include "sitesim/planning/roadmap.h"

#include <vector>

namespace sitesim::planning {

/// Most layouts one chained roadmap joins (their vertices are told apart by a
/// 64-bit mask; the runner joins far fewer, docs/runner.md).
inline constexpr std::size_t kMaxChainedLayouts = 64;

/// Chains `parts` (roadmaps of layouts of the site `boundary`, each built
/// with `options`, each holding every polygon of `common`). `every`: the
/// union of the parts' obstacles; a walk along a chain is thinned only where
/// it stays clear of all of them. Vertices of one part closer than
/// options.sample_spacing to a vertex of another part that it does not share
/// get a link to the nearest such vertex whose segment is free in both
/// layouts. Edge clearances are those of `common`. Deterministic for a given
/// input (parts in the given order). 1 <= parts.size() <= kMaxChainedLayouts.
Roadmap chain_roadmaps(const Polygon& boundary, const std::vector<Polygon>& common,
                       const std::vector<Polygon>& every, const std::vector<const Roadmap*>& parts,
                       const RoadmapOptions& options);

}  // namespace sitesim::planning
