#pragma once
// The shared machinery of SimPy-style resources (SimPy's BaseResource): a
// request is an Event appended to a put or a get queue; creating one tries
// to serve its queue at once, and processing a put (get) event serves the
// other queue. Subclasses say when a request can be served (do_put/do_get).
// PriorityResource, Container, Store and FilterStore build on it; each
// resource must outlive the events it created.

#include <any>
#include <functional>
#include <vector>

#include "sitesim/engine/event.h"
#include "sitesim/engine/simulation.h"

namespace sitesim::engine {

class QueuedResource;

/// A put or get request of a QueuedResource: an event with the request's data.
struct RequestState : EventState {
  RequestState(Simulation& s, QueuedResource& r) noexcept : EventState(s), owner(&r) {}
  QueuedResource* owner;
  double amount = 0.0;                          ///< Container
  std::any item;                                ///< Store put
  std::function<bool(const std::any&)> filter;  ///< FilterStore get
  int priority = 0;                             ///< PriorityResource
  double time = 0.0;                            ///< creation time
  bool preempt = true;                          ///< may preempt a holder
  double usage_since = 0.0;                     ///< grant time
  ProcessId holder;                             ///< the process that awaited it
  Event request;                                ///< a release's request
};

/// Base of the SimPy-style resources.
class QueuedResource {
 public:
  explicit QueuedResource(Simulation& sim) noexcept : sim_(&sim) {}
  virtual ~QueuedResource() = default;
  QueuedResource(const QueuedResource&) = delete;
  QueuedResource& operator=(const QueuedResource&) = delete;

  /// The owning simulation.
  Simulation& simulation() const noexcept { return *sim_; }
  /// Requests waiting to put (for a PriorityResource: to be granted a unit).
  std::size_t put_queue_length() const noexcept { return put_queue_.size(); }
  /// Requests waiting to get.
  std::size_t get_queue_length() const noexcept { return get_queue_.size(); }
  /// Withdraws a request not yet served (SimPy's `cancel()`); no-op otherwise.
  void cancel(const Event& request);

 protected:
  /// A new request state of this resource.
  RequestState* new_request() { return new RequestState(*sim_, *this); }
  /// Queues a put request and serves the put queue (SimPy's Put).
  Event make_put(RequestState* request);
  /// Queues a get request and serves the get queue (SimPy's Get).
  Event make_get(RequestState* request);
  /// Serves `request` if it can be now (succeed()s it); returns whether the
  /// next request in the queue should be tried as well.
  virtual bool do_put(RequestState& request) = 0;
  virtual bool do_get(RequestState& request) = 0;
  /// Where a new put request goes in the put queue (default: the back).
  virtual void insert_put(Event request) { put_queue_.push_back(std::move(request)); }

  void trigger_put();
  void trigger_get();

  Simulation* sim_;
  std::vector<Event> put_queue_;
  std::vector<Event> get_queue_;
};

/// The RequestState of a request event (precondition: made by a QueuedResource).
inline RequestState& request_state(const Event& e) noexcept {
  return *static_cast<RequestState*>(e.state());
}

}  // namespace sitesim::engine
