#include "sitesim/activities/scenario.h"

#include <cmath>

namespace sitesim::activities {

double Distribution::mean() const {
  switch (kind) {
    case Kind::fixed:
      return a;
    case Kind::exponential:
      return a;
    case Kind::uniform:
      return 0.5 * (a + b);
    case Kind::triangular:
      return (a + b + c) / 3.0;
    case Kind::normal:
      return a;
    case Kind::lognormal:
      return a;
    case Kind::pert:
      return (a + 4.0 * b + c) / 6.0;
  }
  return a;
}

const NamedPoint* Site::point(const std::string& name) const {
  for (const auto& p : points)
    if (p.name == name) return &p;
  return nullptr;
}

int Site::obstacle_index(const std::string& id) const {
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    if (obstacles[i].id == id) return static_cast<int>(i);
  return -1;
}

namespace {
template <class T>
const T* find_by_id(const std::vector<T>& items, const std::string& id) {
  for (const auto& x : items)
    if (x.id == id) return &x;
  return nullptr;
}
}  // namespace

const Worker* Scenario::worker(const std::string& id) const { return find_by_id(workers, id); }
const Fleet* Scenario::fleet(const std::string& id) const { return find_by_id(fleets, id); }
const ResourceSpec* Scenario::resource(const std::string& id) const {
  return find_by_id(resources, id);
}
const Activity* Scenario::activity(const std::string& id) const {
  return find_by_id(activities, id);
}

}  // namespace sitesim::activities
