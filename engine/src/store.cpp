#include "sitesim/engine/store.h"

#include "sitesim/engine/assert.h"
#include "sitesim/engine/simulation.h"

namespace sitesim::engine {

Container::Container(Simulation& sim, double capacity, double initial)
    : QueuedResource(sim), capacity_(capacity), level_(initial) {
  SITESIM_ENGINE_ASSERT(capacity > 0.0, "container capacity must be > 0");
  SITESIM_ENGINE_ASSERT(initial >= 0.0 && initial <= capacity,
                        "initial level outside [0, capacity]");
}

Event Container::put(double amount) {
  SITESIM_ENGINE_ASSERT(amount > 0.0 && amount <= capacity_, "amount outside (0, capacity]");
  RequestState* r = new_request();
  r->amount = amount;
  return make_put(r);
}

Event Container::get(double amount) {
  SITESIM_ENGINE_ASSERT(amount > 0.0 && amount <= capacity_, "amount outside (0, capacity]");
  RequestState* r = new_request();
  r->amount = amount;
  return make_get(r);
}

bool Container::do_put(RequestState& r) {
  if (capacity_ - level_ < r.amount) return false;  // head-of-line blocking
  level_ += r.amount;
  Event(&r).succeed();
  return true;
}

bool Container::do_get(RequestState& r) {
  if (level_ < r.amount) return false;
  level_ -= r.amount;
  Event(&r).succeed();
  return true;
}

AnyStore::AnyStore(Simulation& sim, double capacity, bool filtered)
    : QueuedResource(sim), capacity_(capacity), filtered_(filtered) {
  SITESIM_ENGINE_ASSERT(capacity >= 1.0, "store capacity must be >= 1");
}

Event AnyStore::put(std::any item) {
  RequestState* r = new_request();
  r->item = std::move(item);
  return make_put(r);
}

Event AnyStore::get(std::function<bool(const std::any&)> filter) {
  RequestState* r = new_request();
  r->filter = std::move(filter);
  return make_get(r);
}

bool AnyStore::do_put(RequestState& r) {
  if (static_cast<double>(items_.size()) < capacity_) {
    items_.push_back(std::move(r.item));
    Event(&r).succeed();
  }
  return false;  // SimPy's Store serves the head only
}

bool AnyStore::do_get(RequestState& r) {
  for (auto it = items_.begin(); it != items_.end(); ++it) {
    if (!r.filter || r.filter(*it)) {
      std::any item = std::move(*it);
      items_.erase(it);
      Event(&r).succeed(std::move(item));
      break;
    }
    if (!filtered_) break;
  }
  return filtered_;  // a FilterStore tries every waiting getter
}

}  // namespace sitesim::engine
