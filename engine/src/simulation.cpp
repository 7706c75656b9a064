#include "sitesim/engine/simulation.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "sitesim/engine/assert.h"

namespace sitesim::engine {

Simulation::Simulation() = default;

Simulation::~Simulation() {
  // Frames first (their locals may hold RAII guards, which check
  // tearing_down()), in table order so teardown is deterministic; then the
  // pending callbacks, some of which hold handles of the frames just destroyed
  // but are never invoked.
  tearing_down_ = true;
  for (ProcessRecord& r : processes_) {
    if (r.handle) std::exchange(r.handle, {}).destroy();
  }
  queue_.clear();
}

EventId Simulation::schedule(double delay, Callback callback, int priority, const char* label) {
  SITESIM_ENGINE_ASSERT(delay >= 0.0, "delay must be >= 0 and not NaN");
  return queue_.push(now_ + delay, priority, std::move(callback), label);
}

EventId Simulation::schedule_at(double time, Callback callback, int priority, const char* label) {
  SITESIM_ENGINE_ASSERT(time >= now_, "cannot schedule in the past");
  return queue_.push(time, priority, std::move(callback), label);
}

void Simulation::execute(const PoppedEvent& event) {
  now_ = event.time;
  ++executed_;
  if (trace_ != nullptr) {
    trace_->on_event(TraceEvent{event.time, event.priority, event.seq, queue_.label(event.slot)});
  }
  // Release the slot even when the callback throws: the error reaches the
  // caller and the queue stays consistent.
  struct Release {
    EventQueue& queue;
    std::uint32_t slot;
    ~Release() { queue.release(slot); }
  } release{queue_, event.slot};
  queue_.callback(event.slot)();
  if (failure_) [[unlikely]] {
    std::rethrow_exception(std::exchange(failure_, nullptr));
  }
}

void Simulation::run_until(double t) {
  SITESIM_ENGINE_ASSERT(!std::isnan(t), "run_until(NaN)");
  // stop() lowers the limit, so the loop needs no separate flag test.
  limit_ = t;
  PoppedEvent event;
  while (queue_.pop_until(limit_, event)) execute(event);
  if (limit_ != t) return;  // stopped
  if (std::isfinite(t) && t > now_) now_ = t;
}

void Simulation::run() { run_until(std::numeric_limits<double>::infinity()); }

void Simulation::run_before(double t) {
  SITESIM_ENGINE_ASSERT(t > now_, "run_before(t) needs t > now()");
  schedule_at(
      t, [this] { stop(); }, kUrgentPriority, "stop");
  run();
  now_ = t;
}

bool Simulation::step() {
  PoppedEvent event;
  if (!queue_.pop_until(std::numeric_limits<double>::infinity(), event)) return false;
  execute(event);
  return true;
}

namespace {
// The callback of a process wake-up, built in its queue slot (EventQueue::emplace).
struct Resume {
  ProcessHandle handle;
  void operator()() const { handle.resume(); }
};
}  // namespace

EventId Simulation::resume_later(ProcessHandle handle, double delay, int priority) {
  SITESIM_ENGINE_ASSERT(delay >= 0.0, "delay must be >= 0 and not NaN");
  return queue_.emplace(now_ + delay, priority, Resume{handle}, handle.promise().label());
}

void Simulation::cancel_wake(WaitSlot& slot, ProcessHandle handle) noexcept {
  handle.promise().sim->cancel(slot.event);
}

void Simulation::interrupt(ProcessId id, std::any cause) {
  SITESIM_ENGINE_ASSERT(is_alive(id), "interrupt() of a process that has finished");
  schedule(
      0.0, [this, id, c = std::move(cause)]() mutable { deliver_interrupt(id, std::move(c)); },
      kUrgentPriority, "interrupt");
}

void Simulation::deliver_interrupt(ProcessId id, std::any cause) {
  if (!is_alive(id)) return;  // finished meanwhile, as in SimPy
  const ProcessHandle handle = processes_[id.index].handle;
  PromiseBase& p = handle.promise();
  if (p.wait.cancel != nullptr) p.wait.cancel(p.wait, handle);
  p.wait = {};
  p.interrupted = true;
  p.extras().cause = std::move(cause);
  handle.resume();
}

Event Simulation::completion(ProcessId id) {
  if (!is_alive(id)) {
    Event done(*this);
    done.state()->phase = EventState::Phase::processed;
    return done;
  }
  Event& done = processes_[id.index].done;
  if (!done) done = Event(*this);
  return done;
}

ProcessId Simulation::start_handle(ProcessHandle handle, std::string&& name) {
  SITESIM_ENGINE_ASSERT(handle, "start() of an empty Process");
  std::uint32_t index = 0;
  if (!free_processes_.empty()) {
    index = free_processes_.back();
    free_processes_.pop_back();
  } else {
    index = static_cast<std::uint32_t>(processes_.size());
    processes_.emplace_back();
  }
  ProcessRecord& record = processes_[index];
  record.handle = handle;
  PromiseBase& promise = handle.promise();
  promise.sim = this;
  if (!name.empty()) promise.extras().name = std::move(name);
  promise.index = index;
  ++live_processes_;
  resume_later(handle, 0.0, kUrgentPriority);
  return ProcessId{index, record.generation};
}

bool Simulation::is_alive(ProcessId id) const noexcept {
  if (!id.valid() || id.index >= processes_.size()) return false;
  const ProcessRecord& r = processes_[id.index];
  return r.generation == id.generation && r.handle;
}

void Simulation::add_joiner(ProcessId id, ProcessHandle handle) {
  processes_[id.index].joiners.push_back(handle);
  handle.promise().wait = WaitSlot{&cancel_join, nullptr, {}};
}

void Simulation::cancel_join(WaitSlot& slot, ProcessHandle handle) noexcept {
  if (slot.event.valid()) {  // already woken: drop the wake-up
    handle.promise().sim->cancel(slot.event);
    return;
  }
  // The table may have grown since: find the record again by index.
  Simulation& sim = *handle.promise().sim;
  for (ProcessRecord& r : sim.processes_) {
    auto it = std::find(r.joiners.begin(), r.joiners.end(), handle);
    if (it != r.joiners.end()) {
      r.joiners.erase(it);
      return;
    }
  }
}

void Simulation::finish_process(ProcessHandle handle) noexcept {
  ProcessRecord& record = processes_[handle.promise().index];
  if (tearing_down_) return;  // the destructor owns the frame now
  record.handle = {};
  ++record.generation;
  --live_processes_;
  // The completion event first (SimPy schedules the process event as the
  // body ends).
  if (record.done) [[unlikely]]
    complete(std::exchange(record.done, Event{}), handle.promise());
  // Joiners wake in the order they started waiting. Scheduling can only fail
  // by running out of memory, which terminates (noexcept) as elsewhere.
  for (ProcessHandle joiner : record.joiners) {
    joiner.promise().wait =
        WaitSlot{&cancel_wake, nullptr, resume_later(joiner, 0.0, kUrgentPriority)};
  }
  record.joiners.clear();
  free_processes_.push_back(handle.promise().index);
  handle.destroy();
}

void Simulation::complete(Event done, PromiseBase& promise) {
  if (!promise.has_extras()) {
    done.succeed();
  } else if (promise.extras().error) {
    done.defuse();  // the failure already propagates from run()
    done.fail(promise.extras().error);
  } else {
    done.succeed(std::move(promise.extras().result));
  }
}

void Simulation::fail_process(std::exception_ptr error) noexcept {
  // Keep the first failure; the loop rethrows it after the current event.
  if (!failure_) failure_ = std::move(error);
}

}  // namespace sitesim::engine
