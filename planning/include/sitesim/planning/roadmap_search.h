#pragma once
/// Route and timing chosen together: the earliest safe arrival over every
/// route of the roadmap and every wait the STOP/MOVE model allows, by a
/// safe-interval search (SIPP, Phillips & Likhachev 2011) whose arc
/// traversals are exact sweeps against the exact forbidden regions
/// (docs/spacetime.md, "The roadmap search").

#include "sitesim/planning/moving_body.h"
#include "sitesim/planning/path_search.h"
#include "sitesim/planning/velocity_plan.h"
#include "sitesim/planning/walkways.h"

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

namespace sitesim::planning {

/// A route over the joined roadmap as the search walks it: start, connector,
/// roadmap arcs (each thinned like a path, see PathQuery::simplify),
/// connector, goal. A route may pass a place twice (stepping aside).
struct RoadmapRoute {
  std::vector<Vec2> points;
  double length = 0.0;         ///< length units
  double min_clearance = 0.0;  ///< smallest clearance of its roadmap arcs (connectors excluded)
  double arrive = 0.0;         ///< s: the search's arrival (shortest(): the walk without stopping)
  int waits = 0;               ///< arcs on which it waits (the tie-break after length)
  /// earliest() only: the executed plan along `points`, what plan_velocity
  /// (exact, horizon trip.horizon, no least-exposure fallback) gives against
  /// the same bodies, computed on the search's own body index: the same
  /// arrival as `arrive`, and `safe` only after the independent final safety
  /// check (else the naive walk, `unavoidable`).
  VelocityPlan plan;
};

/// What the worker is and how far ahead bodies are known.
struct RoadmapTrip {
  double worker_radius = 0.5;  ///< > 0
  double worker_speed = 1.0;   ///< > 0
  double safety_buffer = 0.0;  ///< >= 0
  double depart = 0.0;         ///< s
  double horizon = 1e300;      ///< s: a plan must arrive by then
  /// Walkway preference (docs/spacetime.md, "Walkways"): with a factor f > 1
  /// the search minimises arrival + (f - 1) * (length off `walkways`) / speed
  /// instead of the arrival. f = 1 (or no walkways): the earliest arrival.
  const Walkways* walkways = nullptr;
  double off_walkway_factor = 1.0;  ///< >= 1
};

/// One trip's search on one roadmap: the join of start and goal and the
/// thinned arcs are kept across calls (a short window, then a long one).
/// Holds a reference to the roadmap, which must outlive it.
class RoadmapSearch {
 public:
  RoadmapSearch(const Roadmap& roadmap, const PathQuery& query);
  ~RoadmapSearch();
  RoadmapSearch(RoadmapSearch&&) noexcept;
  RoadmapSearch& operator=(RoadmapSearch&&) noexcept;

  /// found, or why start and goal cannot be joined or linked.
  PathStatus status() const;
  /// The shortest route by roadmap length, walked as the search walks arcs
  /// (status() == found only).
  const RoadmapRoute& shortest() const;
  /// The earliest arrival by trip.horizon over all routes and STOP/MOVE plans
  /// that never enter an exact region of `bodies` (ties: shorter, then fewer
  /// waits); nullopt when there is none. Optimal up to the sweep's 1e-9 s
  /// tolerance and the 1e-7 s within which two safe intervals of one place
  /// count as the same.
  std::optional<RoadmapRoute> earliest(const std::vector<MovingBody>& bodies,
                                       const RoadmapTrip& trip);
  /// States (place, safe interval) expanded by the last earliest().
  std::size_t expanded() const;
  /// The loopless routes from start to goal by increasing roadmap length
  /// of the search graph (Yen's k shortest paths; thinning may shorten a
  /// route a little), walked as the search walks arcs, at most k; the first
  /// is shortest(). `arrive` is left 0. A route whose polyline
  /// repeats an earlier one's is left out. Empty unless status() == found.
  std::vector<RoadmapRoute> routes(std::size_t k);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// The least-exposure plan over the roadmap (docs/spacetime.md, "Least
/// exposure over the roadmap"), for a trip without any safe plan: over the
/// loopless routes of search.routes(max_routes) (by increasing length) whose
/// walk arrives by trip.horizon (the shortest route always), each route's
/// least_exposure_plan (horizon trip.horizon), the one with the least
/// exposure (evaluate_conflicts' time in conflict, conflict_time.h) wins;
/// ties (within 1e-9 s relative) by arrival, then length, then route order.
/// A route is not planned when a lower bound of its exposure (a disk body
/// standing on its goal or start: the stretch inside the disk walked at full
/// speed) shows that it cannot win. The plan's status is `unavoidable`.
struct ExposureRoute {
  RoadmapRoute route;  ///< route.plan: the executed plan
  /// s; NaN when no other route was compared with the one chosen (not measured)
  double exposure = 0.0;
  std::size_t routes = 0;  ///< routes planned
  std::size_t pruned = 0;  ///< routes whose exposure floor showed they cannot win
  bool complete =
      false;  ///< Yen listed fewer than max_routes routes: every loopless one was considered
};
ExposureRoute least_exposure_route(RoadmapSearch& search, const std::vector<MovingBody>& bodies,
                                   const RoadmapTrip& trip, std::size_t max_routes);

}  // namespace sitesim::planning
