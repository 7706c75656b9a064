#include "sitesim/engine/event_queue.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "sitesim/engine/assert.h"

namespace sitesim::engine {

// Why a 4-ary heap rather than std::push_heap/pop_heap (binary): the depth
// halves, and the four children of a node are adjacent in memory, so a
// sift-down touches about half as many cache lines at queue sizes of 10^4 and
// more. Lazy cancellation needs nothing beyond push and pop-min.
namespace {
constexpr std::size_t kArity = 4;

// Order-preserving map of a double onto uint64: flip all bits of negatives,
// set the sign bit of non-negatives (+0.0 and -0.0 are made equal first).
std::uint64_t time_key(double t) noexcept {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(t + 0.0);
  return (bits >> 63) != 0 ? ~bits : bits | (std::uint64_t{1} << 63);
}

double key_time(std::uint64_t key) noexcept {
  return std::bit_cast<double>((key >> 63) != 0 ? key & ~(std::uint64_t{1} << 63) : ~key);
}
}  // namespace

EventQueue::EventQueue() = default;
EventQueue::~EventQueue() { clear(); }

std::uint32_t EventQueue::allocate_slot() {
  if (!free_slots_.empty()) {
    const std::uint32_t s = free_slots_.back();
    free_slots_.pop_back();
    return s;
  }
  if ((slots_used_ & (kChunkSize - 1)) == 0) chunks_.push_back(std::make_unique<Slot[]>(kChunkSize));
  return slots_used_++;
}

EventId EventQueue::push(double time, int priority, Callback callback, const char* label) {
  SITESIM_ENGINE_ASSERT(!std::isnan(time), "event time must not be NaN");
  SITESIM_ENGINE_ASSERT(priority >= kMinPriority && priority <= kMaxPriority, "priority out of range");
  SITESIM_ENGINE_ASSERT(next_seq_ <= kSeqMask, "event sequence exhausted");
  const std::uint32_t s = allocate_slot();
  Slot& slot = slot_ref(s);
  slot.callback = std::move(callback);
  slot.label = label;
  slot.seq = next_seq_++;
  heap_.push_back(Entry{});
  const auto biased = static_cast<std::uint64_t>(priority - kMinPriority);
  sift_up(heap_.size() - 1, Entry{time_key(time), (biased << 48) | slot.seq, s});
  ++live_;
  return EventId{slot.seq, s};
}

bool EventQueue::cancel(EventId id) noexcept {
  if (!id.valid() || id.slot >= slots_used_) return false;
  Slot& slot = slot_ref(id.slot);
  if (slot.seq != id.seq) return false;
  slot.seq = 0;
  slot.callback.reset();
  free_slots_.push_back(id.slot);
  --live_;
  // Stale entries cost memory and pop time; purge them once they dominate.
  if (heap_.size() > 4096 && heap_.size() > 2 * live_ + 1) compact();
  return true;
}

void EventQueue::sift_up(std::size_t hole, Entry e) noexcept {
  while (hole > 0) {
    const std::size_t parent = (hole - 1) / kArity;
    if (!before(e, heap_[parent])) break;
    heap_[hole] = heap_[parent];
    hole = parent;
  }
  heap_[hole] = e;
}

void EventQueue::sift_down(std::size_t hole, Entry e) noexcept {
  const std::size_t n = heap_.size();
  for (;;) {
    const std::size_t first = hole * kArity + 1;
    if (first >= n) break;
    const std::size_t last = std::min(first + kArity, n);
    std::size_t best = first;
    for (std::size_t c = first + 1; c < last; ++c) best = before(heap_[c], heap_[best]) ? c : best;
    if (!before(heap_[best], e)) break;
    heap_[hole] = heap_[best];
    hole = best;
  }
  heap_[hole] = e;
}

void EventQueue::pop_front() noexcept {
  const Entry last = heap_.back();
  heap_.pop_back();
  if (!heap_.empty()) sift_down(0, last);
}

void EventQueue::drop_stale_front() noexcept {
  while (!heap_.empty() && is_stale(heap_.front())) pop_front();
}

bool EventQueue::pop_until(double limit, PoppedEvent& out) {
  drop_stale_front();
  if (heap_.empty() || heap_.front().time_key > time_key(limit)) return false;
  const Entry& e = heap_.front();
  out = PoppedEvent{key_time(e.time_key), static_cast<int>(e.order_key >> 48) + kMinPriority,
                    seq_of(e), e.slot};
  slot_ref(e.slot).seq = 0;  // no longer cancellable: it is running
  --live_;
  pop_front();
  return true;
}

double EventQueue::next_time() {
  drop_stale_front();
  SITESIM_ENGINE_ASSERT(!heap_.empty(), "next_time() on an empty queue");
  return key_time(heap_.front().time_key);
}

const char* EventQueue::label(std::uint32_t slot) const noexcept {
  const char* l = slot_ref(slot).label;
  return l != nullptr ? l : "";
}

void EventQueue::release(std::uint32_t slot) noexcept {
  Slot& s = slot_ref(slot);
  s.callback.reset();
  s.label = nullptr;
  free_slots_.push_back(slot);
}

void EventQueue::compact() {
  std::erase_if(heap_, [this](const Entry& e) { return is_stale(e); });
  // Floyd's bottom-up heap construction, O(n).
  if (heap_.size() < 2) return;
  for (std::size_t i = (heap_.size() - 2) / kArity + 1; i-- > 0;) sift_down(i, heap_[i]);
}

void EventQueue::clear() noexcept {
  for (const Entry& e : heap_) {
    Slot& s = slot_ref(e.slot);
    if (s.seq == seq_of(e)) {
      s.seq = 0;
      s.callback.reset();
      free_slots_.push_back(e.slot);
    }
  }
  heap_.clear();
  live_ = 0;
}

}  // namespace sitesim::engine
