#pragma once
// SimPy's Resource, PriorityResource and PreemptiveResource in one class:
// `capacity` units granted to request events in (priority, request time)
// order, FIFO among equals; when preemptive, a request that finds every unit
// taken bumps the holder with the worst (priority, time) if that is worse
// than its own, interrupting the holder's process with a Preempted cause.
// Unlike the fast Resource (resource.h), grants follow SimPy's event
// ordering exactly: a grant is an event processed at kNormalPriority, and a
// release frees the unit at once but grants it to the queue only when its
// own release event is processed.

#include "sitesim/engine/queued_resource.h"

namespace sitesim::engine {

class PriorityResource;

/// The Interrupt cause given to a preempted holder (SimPy's Preempted).
struct Preempted {
  Event by;                    ///< the preempting request
  double usage_since = 0.0;    ///< when the holder was granted the unit
  PriorityResource* resource;  ///< the resource lost
};

class PriorityResource : public QueuedResource {
 public:
  /// `capacity` >= 1 units; `preemptive` makes it SimPy's PreemptiveResource.
  PriorityResource(Simulation& sim, int capacity, bool preemptive = false);

  /// A request as SimPy's `with resource.request() as req:` block: awaitable
  /// (`co_await req`), usable in conditions (`req.event() | timeout`), and
  /// on destruction withdrawn if still queued and released (a release event).
  class Request {
   public:
    Request(PriorityResource& resource, Event event) noexcept
        : resource_(&resource), event_(std::move(event)) {}
    Request(Request&& other) noexcept
        : resource_(std::exchange(other.resource_, nullptr)), event_(std::move(other.event_)) {}
    Request& operator=(Request&&) = delete;
    Request(const Request&) = delete;
    Request& operator=(const Request&) = delete;
    ~Request();
    /// The request event (triggered when granted).
    const Event& event() const noexcept { return event_; }
    operator const Event&() const noexcept { return event_; }  // NOLINT: used in conditions
    Event::Awaiter operator co_await() const { return Event::Awaiter{event_}; }
    /// When the unit was granted.
    double usage_since() const noexcept { return request_state(event_).usage_since; }

   private:
    PriorityResource* resource_;
    Event event_;
  };

  /// Requests one unit; lower `priority` first; `preempt` lets it bump a
  /// worse holder of a preemptive resource.
  Request request(int priority = 0, bool preempt = true);
  /// Returns the unit of `request` (if it still holds one); the returned
  /// release event grants it to the queue when processed (SimPy's release()).
  Event release(const Event& request);

  /// Number of units.
  int capacity() const noexcept { return capacity_; }
  /// Units granted now.
  int count() const noexcept { return static_cast<int>(users_.size()); }

 private:
  bool do_put(RequestState& request) override;
  bool do_get(RequestState& release) override;
  void insert_put(Event request) override;
  void preempt_for(RequestState& request);

  int capacity_;
  bool preemptive_;
  std::vector<Event> users_;
};

}  // namespace sitesim::engine
