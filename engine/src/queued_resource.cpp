#include "sitesim/engine/queued_resource.h"

#include <algorithm>

namespace sitesim::engine {

Event QueuedResource::make_put(RequestState* request) {
  Event e(request);
  request->time = sim_->now();
  insert_put(e);
  e.on_processed([this](const Event&) { trigger_get(); });
  trigger_put();
  return e;
}

Event QueuedResource::make_get(RequestState* request) {
  Event e(request);
  request->time = sim_->now();
  get_queue_.push_back(e);
  e.on_processed([this](const Event&) { trigger_put(); });
  trigger_get();
  return e;
}

void QueuedResource::cancel(const Event& request) {
  if (request.triggered()) return;
  for (std::vector<Event>* q : {&put_queue_, &get_queue_}) {
    auto it = std::find(q->begin(), q->end(), request);
    if (it != q->end()) q->erase(it);
  }
}

namespace {

// SimPy's BaseResource._trigger_put/_trigger_get: serve the queue in order
// while the subclass says to go on; served requests leave it.
template <class Serve>
void serve(std::vector<Event>& queue, Serve&& serve_one) {
  std::size_t i = 0;
  while (i < queue.size()) {
    Event e = queue[i];
    const bool proceed = serve_one(request_state(e));
    if (!e.triggered()) {
      ++i;
    } else {
      queue.erase(queue.begin() + static_cast<std::ptrdiff_t>(i));
    }
    if (!proceed) break;
  }
}

}  // namespace

void QueuedResource::trigger_put() {
  serve(put_queue_, [this](RequestState& r) { return do_put(r); });
}

void QueuedResource::trigger_get() {
  serve(get_queue_, [this](RequestState& r) { return do_get(r); });
}

}  // namespace sitesim::engine
