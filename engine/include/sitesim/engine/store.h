#pragma once
// SimPy's Container, Store and FilterStore: put and get are events
// (`co_await tank.get(30)`, `auto item = co_await store.get()`), served in
// SimPy's order. Container queues strictly first come first served per side
// (a large get at the head blocks smaller ones); Store hands items out in the
// order they were put, to getters in the order they asked; FilterStore gives
// each waiting getter, in request order, the first item it accepts.
// Level (level.h) is the fast process-only twin of Container.

#include <any>
#include <deque>
#include <functional>
#include <limits>

#include "sitesim/engine/queued_resource.h"

namespace sitesim::engine {

/// A continuous amount in [0, capacity] (SimPy's Container).
class Container : public QueuedResource {
 public:
  Container(Simulation& sim, double capacity = std::numeric_limits<double>::infinity(),
            double initial = 0.0);
  /// Event triggered once `amount` (in [0, capacity]) has been added.
  Event put(double amount);
  /// Event triggered once `amount` (in [0, capacity]) has been taken.
  Event get(double amount);
  double level() const noexcept { return level_; }
  double capacity() const noexcept { return capacity_; }

 private:
  bool do_put(RequestState& r) override;
  bool do_get(RequestState& r) override;
  double capacity_;
  double level_;
};

/// Items of any type (type-erased base of Store<T> and FilterStore<T>).
class AnyStore : public QueuedResource {
 public:
  /// Holds at most `capacity` >= 1 items; `filtered` makes gets scan every
  /// waiting getter against every item (FilterStore).
  AnyStore(Simulation& sim, double capacity, bool filtered);
  /// Event triggered once the item is stored.
  Event put(std::any item);
  /// Event whose value is the item taken: the oldest, or the oldest that
  /// `filter` accepts.
  Event get(std::function<bool(const std::any&)> filter = {});
  /// Items stored now.
  std::size_t size() const noexcept { return items_.size(); }

 private:
  bool do_put(RequestState& r) override;
  bool do_get(RequestState& r) override;
  double capacity_;
  bool filtered_;
  std::deque<std::any> items_;
};

/// A store of T items (SimPy's Store): `co_await s.put(x)`;
/// `T x = std::any_cast<T>(co_await s.get())`.
template <class T>
class Store : public AnyStore {
 public:
  explicit Store(Simulation& sim, double capacity = std::numeric_limits<double>::infinity())
      : AnyStore(sim, capacity, false) {}
  Event put(T item) { return AnyStore::put(std::any(std::move(item))); }
  Event get() { return AnyStore::get(); }
};

/// A store whose gets take the first item a predicate accepts (SimPy's FilterStore).
template <class T>
class FilterStore : public AnyStore {
 public:
  explicit FilterStore(Simulation& sim, double capacity = std::numeric_limits<double>::infinity())
      : AnyStore(sim, capacity, true) {}
  Event put(T item) { return AnyStore::put(std::any(std::move(item))); }
  /// `filter(const T&) -> bool`; no filter takes any item.
  template <class F>
  Event get(F filter) {
    return AnyStore::get(
        [f = std::move(filter)](const std::any& a) { return f(std::any_cast<const T&>(a)); });
  }
  Event get() { return AnyStore::get(); }
};

}  // namespace sitesim::engine
