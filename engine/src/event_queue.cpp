#include "sitesim/engine/event_queue.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "event_key.h"
#include "sitesim/engine/assert.h"

namespace sitesim::engine {

// Why a 4-ary heap of 16-byte keys rather than std::push_heap/pop_heap of
// fat entries: the depth halves, and the four children of a node fill exactly
// one cache line, so a sift-down level costs one line and three branch-free
// 128-bit comparisons. Sift-down is Wegener's bottom-up variant: descend along
// the smaller children to a leaf without comparing against the moving key,
// then sift it up; the key that refills the root (the last one, or a new
// event in a hold) almost always belongs near the bottom, so this saves a
// comparison and a mispredicted exit per level. Lazy cancellation needs
// nothing beyond push and pop-min.
namespace {
using detail::Key;
using detail::key_priority;
using detail::key_time;
using detail::kSentinel;
using detail::time_key;

// Index (0..3) of the smallest of c[0..3]: two pairs, then the pair winners,
// combined with masks so that the whole selection compiles to compares and
// conditional moves (random event times make a branch here mispredict half
// the time, which cost more than the memory access).
[[gnu::always_inline]] inline std::size_t smallest_of_four(const Key* c) noexcept {
  const auto b1 = static_cast<std::size_t>(c[1] < c[0]);
  const auto b3 = static_cast<std::size_t>(c[3] < c[2]);
  const Key m01 = c[b1];
  const Key m23 = c[2 + b3];
  const auto mask = std::size_t{0} - static_cast<std::size_t>(m23 < m01);
  return (b1 & ~mask) | ((2 + b3) & mask);
}
}  // namespace

EventQueue::EventQueue() : keys_(kPad + kArity, kSentinel), heap_limit_(detail::kMinBucketed) {}
EventQueue::~EventQueue() { clear(); }

std::uint32_t EventQueue::allocate_slot() {
  if (!free_slots_.empty()) {
    const std::uint32_t s = free_slots_.back();
    free_slots_.pop_back();
    return s;
  }
  if ((slots_used_ & (kChunkSize - 1)) == 0)
    chunks_.push_back(std::make_unique<Slot[]>(kChunkSize));
  slot_key_.push_back(0);
  slot_seq_.push_back(0);
  labels_.push_back(nullptr);
  return slots_used_++;
}

void EventQueue::shift_lane() {
  // A lane that never drains is shifted down once its dead front dominates.
  lane_.erase(lane_.begin(), lane_.begin() + static_cast<std::ptrdiff_t>(lane_head_));
  lane_head_ = 0;
}

EventId EventQueue::push(double time, int priority, Callback callback, const char* label) {
  const std::uint32_t s = open_slot(time, priority, label);
  slot_ref(s).callback = std::move(callback);
  return close_slot(time, s);
}

bool EventQueue::cancel(EventId id) noexcept {
  if (!id.valid() || id.slot >= slots_used_ || slot_seq_[id.slot] != id.seq) return false;
  // The slot stays allocated until its entry is dropped (drop_entry), so it
  // cannot be reused while a stale entry still names it.
  slot_seq_[id.slot] = 0;
  slot_ref(id.slot).callback.reset();
  labels_[id.slot] = nullptr;
  --live_;
  // Stale entries cost memory and pop time; purge them once they dominate.
  if (heap_entries() > 4096 && heap_entries() > 2 * live_ + 1) compact();
  return true;
}

void EventQueue::sift_up(std::size_t hole, std::size_t top, Key k, std::uint32_t s) noexcept {
  while (hole > top) {
    const std::size_t parent = (hole - 1) / kArity;
    if (!(k < key(parent))) break;
    key(hole) = key(parent);
    slots_[hole] = slots_[parent];
    hole = parent;
  }
  key(hole) = k;
  slots_[hole] = s;
}

void EventQueue::sift_down(std::size_t hole, Key k, std::uint32_t s) noexcept {
  // Locals, so that the stores below are not assumed to alias the members.
  Key* const keys = keys_.data() + kPad;
  std::uint32_t* const slots = slots_.data();
  const std::size_t n = size_;
  const std::size_t top = hole;
  for (std::size_t first = hole * kArity + 1; first < n; first = hole * kArity + 1) {
    // The grandchildren's four lines do not depend on this level's choice:
    // fetching them now takes the next level's load off the critical path.
    const Key* grand = keys + first * kArity + 1;
    if (first * kArity + 1 < n) {
      for (std::size_t line = 0; line < kArity; ++line) __builtin_prefetch(grand + line * kArity);
    }
    const std::size_t best = first + smallest_of_four(keys + first);
    keys[hole] = keys[best];
    slots[hole] = slots[best];
    hole = best;
  }
  sift_up(hole, top, k, s);
}

void EventQueue::heap_insert(Key k, std::uint32_t s) {
  if (vacant_root_) {
    vacant_root_ = false;
    sift_down(0, k, s);
  } else if (bucket_count_ == 0 && size_ >= heap_limit_) {
    spill_heap();
    overflow_.push_back(s);
    ++far_entries_;
  } else {
    append(k, s);
  }
}

void EventQueue::insert(double time, std::uint32_t s) {
  // The tier is a monotone function of the time alone (see event_queue.h).
  if (bucket_count_ != 0) {
    const double q = (time - base_) * inv_width_;
    if (q < static_cast<double>(cur_)) {
      heap_insert(slot_key_[s], s);
    } else if (q < static_cast<double>(bucket_count_)) {
      buckets_[static_cast<std::size_t>(q)].push_back(s);
      ++far_entries_;
    } else {
      overflow_.push_back(s);
      ++far_entries_;
    }
  } else if (time <= near_max_) {
    heap_insert(slot_key_[s], s);
  } else {
    overflow_.push_back(s);
    ++far_entries_;
  }
}

void EventQueue::append(Key k, std::uint32_t s) {
  keys_.push_back(kSentinel);  // keeps kArity sentinels past the new last key
  slots_.push_back(0);
  ++size_;
  sift_up(size_ - 1, 0, k, s);
}

void EventQueue::remove_last() noexcept {
  --size_;
  key(size_) = kSentinel;
  keys_.pop_back();
  slots_.pop_back();
}

void EventQueue::settle() noexcept {
  if (!vacant_root_) return;
  vacant_root_ = false;
  const Key last = key(size_ - 1);
  const std::uint32_t s = slots_[size_ - 1];
  remove_last();
  if (size_ > 0) sift_down(0, last, s);
}

void EventQueue::drop_stale_front() {
  settle();
  for (;;) {
    while (size_ > 0 && is_stale_slot(slots_[0])) {
      drop_entry(slots_[0]);
      vacant_root_ = true;
      settle();
    }
    if (size_ > 0 || !refill()) break;
  }
  drop_stale_lane_front();
}

void EventQueue::drop_stale_lane_front() noexcept {
  while (lane_head_ < lane_.size() && is_stale_slot(lane_[lane_head_].slot))
    drop_entry(lane_[lane_head_++].slot);
  if (lane_head_ == lane_.size()) {
    lane_.clear();
    lane_head_ = 0;
  }
}

double EventQueue::next_time() {
  drop_stale_front();
  const bool lane = lane_head_ < lane_.size();
  SITESIM_ENGINE_ASSERT(size_ > 0 || lane, "next_time() on an empty queue");
  if (lane && (size_ == 0 || lane_[lane_head_].key < key(0)))
    return key_time(lane_[lane_head_].key);
  return key_time(key(0));
}

void EventQueue::spill_lane() {
  for (std::size_t i = lane_head_; i < lane_.size(); ++i) overflow_.push_back(lane_[i].slot);
  far_entries_ += lane_.size() - lane_head_;
  lane_.clear();
  lane_head_ = 0;
}

void EventQueue::purge_lane() noexcept {
  std::size_t kept = 0;
  for (std::size_t i = lane_head_; i < lane_.size(); ++i) {
    if (is_stale_slot(lane_[i].slot)) {
      drop_entry(lane_[i].slot);
    } else {
      lane_[kept++] = lane_[i];
    }
  }
  lane_.resize(kept);
  lane_head_ = 0;
}

void EventQueue::clear_lane() noexcept {
  for (std::size_t i = lane_head_; i < lane_.size(); ++i) {
    const std::uint32_t s = lane_[i].slot;
    slot_seq_[s] = 0;
    slot_ref(s).callback.reset();
    labels_[s] = nullptr;
    drop_entry(s);
  }
  lane_.clear();
  lane_head_ = 0;
}

const char* EventQueue::label(std::uint32_t slot) const noexcept {
  const char* l = labels_[slot];
  return l != nullptr ? l : "";
}

void EventQueue::purge_heap() noexcept {
  settle();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < size_; ++i) {
    if (is_stale_slot(slots_[i])) {
      drop_entry(slots_[i]);
      continue;
    }
    key(kept) = key(i);
    slots_[kept] = slots_[i];
    ++kept;
  }
  while (size_ > kept) remove_last();
  // Floyd's bottom-up heap construction, O(n).
  if (size_ < 2) return;
  for (std::size_t i = (size_ - 2) / kArity + 1; i-- > 0;) sift_down(i, key(i), slots_[i]);
}

void EventQueue::compact() noexcept {
  purge_heap();
  purge_lane();
  purge_tiers();
}

void EventQueue::clear_heap() noexcept {
  // The vacant root's event is running; its slot is released by the caller.
  for (std::size_t i = vacant_root_ ? 1 : 0; i < size_; ++i) {
    const std::uint32_t s = slots_[i];
    slot_seq_[s] = 0;
    slot_ref(s).callback.reset();
    labels_[s] = nullptr;
    drop_entry(s);
  }
  keys_.assign(kPad + kArity, kSentinel);
  slots_.clear();
  size_ = 0;
  vacant_root_ = false;
}

void EventQueue::clear() noexcept {
  clear_heap();
  clear_lane();
  clear_tiers();
  live_ = 0;
}

}  // namespace sitesim::engine
