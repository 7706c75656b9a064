// any_of / all_of condition events with SimPy 4's rules: a member's
// processing callback counts it and triggers the condition (processed later
// as an event of its own); the value is built when the condition is
// processed, from the members processed by then.

#include <algorithm>
#include <utility>

#include "sitesim/engine/assert.h"
#include "sitesim/engine/event.h"
#include "sitesim/engine/simulation.h"

namespace sitesim::engine {

namespace {

struct ConditionState : EventState {
  ConditionState(Simulation& s, bool every, std::vector<Event> members)
      : EventState(s), all(every), events(std::move(members)) {
    is_condition = true;
  }
  // A member may outlive the condition: take the checks back.
  ~ConditionState() override { remove_checks(); }

  void remove_checks() noexcept {
    for (Event& e : events) {
      auto& cbs = e.state()->callbacks;
      cbs.erase(
          std::remove_if(cbs.begin(), cbs.end(), [this](const Entry& x) { return x.tag == this; }),
          cbs.end());
      if (e.state()->is_condition) static_cast<ConditionState*>(e.state())->remove_checks();
    }
  }
  void populate(ConditionValue& out) const {
    for (const Event& e : events) {
      if (e.state()->is_condition) {
        static_cast<const ConditionState*>(e.state())->populate(out);
      } else if (e.processed()) {
        out.events_.push_back(e);
      }
    }
  }
  void check(const Event& member) {
    if (phase != Phase::pending) return;
    ++count;
    Event self(this);
    if (!member.ok()) {
      member.state()->defused = true;
      self.fail(member.state()->error);
    } else if (all ? count == events.size() : count > 0) {
      self.succeed();
    }
  }

  bool all;
  std::vector<Event> events;
  std::size_t count = 0;
};

Event make_condition(Simulation& sim, bool all, std::vector<Event> members) {
  auto* c = new ConditionState(sim, all, std::move(members));
  Event self(c);
  if (c->events.empty()) {
    self.succeed(ConditionValue{});
    return self;
  }
  for (Event& e : c->events) {
    SITESIM_ENGINE_ASSERT(&e.simulation() == &sim, "condition over another simulation's event");
    if (e.processed()) {
      c->check(e);
    } else {
      e.state()->callbacks.push_back(
          EventState::Entry{[c](const Event& m) { c->check(m); }, {}, c});
    }
  }
  self.on_processed([c](const Event&) {
    c->remove_checks();
    if (!c->ok) return;
    ConditionValue value;
    c->populate(value);
    c->value = std::move(value);
  });
  return self;
}

}  // namespace

std::vector<std::any> ConditionValue::values() const {
  std::vector<std::any> out;
  out.reserve(events_.size());
  for (const Event& e : events_) out.push_back(e.value());
  return out;
}

bool ConditionValue::contains(const Event& event) const noexcept {
  return std::find(events_.begin(), events_.end(), event) != events_.end();
}

const std::any& ConditionValue::operator[](const Event& event) const {
  const auto it = std::find(events_.begin(), events_.end(), event);
  SITESIM_ENGINE_ASSERT(it != events_.end(), "event not in the condition's value");
  return it->value();
}

Event any_of(Simulation& sim, std::vector<Event> events) {
  return make_condition(sim, false, std::move(events));
}

Event all_of(Simulation& sim, std::vector<Event> events) {
  return make_condition(sim, true, std::move(events));
}

Event operator|(const Event& a, const Event& b) { return any_of(a.simulation(), {a, b}); }
Event operator&(const Event& a, const Event& b) { return all_of(a.simulation(), {a, b}); }

}  // namespace sitesim::engine
