// The calendar tiers behind the event heap (event_queue.h): buckets of equal
// width over the near future and an unsorted overflow beyond. Each event is
// moved O(1) times on average: into a bucket or the overflow at push, into
// the heap when its bucket comes due, and through overflow redistributions,
// each of which spreads the overflow over (its size / kPerBucket) buckets, so
// that its cost is amortised over the pops that empty those buckets.

#include <algorithm>
#include <cmath>
#include <limits>

#include "event_key.h"
#include "sitesim/engine/event_queue.h"

namespace sitesim::engine {

namespace {
// Mean events per bucket at a rebuild: in a hold model a due bucket is a
// heap of a few dozen keys, all in L1.
constexpr std::size_t kPerBucket = 4;
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

void EventQueue::spill_heap() {
  // The heap (no vacant root here) outgrew heap_limit_: everything moves to
  // the overflow, and the next pop distributes it over buckets.
  for (std::size_t i = 0; i < size_; ++i) overflow_.push_back(slots_[i]);
  far_entries_ += size_;
  spill_lane();
  keys_.assign(kPad + kArity, detail::kSentinel);
  slots_.clear();
  size_ = 0;
  near_max_ = -kInf;
}

bool EventQueue::refill() {
  // Precondition: the heap is empty and settled. Loads the next due bucket,
  // else redistributes the overflow; false when no event is left anywhere.
  while (cur_ < bucket_count_) {
    std::vector<std::uint32_t>& bucket = buckets_[cur_++];
    if (bucket.empty()) continue;
    far_entries_ -= bucket.size();
    load_heap(bucket);
    bucket.clear();  // keeps its capacity for the next round
    return true;
  }
  if (overflow_.empty()) return false;
  rebuild_from_overflow();
  return true;
}

void EventQueue::load_heap(const std::vector<std::uint32_t>& items) {
  // Precondition: size_ == 0. Takes the live slots, then heapifies (Floyd).
  keys_.resize(kPad);
  slots_.clear();
  for (const std::uint32_t s : items) {
    if (is_stale_slot(s)) {
      drop_entry(s);
      continue;
    }
    keys_.push_back(slot_key_[s]);
    slots_.push_back(s);
  }
  size_ = slots_.size();
  keys_.resize(kPad + size_ + kArity, detail::kSentinel);
  if (size_ < 2) return;
  for (std::size_t i = (size_ - 2) / kArity + 1; i-- > 0;) sift_down(i, key(i), slots_[i]);
}

void EventQueue::rebuild_from_overflow() {
  // Precondition: heap and buckets empty: every entry is in overflow_.
  scratch_.swap(overflow_);
  far_entries_ = 0;
  double lo = kInf;
  double hi = -kInf;
  for (const std::uint32_t s : scratch_) {
    const double t = detail::key_time(slot_key_[s]);
    if (is_stale_slot(s) || !std::isfinite(t)) continue;
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  const std::size_t count = scratch_.size() / kPerBucket;
  // Slightly narrower than count buckets, so that `hi` lands in the last one.
  const double inv = static_cast<double>(count) / (hi - lo) * (1.0 - 1e-9);
  if (scratch_.size() < detail::kMinBucketed || !(hi > lo) || !std::isfinite(inv) || !(inv > 0.0)) {
    // Few events, or no spread in time: the heap takes all, as for a new queue.
    bucket_count_ = 0;
    near_max_ = kInf;
    heap_limit_ = std::max(detail::kMinBucketed, 2 * scratch_.size());
    load_heap(scratch_);
  } else {
    if (buckets_.size() < count) buckets_.resize(count);
    bucket_count_ = count;
    cur_ = 0;
    base_ = lo;
    inv_width_ = inv;
    for (const std::uint32_t s : scratch_) {
      if (is_stale_slot(s)) {
        drop_entry(s);
      } else {
        insert(detail::key_time(slot_key_[s]), s);
      }
    }
  }
  scratch_.clear();
}

void EventQueue::purge_tiers() noexcept {
  // Drops stale slots from the buckets still to come and the overflow.
  far_entries_ = 0;
  const auto stale = [this](std::uint32_t s) {
    if (!is_stale_slot(s)) return false;
    drop_entry(s);
    return true;
  };
  for (std::size_t b = cur_; b < bucket_count_; ++b) {
    std::erase_if(buckets_[b], stale);
    far_entries_ += buckets_[b].size();
  }
  std::erase_if(overflow_, stale);
  far_entries_ += overflow_.size();
}

void EventQueue::clear_tiers() noexcept {
  const auto destroy = [this](std::uint32_t s) {
    slot_seq_[s] = 0;
    slot_ref(s).callback.reset();
    labels_[s] = nullptr;
    drop_entry(s);
  };
  for (std::size_t b = cur_; b < bucket_count_; ++b) {
    std::for_each(buckets_[b].begin(), buckets_[b].end(), destroy);
    buckets_[b].clear();
  }
  std::for_each(overflow_.begin(), overflow_.end(), destroy);
  overflow_.clear();
  bucket_count_ = 0;
  cur_ = 0;
  near_max_ = kInf;
  heap_limit_ = detail::kMinBucketed;
  far_entries_ = 0;
}

}  // namespace sitesim::engine
