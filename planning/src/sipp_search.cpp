// The roadmap search (docs/spacetime.md, "The roadmap search"): A* over
// states (place, safe interval of that place) with g = arrival time. An arc
// from a state is an exact sweep along the arc's polyline from the state's
// arrival: it may wait at the place (STOP at s = 0, until the interval ends)
// and anywhere on the arc where the model allows, and returns the earliest
// arrival in every safe interval of the far end it reaches. The earliest
// arrival in an interval dominates every later one (waiting there is safe), so
// the first goal state taken off the heap is optimal (the heuristic, the
// chord-weighted roadmap distance to the goal / speed, is consistent: an arc
// takes at least its chord's walk). An arc walked without waiting is checked
// in closed form first; only when that walk is blocked, or when the search
// reaches the far end's later intervals, is the arc swept.
// With a walkway preference (RoadmapTrip::off_walkway_factor > 1) g is the
// cost arrival + penalty and each safe interval keeps its cheapest label:
// optimal in cost among the labels kept, always safe (docs/spacetime.md,
// "Walkways").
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
#include <set>
#include <tuple>
#include <unordered_map>
#include <variant>

namespace sitesim::planning {

using detail::QueryGraph;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using detail::ArcWalk;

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
  double extra = 0.0;  ///< s: walkway penalty so far (0 without a walkway preference)
};

// Compared by cost = arrival + walkway penalty (the arrival when there is none).
bool better(double c1, double l1, int w1, const State& s) {
  const double c = s.arrive + s.extra;
  return std::tie(c1, l1, w1) < std::tie(c, s.length, s.waits);
}

// Two ceilings name the same safe interval (rounding of one place's chord
// computed along different arcs).
bool same_interval(double a, double b) {
  if (a == b) return true;
  return std::abs(a - b) <= 1e-7 + 1e-12 * std::max(std::abs(a), std::abs(b));
}

// The sweep closes a gap narrower than 1e-9 s: a walk is called clear only
// with twice that room, so that it is one the sweep finds too.
constexpr double kClear = 2e-9;

// One arc's regions for one trip, with each piece's exact level range
// computed once when a walk needs it. walk_clear(r): the MOVE line of level r
// (t = r + s / v) stays out of every piece by kClear (the boxes screen, the
// exact range of t - s / v over the piece decides).
struct ArcRegions {
  std::vector<RegionPiece> pieces;
  std::vector<Interval> box_levels, levels;
  std::vector<bool> exact;
  double v;

  double depart = 0.0, until = 0.0;  // the window they were built for

  ArcRegions(std::vector<RegionPiece> p, double speed) : pieces(std::move(p)), v(speed) {
    for (const RegionPiece& x : pieces)
      box_levels.push_back({x.box.t_min - x.box.s_max / v, x.box.t_max - x.box.s_min / v});
    levels.resize(pieces.size());
    exact.assign(pieces.size(), false);
  }
  bool walk_clear(double r) {
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      if (!(box_levels[i].lo < r + kClear && box_levels[i].hi > r - kClear)) continue;
      if (!exact[i]) {
        exact[i] = true;
        const auto range = piece_range(pieces[i], -1.0 / v, 1.0);
        levels[i] = range ? *range : Interval{kInf, -kInf};
      }
      if (levels[i].lo < r + kClear && levels[i].hi > r - kClear) return false;
    }
    return true;
  }
};

}  // namespace

struct RoadmapSearch::Impl {
  const Roadmap* roadmap;
  PathQuery query;
  std::optional<QueryGraph> graph;
  PathStatus status = PathStatus::unreachable;
  RoadmapRoute shortest;
  std::map<std::pair<std::size_t, std::size_t>, ArcWalk> walks;  // (from, arc id)
  std::size_t expanded = 0;
  // Chord distances to the goal (distances_to_goal), kept across calls.
  std::vector<double> to_goal;
  std::priority_queue<std::pair<double, std::size_t>, std::vector<std::pair<double, std::size_t>>,
                      std::greater<>>
      frontier;
  double reached = 0.0;
  // Walkway preference of the current search: the factor's excess per
  // length unit off the walkways, in s (0: none), and each arc's off length.
  const Walkways* walkways = nullptr;
  double penalty_per_length = 0.0;
  std::map<std::pair<std::size_t, std::size_t>, double> off_walkway;  // (from, arc id)
  double found_extra = 0.0;  // the penalty of the route pass() returned

  double penalty(std::size_t from, std::size_t id, const ArcWalk& w);
  void distances_to_goal(double bound);
  double lower_bound(std::size_t x) const;
  std::optional<RoadmapRoute> pass(const detail::RegionIndex& index, const RoadmapTrip& trip,
                                   double horizon,
                                   std::unordered_map<std::uint64_t, ArcRegions>& arc_regions);
  const ArcWalk& walk(std::size_t from, std::size_t id);
  RoadmapRoute route(const std::vector<std::pair<std::size_t, std::size_t>>& arcs);
  std::optional<RoadmapRoute> search(const std::vector<MovingBody>& bodies,
                                     const RoadmapTrip& trip);
};

const ArcWalk& RoadmapSearch::Impl::walk(std::size_t from, std::size_t id) {
  // A whole chain's walk is the roadmap's (shared by every trip on it); the
  // query's own arcs (to and from the feet) are this search's.
  const bool chain = id < roadmap->impl().chains.size();
  const detail::ArcWalkCache::Key key{id, from, query.min_clearance, query.simplify};
  if (chain) {
    if (const ArcWalk* w = roadmap->impl().walks->find(key)) return *w;
  } else if (auto it = walks.find({from, id}); it != walks.end()) {
    return it->second;
  }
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
    raw = detail::douglas_peucker(roadmap->impl().thinning_walls(), raw,
                                  0.25 * roadmap->options().sample_spacing,
                                  std::min(clearance, query.min_clearance));
  }
  ArcWalk w{WorkerPath(raw.points), clearance};
  if (chain) return roadmap->impl().walks->insert(key, std::move(w));
  return walks.emplace(std::make_pair(from, id), std::move(w)).first->second;
}

RoadmapRoute RoadmapSearch::Impl::route(
    const std::vector<std::pair<std::size_t, std::size_t>>& arcs) {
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
      connector = std::min(
          connector, roadmap->clearance(Segment{w.path.points().front(), w.path.points().back()}));
    }
  }
  if (!std::isfinite(r.min_clearance))
    r.min_clearance = connector;  // as PathResult: connectors only
  return r;
}

RoadmapSearch::RoadmapSearch(const Roadmap& roadmap, const PathQuery& query)
    : impl_(std::make_unique<Impl>()) {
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

std::vector<RoadmapRoute> RoadmapSearch::routes(std::size_t k) {
  Impl& m = *impl_;
  std::vector<RoadmapRoute> out;
  if (m.status != PathStatus::found || k == 0) return out;
  const QueryGraph& q = *m.graph;
  detail::AStar astar(q);
  std::vector<detail::Path> found{astar.run(q.start(), m.query.min_clearance, {})};
  std::set<std::pair<double, detail::Path>> candidates;  // ordered: deterministic ties
  for (;;) {
    const detail::Path& p = found.back();
    std::vector<std::pair<std::size_t, std::size_t>> arcs;
    for (std::size_t i = 0; i < p.arcs.size(); ++i) arcs.emplace_back(p.vertices[i], p.arcs[i]);
    RoadmapRoute r = m.route(arcs);
    const bool repeat = std::any_of(out.begin(), out.end(),
                                    [&](const RoadmapRoute& o) { return o.points == r.points; });
    if (!repeat) out.push_back(std::move(r));
    if (out.size() >= k) break;
    detail::yen_spurs(q, astar, found, m.query.min_clearance, candidates);
    while (!candidates.empty() &&
           std::find(found.begin(), found.end(), candidates.begin()->second) != found.end())
      candidates.erase(candidates.begin());
    if (candidates.empty()) break;
    found.push_back(candidates.begin()->second);
    candidates.erase(candidates.begin());
  }
  return out;
}

double RoadmapSearch::Impl::penalty(std::size_t from, std::size_t id, const ArcWalk& w) {
  if (penalty_per_length == 0.0) return 0.0;
  auto it = off_walkway.find({from, id});
  if (it == off_walkway.end())
    it = off_walkway.emplace(std::make_pair(from, id), walkways->off_length(w.path.points())).first;
  return penalty_per_length * it->second;
}

std::optional<RoadmapRoute> RoadmapSearch::earliest(const std::vector<MovingBody>& bodies,
                                                    const RoadmapTrip& trip) {
  impl_->expanded = 0;
  if (impl_->status != PathStatus::found) return std::nullopt;
  return impl_->search(bodies, trip);
}

// Lower bounds of the walk to the goal: the shortest distance over the usable
// arcs weighted by their chords (a walk along an arc, thinned or not, is never
// shorter than its chord), by Dijkstra from the goal (arcs are symmetric). It
// is consistent (h(u) <= chord(u, w) + h(w) <= walk(u, w) + h(w)) and much
// tighter than the straight line where the roadmap is a grid of corridors.
// Dijkstra stops past `bound`: a place not settled then is at least that far.
void RoadmapSearch::Impl::distances_to_goal(double bound) {
  const QueryGraph& q = *graph;
  if (to_goal.empty()) {
    to_goal.assign(q.num_vertices(), kInf);
    to_goal[q.goal()] = 0.0;
    frontier.push({0.0, q.goal()});
  }
  while (!frontier.empty() && frontier.top().first <= bound) {
    // Plain names, not a structured binding: the lambda below captures them
    // (clang 14, which builds the fuzz targets, cannot capture bindings).
    const double d = frontier.top().first;
    const auto x = frontier.top().second;
    frontier.pop();
    if (d > to_goal[x]) continue;
    q.for_each_arc(x, [&](const detail::Arc& a) {
      if (!a.connector && a.clearance < query.min_clearance) return;
      const double nd = d + (q.pos(a.to) - q.pos(x)).norm();
      if (nd < to_goal[a.to]) {
        to_goal[a.to] = nd;
        frontier.push({nd, a.to});
      }
    });
  }
  reached = frontier.empty() ? kInf : frontier.top().first;
}

std::optional<RoadmapRoute> RoadmapSearch::Impl::search(const std::vector<MovingBody>& bodies,
                                                        const RoadmapTrip& trip) {
  const QueryGraph& q = *graph;
  const double v = trip.worker_speed;
  const Vec2 goal = q.pos(q.goal());
  walkways = trip.walkways;
  penalty_per_length = walkways && !walkways->empty() && trip.off_walkway_factor > 1.0
                           ? (trip.off_walkway_factor - 1.0) / v
                           : 0.0;
  const detail::RegionIndex index(
      bodies, {trip.worker_radius, trip.safety_buffer, v, trip.depart, trip.horizon});
  const double earliest_possible = trip.depart + (goal - q.pos(q.start())).norm() / v;
  if (earliest_possible > trip.horizon ||
      index.blocked_throughout(goal, earliest_possible, trip.horizon))
    return std::nullopt;
  // The shortest route walked without waiting, when that is clear, bounds
  // the optimum (one pass below, with every sweep cut there).
  double horizon = trip.horizon;
  {
    const WorkerPath sp(shortest.points);
    const double walk_end = trip.depart + sp.length() / v;
    // With a walkway preference the bound is its cost: a cheaper plan arrives before it (penalties are >= 0).
    const double cost = walk_end + (penalty_per_length > 0.0
                                        ? penalty_per_length * walkways->off_length(shortest.points)
                                        : 0.0);
    if (walk_end <= horizon &&
        ArcRegions(index.walk_regions(sp, trip.depart), v).walk_clear(trip.depart))
      horizon = penalty_per_length > 0.0 ? std::min(horizon, cost + 1e-6) : walk_end + 1e-6;
  }
  // Chord distances as far as a pass needs them: the start's first (its
  // chord distance is at most the shortest route's length), then each pass's
  // horizon (a place not settled by then is pruned by the pass anyway: its
  // bound, the frontier's distance, exceeds the pass's slack).
  distances_to_goal(shortest.length);
  // Iterative deepening on the arrival (docs/spacetime.md, "The roadmap
  // search"): a pass finds the earliest arrival by its horizon, every arc's
  // sweep cut where a later arrival at its far end cannot reach the goal by
  // then; a plan found is optimal (later passes only add later arrivals).
  const double lowest = trip.depart + lower_bound(q.start()) / v;
  // Per arc from one end: its regions for this trip, built by the first
  // (earliest: one place's states are taken in arrival order) state that
  // walks it, up to the arc's cap, and widened by later passes.
  std::unordered_map<std::uint64_t, ArcRegions> arc_regions;
  // At most six passes before the whole window: a trip without any plan
  // (the costly case) pays at most about twice the single search.
  double span = 30.0;
  for (int n = 0;; ++n, span *= 2.0) {
    const double h_pass = n < 6 ? std::min(horizon, lowest + span) : horizon;
    distances_to_goal((h_pass - trip.depart) * v);
    // A plan found is the cheapest when its cost is within the pass (any
    // plan arriving later costs more); else a later pass may find a cheaper.
    if (auto r = pass(index, trip, h_pass, arc_regions);
        r && (r->arrive + found_extra <= h_pass || h_pass >= horizon)) {
      // The executed plan: the exact planner along the route on the regions
      // the index gives (no second pass over every body), then its
      // independent final check. Only the pieces a plan arriving by the
      // search's arrival (+ 1e-6 s) can meet: the others lie entirely above
      // that plan's levels by more than the sweep's margins, or below its
      // departure, so the sweep gives the plan it gives on all of them.
      const WorkerPath path(r->points);
      PlanOptions o{PlanMode::exact, trip.safety_buffer, trip.horizon};
      o.least_exposure = false;
      r->plan = path.empty()
                    ? VelocityPlan{PlanStatus::unreachable, trip.depart, trip.depart, 0.0, {}}
                    : detail::plan_on_regions(
                          path, index.regions_arriving_by(path, trip.depart, r->arrive + 1e-6),
                          bodies, trip.worker_radius, v, trip.depart, o);
      return r;
    }
    if (h_pass >= horizon) return std::nullopt;
  }
}

double RoadmapSearch::Impl::lower_bound(std::size_t x) const {
  // Fixed for the whole search (A* needs one heuristic): a settled place has
  // its distance (<= reached), any other one is at least `reached` away (its
  // tentative distance is not below the frontier's top).
  const QueryGraph& q = *graph;
  return std::max(std::min(to_goal[x], reached), (q.pos(x) - q.pos(q.goal())).norm()) *
         (1.0 - 1e-9);
}

std::optional<RoadmapRoute> RoadmapSearch::Impl::pass(
    const detail::RegionIndex& index, const RoadmapTrip& trip, double horizon,
    std::unordered_map<std::uint64_t, ArcRegions>& arc_regions) {
  const QueryGraph& q = *graph;
  const double v = trip.worker_speed;
  auto h = [&](std::size_t x) { return lower_bound(x); };
  std::vector<State> states;
  std::unordered_map<std::size_t, std::vector<std::size_t>> at;  // vertex -> its states
  // An arc whose walk without waiting was clear: its far end's later
  // intervals are swept only if the search gets to them (their arrivals are
  // at least the end of the first one).
  struct Deferred {
    std::size_t state, arc, to;
  };
  std::vector<Deferred> deferred;
  // (f, length + lower bound, waits, kind, index, version): deterministic order;
  // kind 0 = a state, 1 = a deferred sweep.
  using Entry = std::tuple<double, double, int, int, std::size_t, unsigned>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  auto relax = [&](std::size_t vertex, double arrive, double ceiling, double length, int waits,
                   std::size_t parent, std::size_t arc, double extra) {
    if (arrive + h(vertex) / v > horizon) return;
    std::vector<std::size_t>& mine = at[vertex];
    std::size_t idx = SIZE_MAX;
    for (std::size_t i : mine)
      if (same_interval(states[i].ceiling, ceiling)) idx = i;
    if (idx != SIZE_MAX &&
        (states[idx].closed || !better(arrive + extra, length, waits, states[idx])))
      return;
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
    s.extra = extra;
    ++s.version;
    open.push({arrive + extra + h(vertex) / v, length + h(vertex), waits, 0, idx, s.version});
  };
  auto regions_of = [&](std::size_t from, std::size_t id, const WorkerPath& path, double depart,
                        double cap) -> ArcRegions& {
    const std::uint64_t key =
        (static_cast<std::uint64_t>(from) << 32) ^ static_cast<std::uint64_t>(id);
    auto it = arc_regions.find(key);
    if (it != arc_regions.end() && depart >= it->second.depart && cap <= it->second.until)
      return it->second;
    if (it != arc_regions.end() && depart >= it->second.depart) {
      // A later pass: the same first arrival, a later cap. The pieces of the
      // wider window, in index order (as index.regions gives them).
      std::vector<RegionPiece> all = std::move(it->second.pieces);
      const double from_t = it->second.depart;
      for (RegionPiece& p : index.regions_after(path, from_t, it->second.until, cap))
        all.push_back(p);
      std::sort(all.begin(), all.end(), [](const RegionPiece& x, const RegionPiece& y) {
        return std::tie(x.body, x.segment, x.piece) < std::tie(y.body, y.segment, y.piece);
      });
      it->second = ArcRegions(std::move(all), v);
      it->second.depart = from_t;
      it->second.until = cap;
      return it->second;
    }
    ArcRegions fresh(index.regions(path, depart, cap), v);
    fresh.depart = depart;
    fresh.until = cap;
    if (it != arc_regions.end()) {
      it->second = std::move(fresh);
      return it->second;
    }
    return arc_regions.emplace(key, std::move(fresh)).first->second;
  };
  auto sweep = [&](const State& s, std::size_t idx, std::size_t id, std::size_t to,
                   const WorkerPath& path, ArcRegions& ar, double cap, double pen) {
    const double L = path.length();
    for (const Interval& gap : detail::sweep_arrivals(ar.pieces, L, v, s.arrive, cap)) {
      const double arrive = gap.lo + L / v;
      const bool waited = arrive > s.arrive + L / v + 1e-9 * (1.0 + std::abs(arrive));
      relax(to, arrive, std::min(gap.hi + L / v, cap), s.length + L, s.waits + (waited ? 1 : 0),
            idx, id, s.extra + pen);
    }
  };
  relax(q.start(), trip.depart, horizon, 0.0, 0, SIZE_MAX, 0, 0.0);
  while (!open.empty()) {
    const auto [f, lh, w, kind, idx, version] = open.top();
    open.pop();
    if (kind == 1) {
      const Deferred& d = deferred[idx];
      const State s = states[d.state];
      const ArcWalk& aw = walk(s.vertex, d.arc);
      const double cap = horizon - h(d.to) / v;
      sweep(s, d.state, d.arc, d.to, aw.path, regions_of(s.vertex, d.arc, aw.path, s.arrive, cap),
            cap, penalty(s.vertex, d.arc, aw));
      continue;
    }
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
      found_extra = s.extra;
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
        relax(a.to, s.arrive, s.ceiling, s.length, s.waits, idx, a.id, s.extra);
        continue;
      }
      const double pen = penalty(s.vertex, a.id, aw);
      // An arrival at a.to after `cap` cannot reach the goal by the horizon;
      // the cap is one per place, so the intervals it cuts keep one name.
      const double cap = horizon - h(a.to) / v;
      if (s.arrive + L / v > cap) continue;
      ArcRegions& ar = regions_of(s.vertex, a.id, aw.path, s.arrive, cap);
      if (!ar.walk_clear(s.arrive)) {
        sweep(s, idx, a.id, a.to, aw.path, ar, cap, pen);
        continue;
      }
      // The walk without waiting is clear: it is the earliest arrival at
      // a.to (nothing is faster), in the interval the sweep would name.
      const double arrive = s.arrive + L / v;
      const double end = detail::gap_ceiling(ar.pieces, L, v, s.arrive, cap) + L / v;
      relax(a.to, arrive, std::min(end, cap), s.length + L, s.waits, idx, a.id, s.extra + pen);
      if (end < cap) {
        deferred.push_back({idx, a.id, a.to});
        open.push({end + s.extra + pen + h(a.to) / v, s.length + L + h(a.to), s.waits + 1, 1,
                   deferred.size() - 1, 0});
      }
    }
  }
  return std::nullopt;
}

}  // namespace sitesim::planning
