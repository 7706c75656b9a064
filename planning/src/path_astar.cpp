#include "path_astar.h"

#include <algorithm>
#include <functional>
#include <queue>
#include <tuple>

namespace sitesim::planning::detail {

AStar::AStar(const QueryGraph& q)
    : q_(&q),
      dist_(q.num_vertices()),
      pred_(q.num_vertices()),
      pred_arc_(q.num_vertices()),
      stamp_(q.num_vertices(), 0) {}

double AStar::heuristic(std::size_t v) const {
  // Arc lengths are the Euclidean distances between their ends, so the
  // straight-line distance is a consistent lower bound; shrinking it by 1e-9
  // keeps it admissible under rounding of the summed lengths.
  return (q_->pos(v) - q_->pos(q_->goal())).norm() * (1.0 - 1e-9);
}

Path AStar::run(std::size_t from, double min_clearance, const Bans& bans) {
  if (++generation_ == 0) {  // wrapped: stamps of 2^32 searches ago would look fresh
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    generation_ = 1;
  }
  // (f, vertex, g): ties go to the smaller vertex index, so results are deterministic.
  using Node = std::tuple<double, std::size_t, double>;
  std::priority_queue<Node, std::vector<Node>, std::greater<>> open;
  stamp_[from] = generation_;
  dist_[from] = 0.0;
  pred_[from] = from;
  open.push({heuristic(from), from, 0.0});
  const std::size_t goal = q_->goal();
  while (!open.empty()) {
    const std::size_t v = std::get<1>(open.top());
    const double g = std::get<2>(open.top());
    open.pop();
    if (g > dist_[v]) continue;  // stale entry (lazy deletion)
    if (v == goal) break;
    q_->for_each_arc(v, [&](const Arc& a) {
      if (!a.connector && a.clearance < min_clearance) return;
      if (!bans.vertices.empty() && bans.vertices[a.to] && a.to != from) return;
      if (!bans.arcs.empty() && bans.arcs.count(a.id) != 0) return;
      const double d = dist_[v] + a.length;
      if (reached(a.to) && d >= dist_[a.to]) return;
      stamp_[a.to] = generation_;
      dist_[a.to] = d;
      pred_[a.to] = v;
      pred_arc_[a.to] = a.id;
      open.push({d + heuristic(a.to), a.to, d});
    });
  }
  if (!reached(goal)) return {};
  Path path{{goal}, {}};
  while (path.vertices.back() != from) {
    path.arcs.push_back(pred_arc_[path.vertices.back()]);
    path.vertices.push_back(pred_[path.vertices.back()]);
  }
  std::reverse(path.vertices.begin(), path.vertices.end());
  std::reverse(path.arcs.begin(), path.arcs.end());
  return path;
}

}  // namespace sitesim::planning::detail
