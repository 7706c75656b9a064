#pragma once
// Independent reference of the roadmap search: a brute-force time-expanded
// search on the same roadmap graph. Places where a route may turn are the
// roadmap's junctions (degree != 2), the two feet, start and goal; between
// them a directed run is sampled at steps of at most v dt and the worker, per
// step of dt, stays or advances one sample. A sample is free when every body
// is at least R + (v + vmax) dt / 2 away at the step's end, so every grid plan
// is a collision-free continuous plan (conservative): the search must never
// arrive later than it.
#include "sitesim/planning/roadmap.h"
#include "sitesim/planning/moving_body.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <vector>

namespace sitesim::planning::oracle {

struct Run {
  int from = 0, to = 0;       // turning points
  std::vector<Vec2> samples;  // samples[0] at `from`, back() at `to`
};

struct TimeGraph {
  std::vector<Vec2> turn_pos;
  std::vector<Run> runs;
  int start = 0, goal = 0;
};

/// The turning-point graph of `roadmap` with start and goal joined at the
/// feet `foot_s` and `foot_g` (points on roadmap edges), edges of clearance
/// below min_clearance unusable (split edge parts at their exact clearance),
/// runs that return to their own turning point without a foot dropped (the
/// search has no arc for them), sampled at steps <= ds.
inline std::optional<TimeGraph> time_graph(const Roadmap& roadmap, const Vec2& start,
                                           const Vec2& foot_s, const Vec2& goal, const Vec2& foot_g,
                                           double min_clearance, double ds) {
  const auto& V = roadmap.vertices();
  const auto& E = roadmap.edges();
  // Split edges at the feet: a list of (a, b, clearance) over extended vertices.
  std::vector<Vec2> pos(V.begin(), V.end());
  const int fs = static_cast<int>(pos.size());
  pos.push_back(foot_s);
  const int fg = static_cast<int>(pos.size());
  pos.push_back(foot_g);
  const int st = static_cast<int>(pos.size());
  pos.push_back(start);
  const int gl = static_cast<int>(pos.size());
  pos.push_back(goal);
  struct E2 {
    int a, b;
    double c;
  };
  std::vector<E2> es;
  std::vector<bool> on_foot(E.size(), false);
  auto on = [&](const Vec2& p, const RoadmapEdge& e) {
    return distance(p, Segment{V[e.a], V[e.b]}) < 1e-9 * (1.0 + p.norm());
  };
  int found_s = -1, found_g = -1;
  for (std::size_t i = 0; i < E.size(); ++i) {
    if (found_s < 0 && on(foot_s, E[i])) found_s = static_cast<int>(i);
    if (found_g < 0 && on(foot_g, E[i])) found_g = static_cast<int>(i);
  }
  if (found_s < 0 || found_g < 0) return std::nullopt;
  for (std::size_t i = 0; i < E.size(); ++i) {
    const RoadmapEdge& e = E[i];
    std::vector<std::pair<double, int>> cuts;
    const Vec2 d = V[e.b] - V[e.a];
    if (static_cast<int>(i) == found_s)
      cuts.emplace_back((foot_s - V[e.a]).dot(d) / d.squaredNorm(), fs);
    if (static_cast<int>(i) == found_g)
      cuts.emplace_back((foot_g - V[e.a]).dot(d) / d.squaredNorm(), fg);
    if (cuts.empty()) {
      es.push_back({e.a, e.b, e.clearance});
      continue;
    }
    on_foot[i] = true;
    std::sort(cuts.begin(), cuts.end());
    int prev = e.a;
    for (const auto& [t, v] : cuts) {
      es.push_back({prev, v, roadmap.clearance(Segment{pos[prev], pos[v]})});
      prev = v;
    }
    es.push_back({prev, e.b, roadmap.clearance(Segment{pos[prev], pos[e.b]})});
  }
  // Junctions by the roadmap's own degrees (feet, start, goal are turning points too).
  std::vector<std::vector<int>> inc(pos.size());
  for (std::size_t i = 0; i < es.size(); ++i) {
    inc[es[i].a].push_back(static_cast<int>(i));
    inc[es[i].b].push_back(static_cast<int>(i));
  }
  std::vector<int> degree(V.size(), 0);
  for (const RoadmapEdge& e : E) ++degree[e.a], ++degree[e.b];
  std::vector<bool> turn(pos.size(), false);
  for (std::size_t v = 0; v < V.size(); ++v) turn[v] = degree[v] != 2;
  turn[fs] = turn[fg] = turn[st] = turn[gl] = true;
  // A cycle of degree-2 vertices gets its smallest vertex as a junction.
  std::vector<bool> seen(es.size(), false);
  auto walk_run = [&](int from, int e0, std::vector<int>& verts, double& clear) {
    verts = {from};
    clear = INFINITY;
    int e = e0, v = from;
    while (true) {
      seen[e] = true;
      clear = std::min(clear, es[e].c);
      v = es[e].a == v ? es[e].b : es[e].a;
      verts.push_back(v);
      if (turn[v]) return;
      e = inc[v][0] == e ? inc[v][1] : inc[v][0];
    }
  };
  std::vector<int> verts;
  double clear = 0.0;
  for (std::size_t v = 0; v < pos.size(); ++v)
    if (turn[v])
      for (int e : inc[v])
        if (!seen[e]) walk_run(static_cast<int>(v), e, verts, clear);
  for (std::size_t v = 0; v < V.size(); ++v) {
    if (turn[v] || inc[v].empty() || seen[inc[v][0]]) continue;
    turn[v] = true;  // first (smallest) unvisited vertex of a pure cycle
    for (int e : inc[v])
      if (!seen[e]) walk_run(static_cast<int>(v), e, verts, clear);
  }
  // Directed runs, sampled; the connectors are runs of their own.
  std::fill(seen.begin(), seen.end(), false);
  TimeGraph g;
  std::map<int, int> turn_id;
  auto tid = [&](int v) {
    auto it = turn_id.find(v);
    if (it != turn_id.end()) return it->second;
    g.turn_pos.push_back(pos[v]);
    return turn_id[v] = static_cast<int>(g.turn_pos.size()) - 1;
  };
  auto add_run = [&](const std::vector<int>& vs) {
    for (int dir = 0; dir < 2; ++dir) {
      Run r{tid(dir ? vs.back() : vs.front()), tid(dir ? vs.front() : vs.back()), {}};
      for (std::size_t k = 0; k + 1 < vs.size(); ++k) {
        const Vec2 a = pos[dir ? vs[vs.size() - 1 - k] : vs[k]],
                   b = pos[dir ? vs[vs.size() - 2 - k] : vs[k + 1]];
        const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / ds)));
        for (int i = 0; i < n; ++i) r.samples.push_back(a + (b - a) * (double(i) / n));
      }
      r.samples.push_back(pos[dir ? vs.front() : vs.back()]);
      g.runs.push_back(std::move(r));
    }
  };
  for (std::size_t v = 0; v < pos.size(); ++v) {
    if (!turn[v]) continue;
    for (int e : inc[v]) {
      if (seen[e]) continue;
      walk_run(static_cast<int>(v), e, verts, clear);
      if (verts.front() == verts.back()) continue;  // loop to its own junction: no arc
      if (clear < min_clearance) continue;
      add_run(verts);
    }
  }
  add_run({st, fs});
  add_run({fg, gl});
  g.start = tid(st);
  g.goal = tid(gl);
  (void)on_foot;
  return g;
}

/// Earliest grid arrival at the goal from `depart` (nullopt: none by `until`).
/// `blocked(s, p, t)`, when given, also rules out the worker standing in state s (at p) at
/// grid time t (obstacles present part of the time: the caller makes it
/// conservative over the steps either side of t).
inline std::optional<double> time_expanded_arrival(
    const TimeGraph& g, const std::vector<MovingBody>& bodies, double rw, double buffer, double v,
    double depart, double dt, double until, double vmax,
    std::vector<std::pair<double, Vec2>>* trace = nullptr,
    const std::function<bool(std::size_t, const Vec2&, double)>& blocked = {}) {
  const double margin = (v + vmax) * dt / 2 + 1e-9;
  std::vector<Vec2> at(bodies.size());
  auto free_at = [&](const Vec2& p) {
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const double R = rw + bodies[b].radius + buffer + margin;
      if ((p - at[b]).squaredNorm() < R * R) return false;
    }
    return true;
  };
  // State: a turning point, or (run, sample i in 1 .. n-1).
  std::vector<std::size_t> base(g.runs.size() + 1, g.turn_pos.size());
  for (std::size_t r = 0; r < g.runs.size(); ++r) base[r + 1] = base[r] + g.runs[r].samples.size();
  const std::size_t N = base.back();
  auto place = [&](std::size_t s) -> Vec2 {
    if (s < g.turn_pos.size()) return g.turn_pos[s];
    const std::size_t r =
        static_cast<std::size_t>(std::upper_bound(base.begin(), base.end(), s) - base.begin()) - 1;
    return g.runs[r].samples[s - base[r]];
  };
  std::vector<Vec2> P(N);
  for (std::size_t s = 0; s < N; ++s) P[s] = place(s);
  std::vector<char> cur(N, 0), nxt(N, 0);
  std::vector<std::vector<int>> pred;  // per layer, when tracing
  for (std::size_t b = 0; b < bodies.size(); ++b) at[b] = bodies[b].trajectory.position(depart);
  if (!free_at(P[g.start]) || (blocked && blocked(g.start, P[g.start], depart)))
    return std::nullopt;
  cur[g.start] = 1;
  const auto K = static_cast<std::size_t>(std::ceil((until - depart) / dt));
  for (std::size_t k = 1; k <= K; ++k) {
    const double t = depart + double(k) * dt;
    for (std::size_t b = 0; b < bodies.size(); ++b) at[b] = bodies[b].trajectory.position(t);
    std::fill(nxt.begin(), nxt.end(), 0);
    if (trace) pred.emplace_back(N, -1);
    std::size_t from = 0;
    auto go = [&](std::size_t s) {
      if (trace && !nxt[s]) pred.back()[s] = static_cast<int>(from);
      nxt[s] = 1;
    };
    bool any = false;
    for (std::size_t s = 0; s < N; ++s) {
      if (!cur[s]) continue;
      any = true;
      from = s;
      go(s);  // stay
      if (s < g.turn_pos.size()) {
        for (std::size_t r = 0; r < g.runs.size(); ++r) {
          if (g.runs[r].from != static_cast<int>(s)) continue;
          go(g.runs[r].samples.size() == 2 ? static_cast<std::size_t>(g.runs[r].to) : base[r] + 1);
        }
      } else {
        const std::size_t r =
            static_cast<std::size_t>(std::upper_bound(base.begin(), base.end(), s) - base.begin()) -
            1;
        const std::size_t i = s - base[r];
        go(i + 2 == g.runs[r].samples.size() ? static_cast<std::size_t>(g.runs[r].to) : s + 1);
      }
    }
    if (!any) return std::nullopt;
    for (std::size_t s = 0; s < N; ++s)
      if (nxt[s] && (!free_at(P[s]) || (blocked && blocked(s, P[s], t)))) nxt[s] = 0;
    if (nxt[g.goal]) {
      if (trace) {
        std::size_t s = static_cast<std::size_t>(g.goal);
        for (std::size_t j = pred.size(); j-- > 0;) {
          trace->emplace_back(depart + double(j + 1) * dt, P[s]);
          s = static_cast<std::size_t>(pred[j][s]);
        }
        trace->emplace_back(depart, P[s]);
        std::reverse(trace->begin(), trace->end());
      }
      return t;
    }
    std::swap(cur, nxt);
  }
  return std::nullopt;
}

}  // namespace sitesim::planning::oracle
