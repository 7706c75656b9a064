#include "sitesim/engine/event.h"

#include <algorithm>
#include <utility>

#include "sitesim/engine/assert.h"
#include "sitesim/engine/simulation.h"

namespace sitesim::engine {

Event::Event(Simulation& sim) : Event(new EventState(sim)) {}

Event::Event(EventState* state) noexcept : s_(state) {
  if (s_ != nullptr) ++s_->refs;
}

Event::Event(const Event& other) noexcept : s_(other.s_) {
  if (s_ != nullptr) ++s_->refs;
}

Event::~Event() {
  if (s_ != nullptr && --s_->refs == 0) delete s_;
}

Simulation& Event::simulation() const noexcept { return *s_->sim; }
bool Event::triggered() const noexcept { return s_->phase != EventState::Phase::pending; }
bool Event::processed() const noexcept { return s_->phase == EventState::Phase::processed; }
bool Event::ok() const noexcept { return s_->ok; }
const std::any& Event::value() const noexcept { return s_->value; }
void Event::defuse() noexcept { s_->defused = true; }

void Event::succeed(std::any value, int priority) {
  SITESIM_ENGINE_ASSERT(!triggered(), "succeed() of an event already triggered");
  s_->value = std::move(value);
  s_->phase = EventState::Phase::triggered;
  s_->schedule(0.0, priority);
}

void Event::fail(std::exception_ptr error, int priority) {
  SITESIM_ENGINE_ASSERT(!triggered(), "fail() of an event already triggered");
  s_->ok = false;
  s_->error = std::move(error);
  s_->phase = EventState::Phase::triggered;
  s_->schedule(0.0, priority);
}

void Event::on_processed(EventCallback callback) {
  SITESIM_ENGINE_ASSERT(!processed(), "on_processed() of an event already processed");
  s_->callbacks.push_back(EventState::Entry{std::move(callback), {}, nullptr});
}

void EventState::schedule(double delay, int priority) {
  Event self(this);
  sim->schedule(
      delay, [self] { self.state()->process(self); }, priority, "event");
}

void EventState::process(const Event& self) {
  phase = Phase::processed;
  // Callbacks added while these run belong to nobody (SimPy: an error); take
  // the list first so a callback may drop the last other reference.
  std::vector<Entry> run = std::exchange(callbacks, {});
  for (Entry& e : run) {
    if (e.waiter) {
      e.waiter.resume();
    } else {
      e.function(self);
    }
  }
  if (!ok && !defused) std::rethrow_exception(error);
}

namespace {

void cancel_event_wait(WaitSlot& slot, ProcessHandle handle) noexcept {
  auto* state = static_cast<EventState*>(slot.object);
  auto& cbs = state->callbacks;
  cbs.erase(std::remove_if(cbs.begin(), cbs.end(),
                           [&](const EventState::Entry& e) { return e.waiter == handle; }),
            cbs.end());
}

}  // namespace

bool Event::Awaiter::await_suspend(ProcessHandle handle) {
  promise = handle.base;
  EventState& s = *event.state();
  if (s.awaited_by) s.awaited_by(s, handle);
  if (s.phase == EventState::Phase::processed) return false;  // resume at once
  s.callbacks.push_back(EventState::Entry{{}, handle, nullptr});
  promise->wait = WaitSlot{&cancel_event_wait, &s, {}};
  return true;
}

std::any Event::Awaiter::await_resume() {
  if (promise != nullptr) promise->rethrow_interrupt();
  if (!event.ok()) {
    event.defuse();
    std::rethrow_exception(event.state()->error);
  }
  return event.value();
}

Event timeout_event(Simulation& sim, double delay, std::any value) {
  SITESIM_ENGINE_ASSERT(delay >= 0.0, "timeout delay must be >= 0 and not NaN");
  Event e(sim);
  e.state()->value = std::move(value);
  e.state()->phase = EventState::Phase::triggered;
  e.state()->schedule(delay, kNormalPriority);
  return e;
}

}  // namespace sitesim::engine
