#include "sitesim/engine/priority_resource.h"

#include <algorithm>
#include <tuple>

#include "sitesim/engine/assert.h"
#include "sitesim/engine/simulation.h"

namespace sitesim::engine {

namespace {

// SimPy's PriorityRequest.key: (priority, time, not preempt).
auto key(const RequestState& r) { return std::make_tuple(r.priority, r.time, !r.preempt); }

// The process awaiting a request is the one a preemption interrupts.
void record_holder(EventState& self, ProcessHandle handle) {
  static_cast<RequestState&>(self).holder = self.sim->id_of(handle);
}

}  // namespace

PriorityResource::PriorityResource(Simulation& sim, int capacity, bool preemptive)
    : QueuedResource(sim), capacity_(capacity), preemptive_(preemptive) {
  SITESIM_ENGINE_ASSERT(capacity >= 1, "resource capacity must be >= 1");
}

PriorityResource::Request::~Request() {
  if (resource_ == nullptr || resource_->simulation().tearing_down()) return;
  resource_->cancel(event_);
  resource_->release(event_);
}

PriorityResource::Request PriorityResource::request(int priority, bool preempt) {
  RequestState* r = new_request();
  r->priority = priority;
  r->preempt = preempt;
  r->awaited_by = &record_holder;
  r->time = sim_->now();
  return Request(*this, make_put(r));
}

Event PriorityResource::release(const Event& request) {
  RequestState* r = new_request();
  r->request = request;
  return make_get(r);
}

void PriorityResource::insert_put(Event request) {
  // Stable by key, as SimPy's SortedQueue (append, then a stable sort).
  const auto k = key(request_state(request));
  auto it =
      std::upper_bound(put_queue_.begin(), put_queue_.end(), k,
                       [](const auto& kk, const Event& e) { return kk < key(request_state(e)); });
  put_queue_.insert(it, std::move(request));
}

void PriorityResource::preempt_for(RequestState& request) {
  // The holder with the largest key, the last such in grant order (SimPy
  // takes the last of a stable sort).
  auto worst = users_.begin();
  for (auto it = users_.begin(); it != users_.end(); ++it) {
    if (!(key(request_state(*it)) < key(request_state(*worst)))) worst = it;
  }
  if (!(key(request) < key(request_state(*worst)))) return;
  const Event bumped = *worst;
  users_.erase(worst);
  RequestState& b = request_state(bumped);
  if (sim_->is_alive(b.holder)) {
    sim_->interrupt(b.holder, Preempted{Event(&request), b.usage_since, this});
  }
}

bool PriorityResource::do_put(RequestState& request) {
  if (preemptive_ && request.preempt && count() >= capacity_) preempt_for(request);
  if (count() < capacity_) {
    users_.push_back(Event(&request));
    request.usage_since = sim_->now();
    Event(&request).succeed();
  }
  return false;  // SimPy's Resource serves one request per trigger
}

bool PriorityResource::do_get(RequestState& release) {
  auto it = std::find(users_.begin(), users_.end(), release.request);
  if (it != users_.end()) users_.erase(it);
  Event(&release).succeed();
  return false;
}

}  // namespace sitesim::engine
