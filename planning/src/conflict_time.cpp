// Time in conflict as a measure of a union of intervals (conflict_time.h).
#include "sitesim/planning/conflict_time.h"

#include <algorithm>
#include <limits>
#include <map>
#include <string_view>

namespace sitesim::planning {

double union_length(std::vector<std::pair<double, double>> spans) {
  std::sort(spans.begin(), spans.end());
  double total = 0.0, reach = -std::numeric_limits<double>::infinity();
  for (const auto& [b, e] : spans) {
    if (e <= b || e <= reach) continue;  // empty, or inside what is counted
    total += e - std::max(b, reach);
    reach = e;
  }
  return total;
}

std::vector<std::size_t> body_groups(const std::vector<MovingBody>& bodies) {
  std::map<std::string_view, std::size_t> first;
  std::vector<std::size_t> out(bodies.size());
  for (std::size_t i = 0; i < bodies.size(); ++i)
    out[i] = first.try_emplace(bodies[i].id, i).first->second;
  return out;
}

double conflict_time(const std::vector<Conflict>& conflicts,
                     const std::vector<MovingBody>& bodies) {
  // The bodies in the order of their first part (the sum's order is then
  // fixed by the bodies, whatever the conflicts' order).
  std::map<std::string_view, std::size_t> first;
  for (const Conflict& c : conflicts) {
    auto [it, fresh] = first.try_emplace(bodies.at(c.body).id, c.body);
    if (!fresh) it->second = std::min(it->second, c.body);
  }
  std::map<std::size_t, std::vector<std::pair<double, double>>> by_body;
  for (const Conflict& c : conflicts)
    by_body[first.at(bodies[c.body].id)].emplace_back(c.begin, c.end);
  double total = 0.0;
  for (auto& [index, spans] : by_body) total += union_length(std::move(spans));
  return total;
}

}  // namespace sitesim::planning
