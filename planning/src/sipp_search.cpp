// The roadmap search (docs/spacetime.md, "The roadmap search"): A* over
// states (place, safe interval of that place) with g = arrival time. An arc
// from a state is an exact sweep along the arc's polyline from the state's
// arrival: it may wait at the place (STOP at s = 0, until the interval ends)
// and anywhere on the arc where the model allows, and returns the earliest
// arrival in every safe interval of the far end it reaches. The earliest
// arrival in an interval dominates every later one (waiting there is safe), so
// the first goal state taken off the heap is optimal (the heuristic, straight
// line / speed, is consistent: an arc takes at least its chord's walk).
#include "sitesim/planning/roadmap_search.h"

#include "path_astar.h"
#include "path_join.h"
#include "path_simplify.h"
#include "region_index.h"
#include "velocity_internal.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <queue>
#include <tuple>
#include <unordered_map>
#include <variant>

namespace sitesim::planning {

using detail::QueryGraph;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// One arc walked from one of its ends, thinned.
struct ArcWalk {
  WorkerPath path;
  double clearance = kInf;  ///< smallest roadmap clearance (inf for a connector)
};

/// A search state: the earliest known arrival in one safe interval of a place.
struct State {
  std::size_t vertex = 0;
  double arrive = 0.0;
  double ceiling = 0.0;  ///< end of the safe interval (capped at the horizon)
  double length = 0.0;
  int waits = 0;
  std::size_t parent = SIZE_MAX;
  std::size_t arc = 0;
  unsigned version = 0;
  bool closed = false;
};

bool better(double a1, double l1, int w1, const State& s) {
  return std::tie(a1, l1, w1) < std::tie(s.arrive, s.length, s.waits);
}

// Two ceilings name the same safe interval (rounding of one place's chord
// computed along different arcs).
bool same_interval(double a, double b) {
  if (a == b) return true;
  return std::abs(a - b) <= 1e-7 + 1e-12 * std::max(std::abs(a), std::abs(b));
}

}  // namespace

struct RoadmapSearch::Impl {
  const Roadmap* roadmap;
  PathQuery query;
  std::optional<QueryGraph> graph;
  PathStatus status = PathStatus::unreachable;
  RoadmapRoute shortest;
  std::map<std::pair<std::size_t, std::size_t>, ArcWalk> walks;  // (from, arc id)
  std::size_t expanded = 0;

  const ArcWalk& walk(std::size_t from, std::size_t id);
  RoadmapRoute route(const std::vector<std::pair<std::size_t, std::size_t>>& arcs);
  std::optional<RoadmapRoute> search(const std::vector<MovingBody>& bodies, const RoadmapTrip& trip);
};

const ArcWalk& RoadmapSearch::Impl::walk(std::size_t from, std::size_t id) {
  auto it = walks.find({from, id});
  if (it != walks.end()) return it->second;
  detail::Trace t{{from}, {}, {}};
  graph->append(from, id, t);
  // Padded with zero-length connectors so that Douglas-Peucker thins the whole arc.
  detail::RawPath raw{{graph->pos(from)}, {0.0}, {true}};
  double clearance = kInf;
  for (std::size_t i = 0; i < t.clearance.size(); ++i) {
    raw.points.push_back(graph->pos(t.vertices[i]));
    raw.clearance.push_back(t.clearance[i]);
    raw.connector.push_back(t.connector[i]);
    if (!t.connector[i]) clearance = std::min(clearance, t.clearance[i]);
  }
  raw.points.push_back(graph->pos(t.vertices.back()));
  raw.points.push_back(raw.points.back());
  raw.clearance.push_back(0.0);
  raw.connector.push_back(true);
  if (query.simplify && std::isfinite(clearance)) {
    raw = detail::douglas_peucker(roadmap->impl().walls, raw, 0.25 * roadmap->options().sample_spacing,
                                  std::min(clearance, query.min_clearance));
  }
  ArcWalk w{WorkerPath(raw.points), clearance};
  return walks.emplace(std::make_pair(from, id), std::move(w)).first->second;
}

RoadmapRoute RoadmapSearch::Impl::route(const std::vector<std::pair<std::size_t, std::size_t>>& arcs) {
  RoadmapRoute r;
  r.min_clearance = kInf;
  double connector = kInf;
  for (const auto& [from, id] : arcs) {
    const ArcWalk& w = walk(from, id);
    for (const Vec2& p : w.path.points())
      if (r.points.empty() || r.points.back() != p) r.points.push_back(p);
    r.length += w.path.length();
    if (std::isfinite(w.clearance)) {
      r.min_clearance = std::min(r.min_clearance, w.clearance);
    } else if (w.path.segment_count() > 0) {
      connector = std::min(connector, roadmap->clearance(Segment{w.path.points().front(), w.path.points().back()}));
    }
  }
  if (!std::isfinite(r.min_clearance)) r.min_clearance = connector;  // as PathResult: connectors only
  return r;
}

RoadmapSearch::RoadmapSearch(const Roadmap& roadmap, const PathQuery& query) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.roadmap = &roadmap;
  m.query = query;
  auto j = detail::join(roadmap, query);
  if (auto* s = std::get_if<PathStatus>(&j)) {
    m.status = *s;
    return;
  }
  m.graph.emplace(std::move(std::get<QueryGraph>(j)));
  detail::AStar astar(*m.graph);
  const detail::Path p = astar.run(m.graph->start(), query.min_clearance, {});
  if (p.vertices.empty()) return;  // unreachable
  m.status = PathStatus::found;
  std::vector<std::pair<std::size_t, std::size_t>> arcs;
  for (std::size_t i = 0; i < p.arcs.size(); ++i) arcs.emplace_back(p.vertices[i], p.arcs[i]);
  m.shortest = m.route(arcs);
}

RoadmapSearch::~RoadmapSearch() = default;
RoadmapSearch::RoadmapSearch(RoadmapSearch&&) noexcept = default;
RoadmapSearch& RoadmapSearch::operator=(RoadmapSearch&&) noexcept = default;

PathStatus RoadmapSearch::status() const { return impl_->status; }
const RoadmapRoute& RoadmapSearch::shortest() const { return impl_->shortest; }
std::size_t RoadmapSearch::expanded() const { return impl_->expanded; }

std::optional<RoadmapRoute> RoadmapSearch::earliest(const std::vector<MovingBody>& bodies, const RoadmapTrip& trip) {
  impl_->expanded = 0;
  if (impl_->status != PathStatus::found) return std::nullopt;
  return impl_->search(bodies, trip);
}

std::optional<RoadmapRoute> RoadmapSearch::Impl::search(const std::vector<MovingBody>& bodies,
                                                        const RoadmapTrip& trip) {
  const QueryGraph& q = *graph;
  const double v = trip.worker_speed;
  const Vec2 goal = q.pos(q.goal());
  const detail::RegionIndex index(bodies, {trip.worker_radius, trip.safety_buffer, v, trip.depart, trip.horizon});
  const double earliest_possible = trip.depart + (goal - q.pos(q.start())).norm() / v;
  if (earliest_possible > trip.horizon || index.blocked_throughout(goal, earliest_possible, trip.horizon))
    return std::nullopt;
  // The shortest route's own earliest arrival bounds the optimum: no state
  // after it is needed, and every arc's sweep stops there (its gaps below it
  // keep their exact ends; the one holding it ends at it).
  double horizon = trip.horizon;
  {
    const WorkerPath sp(shortest.points);
    const auto lv = detail::sweep_levels(index.regions(sp, trip.depart), sp.length(), v, trip.depart, horizon);
    if (lv) horizon = std::min(horizon, lv->levels.back() + sp.length() / v + 1e-6);
  }
  auto h = [&](std::size_t x) { return (q.pos(x) - goal).norm() * (1.0 - 1e-9); };

  std::vector<State> states;
  std::unordered_map<std::size_t, std::vector<std::size_t>> at;  // vertex -> its states
  // (f, length + straight line, waits, state, version): deterministic order.
  using Entry = std::tuple<double, double, int, std::size_t, unsigned>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  auto relax = [&](std::size_t vertex, double arrive, double ceiling, double length, int waits, std::size_t parent,
                   std::size_t arc) {
    if (arrive + h(vertex) / v > horizon) return;
    std::vector<std::size_t>& mine = at[vertex];
    std::size_t idx = SIZE_MAX;
    for (std::size_t i : mine)
      if (same_interval(states[i].ceiling, ceiling)) idx = i;
    if (idx != SIZE_MAX && (states[idx].closed || !better(arrive, length, waits, states[idx]))) return;
    if (idx == SIZE_MAX) {
      idx = states.size();
      states.push_back({vertex, 0.0, ceiling, 0.0, 0, SIZE_MAX, 0, 0, false});
      mine.push_back(idx);
    }
    State& s = states[idx];
    s.arrive = arrive;
    s.length = length;
    s.waits = waits;
    s.parent = parent;
    s.arc = arc;
    ++s.version;
    open.push({arrive + h(vertex) / v, length + h(vertex), waits, idx, s.version});
  };
  relax(q.start(), trip.depart, horizon, 0.0, 0, SIZE_MAX, 0);
  while (!open.empty()) {
    const auto [f, lh, w, idx, version] = open.top();
    open.pop();
    if (states[idx].closed || states[idx].version != version) continue;
    states[idx].closed = true;
    ++expanded;
    const State s = states[idx];
    if (s.vertex == q.goal()) {
      std::vector<std::pair<std::size_t, std::size_t>> arcs;
      for (std::size_t i = idx; states[i].parent != SIZE_MAX; i = states[i].parent)
        arcs.emplace_back(states[states[i].parent].vertex, states[i].arc);
      std::reverse(arcs.begin(), arcs.end());
      RoadmapRoute r = route(arcs);
      r.arrive = s.arrive;
      r.waits = s.waits;
      return r;
    }
    std::vector<detail::Arc> out;
    q.for_each_arc(s.vertex, [&](const detail::Arc& a) {
      if (a.connector || a.clearance >= query.min_clearance) out.push_back(a);
    });
    for (const detail::Arc& a : out) {
      const ArcWalk& aw = walk(s.vertex, a.id);
      const double L = aw.path.length();
      if (!(L > 0.0)) {
        relax(a.to, s.arrive, s.ceiling, s.length, s.waits, idx, a.id);
        continue;
      }
      // An arrival at a.to after `cap` cannot reach the goal by the horizon;
      // the cap is one per place, so the intervals it cuts keep one name.
      const double cap = horizon - h(a.to) / v;
      if (s.arrive + L / v > cap) continue;
      const auto pieces = index.regions(aw.path, s.arrive, cap);
      for (const Interval& gap : detail::sweep_arrivals(pieces, L, v, s.arrive, cap)) {
        const double arrive = gap.lo + L / v;
        const bool waited = arrive > s.arrive + L / v + 1e-9 * (1.0 + std::abs(arrive));
        relax(a.to, arrive, std::min(gap.hi + L / v, cap), s.length + L, s.waits + (waited ? 1 : 0), idx, a.id);
      }
    }
  }
  return std::nullopt;
}

}  // namespace sitesim::planning
