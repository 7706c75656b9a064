#include "sitesim/engine/resource.h"

#include <algorithm>

#include "sitesim/engine/assert.h"

namespace sitesim::engine {

Holding::Holding(Resource& resource) noexcept
    : resource_(&resource), sim_(&resource.simulation()) {}

Holding& Holding::operator=(Holding&& other) noexcept {
  if (this != &other) {
    release();
    resource_ = std::exchange(other.resource_, nullptr);
    sim_ = other.sim_;
  }
  return *this;
}

void Holding::release() noexcept {
  Resource* r = std::exchange(resource_, nullptr);
  // At teardown the Resource may already be gone; the Simulation is not.
  if (r == nullptr || sim_->tearing_down()) return;
  r->release();
}

Resource::Resource(Simulation& sim, int capacity, QueueDiscipline discipline)
    : sim_(&sim),
      capacity_(capacity),
      discipline_(discipline),
      busy_(sim.now()),
      queue_(sim.now()) {
  SITESIM_ENGINE_ASSERT(capacity >= 1, "resource capacity must be >= 1");
}

bool Resource::try_grant() noexcept {
  if (in_use_ >= capacity_ || !waiting_.empty()) return false;
  ++in_use_;
  busy_.update(sim_->now(), in_use_);
  waits_.add(0.0);
  return true;
}

void Resource::enqueue(ProcessHandle handle, int priority) {
  const int key = discipline_ == QueueDiscipline::priority ? priority : 0;
  waiting_.push_back(Waiter{key, next_seq_++, sim_->now(), handle});
  std::push_heap(waiting_.begin(), waiting_.end(), Later{});
  queue_.update(sim_->now(), static_cast<double>(waiting_.size()));
  handle.promise().wait = WaitSlot{&withdraw, this, {}};
}

void Resource::withdraw(WaitSlot& slot, ProcessHandle handle) {
  auto* r = static_cast<Resource*>(slot.object);
  if (slot.event.valid()) {  // granted at this instant, not yet resumed
    r->sim_->cancel(slot.event);
    r->release();
    return;
  }
  auto it = std::find_if(r->waiting_.begin(), r->waiting_.end(),
                         [&](const Waiter& w) { return w.handle == handle; });
  if (it == r->waiting_.end()) return;
  r->waiting_.erase(it);
  std::make_heap(r->waiting_.begin(), r->waiting_.end(), Later{});
  r->queue_.update(r->sim_->now(), static_cast<double>(r->waiting_.size()));
}

void Resource::release() {
  SITESIM_ENGINE_ASSERT(in_use_ > 0, "release() of a resource with no unit in use");
  const double now = sim_->now();
  if (waiting_.empty()) {
    --in_use_;
    busy_.update(now, in_use_);
    return;
  }
  // Hand the unit straight to the head of the queue: in_use_ is unchanged.
  std::pop_heap(waiting_.begin(), waiting_.end(), Later{});
  const Waiter next = waiting_.back();
  waiting_.pop_back();
  queue_.update(now, static_cast<double>(waiting_.size()));
  waits_.add(now - next.since);
  next.handle.promise().wait.event = sim_->resume_later(next.handle, 0.0, kUrgentPriority);
}

double Resource::utilisation() const noexcept {
  return busy_.mean(sim_->now()) / static_cast<double>(capacity_);
}

double Resource::mean_queue_length() const noexcept { return queue_.mean(sim_->now()); }

void Resource::reset_statistics() noexcept {
  busy_.reset(sim_->now());
  queue_.reset(sim_->now());
  waits_.reset();
}

}  // namespace sitesim::engine
