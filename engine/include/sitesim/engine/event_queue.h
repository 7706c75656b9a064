#pragma once
// The future-event list: a cache-aligned 4-ary min-heap of 16-byte
// (time, priority, sequence) keys with lazy cancellation; callbacks live in a
// slab indexed by slot and never move while queued. Ordering follows SimPy's
// heappush(queue, (now + delay, priority, next(eid), event)): ties in time are
// broken by priority, then by insertion order, never by addresses.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "sitesim/engine/assert.h"
#include "sitesim/engine/cache_aligned.h"
#include "sitesim/engine/callback.h"

namespace sitesim::engine {

namespace detail {

__extension__ typedef unsigned __int128 Key;  // EventQueue::Key

// Order-preserving map of a double onto uint64: flip all bits of negatives,
// set the sign bit of non-negatives (+0.0 and -0.0 are made equal first).
// +inf maps below all ones, so a sentinel never ties with a real key.
inline std::uint64_t time_key(double t) noexcept {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(t + 0.0);
  return (bits >> 63) != 0 ? ~bits : bits | (std::uint64_t{1} << 63);
}

inline double key_time(Key k) noexcept {
  const auto key = static_cast<std::uint64_t>(k >> 64);
  return std::bit_cast<double>((key >> 63) != 0 ? key & ~(std::uint64_t{1} << 63) : ~key);
}

inline int key_priority(Key k) noexcept {
  return static_cast<int>(static_cast<std::uint64_t>(k) >> 48) + -32768;
}

}  // namespace detail

/// Names one scheduled event. `seq` is unique per queue and > 0 for a real
/// event; a default-constructed id names nothing (cancelling it is a no-op).
struct EventId {
  std::uint64_t seq = 0;   ///< insertion sequence number, 1-based
  std::uint32_t slot = 0;  ///< internal storage slot of the callback
  /// True when the id was returned by a schedule call.
  bool valid() const noexcept { return seq != 0; }
};

/// The event at the front of the queue, as handed to the executor.
struct PoppedEvent {
  double time = 0.0;       ///< simulated time, seconds
  int priority = 0;        ///< lower runs first among equal times
  std::uint64_t seq = 0;   ///< insertion sequence
  std::uint32_t slot = 0;  ///< storage slot; release() it after invoking
};

/// Priority queue of timed callbacks. Invariants: the heap holds every live
/// event plus possibly stale (cancelled) entries, which are skipped when they
/// reach the front and purged in bulk when they outnumber the live ones.
/// Callback storage is chunked so a callback's address is stable while it runs
/// (it may schedule more events). A pop leaves the root vacant; the next push
/// fills it with one sift-down (the DES "hold": pop, then schedule a
/// successor), any other operation first refills it from the last key.
class EventQueue {
 public:
  EventQueue();
  ~EventQueue();
  EventQueue(const EventQueue&) = delete;
  EventQueue& operator=(const EventQueue&) = delete;

  /// Lowest and highest accepted priority (16 bits are packed into the key).
  static constexpr int kMinPriority = -32768;
  static constexpr int kMaxPriority = 32767;

  /// Inserts an event; `time` must not be NaN; priority in [kMinPriority,
  /// kMaxPriority]; at most 2^48 - 1 insertions per queue. `label` (may be null) must stay
  /// valid until the event runs or is cancelled; it is only read for tracing.
  EventId push(double time, int priority, Callback callback, const char* label);
  /// push() with the callable built in its slot (no Callback temporary): the
  /// hot path of process wake-ups. F must be stored inline and built without
  /// throwing, so a slot is never left half-made.
  template <class F>
  EventId emplace(double time, int priority, F&& f, const char* label) {
    static_assert(Callback::stores_inline_nothrow<std::decay_t<F>>(),
                  "emplace() needs a small nothrow callable");
    const std::uint32_t s = open_slot(time, priority, label);
    slot_ref(s).callback.emplace(std::forward<F>(f));
    return close_slot(time, s);
  }

  /// Cancels a pending event. Returns false when it already ran, was cancelled,
  /// or `id` is invalid. O(1); the heap entry is dropped lazily.
  bool cancel(EventId id) noexcept;

  /// Number of live (not cancelled, not yet popped) events.
  std::size_t size() const noexcept { return live_; }
  /// True when no live event is pending.
  bool empty() const noexcept { return live_ == 0; }

  /// Removes the front live event if its time is <= `limit`; fills `out` and
  /// returns true. The caller must invoke callback(out.slot) and then
  /// release(out.slot), also when the callback throws.
  bool pop_until(double limit, PoppedEvent& out) {
    // Inline: it runs once per event. Stale fronts, a vacant root and an
    // empty heap are the out-of-line cases.
    if (vacant_root_ || size_ == 0 || is_stale_slot(slots_[0]) ||
        (lane_head_ < lane_.size() && is_stale_slot(lane_[lane_head_].slot))) [[unlikely]] {
      drop_stale_front();
    }
    const bool from_lane =
        lane_head_ < lane_.size() && (size_ == 0 || lane_[lane_head_].key < key(0));
    if (!from_lane && size_ == 0) return false;
    const Key k = from_lane ? lane_[lane_head_].key : key(0);
    if (static_cast<std::uint64_t>(k >> 64) > detail::time_key(limit)) return false;
    std::uint32_t s = 0;
    if (from_lane) {
      s = lane_[lane_head_++].slot;
      if (lane_head_ == lane_.size()) {
        lane_.clear();
        lane_head_ = 0;
      } else if (lane_head_ >= 1024 && 2 * lane_head_ >= lane_.size()) [[unlikely]] {
        shift_lane();
      }
    } else {
      s = slots_[0];
      vacant_root_ = true;
    }
    out = PoppedEvent{detail::key_time(k), detail::key_priority(k), seq_of(k), s};
    slot_seq_[s] = 0;  // no longer cancellable: it is running
    --live_;
    return true;
  }

  /// Time of the front live event; precondition: !empty().
  double next_time();

  /// The stored callback of a popped event.
  Callback& callback(std::uint32_t slot) noexcept { return slot_ref(slot).callback; }
  /// Number of heap entries, live or stale (for tests of the purge policy).
  std::size_t heap_entries() const noexcept {
    return size_ - (vacant_root_ ? 1 : 0) + far_entries_ + (lane_.size() - lane_head_);
  }
  /// The label of a popped event ("" when none was given).
  const char* label(std::uint32_t slot) const noexcept;
  /// Frees a popped event's storage (destroys its callback).
  void release(std::uint32_t slot) noexcept {
    slot_ref(slot).callback.reset();
    labels_[slot] = nullptr;
    free_slots_.push_back(slot);
  }

  /// Destroys every pending callback; the queue becomes empty.
  void clear() noexcept;

 private:
  // The heap holds only 16-byte keys, so a sift moves keys and never
  // callbacks: time_key (the double's bits mapped to an order-preserving
  // unsigned integer) in the high 64 bits, (priority + 2^15) << 48 | seq in the
  // low 64. One unsigned 128-bit comparison is then the whole (time, priority,
  // sequence) order, without branches. The slot of key i is slots_[i].
  __extension__ typedef unsigned __int128 Key;
  // Callback storage: one cache line per slot, in chunks so that addresses are
  // stable while a callback runs and schedules more events.
  struct alignas(kCacheLineBytes) Slot {
    Callback callback;
  };
  static constexpr std::uint32_t kChunkBits = 10;
  static constexpr std::uint32_t kChunkSize = 1u << kChunkBits;
  static constexpr std::uint64_t kSeqMask = (std::uint64_t{1} << 48) - 1;

  static std::uint64_t seq_of(Key k) noexcept { return static_cast<std::uint64_t>(k) & kSeqMask; }
  Slot& slot_ref(std::uint32_t i) noexcept {
    return chunks_[i >> kChunkBits][i & (kChunkSize - 1)];
  }
  Key& key(std::size_t i) noexcept { return keys_[i + kPad]; }
  // A slot keeps its one queue entry until that entry is popped or dropped
  // (a cancelled slot is freed only then), so "stale" is a property of the
  // slot: its event was cancelled.
  bool is_stale_slot(std::uint32_t s) const noexcept { return slot_seq_[s] == 0; }
  std::uint32_t allocate_slot();
  // push() in two halves around storing the callback: the slot with its key,
  // sequence and label; then its entry in the heap or a tier.
  std::uint32_t open_slot(double time, int priority, const char* label) {
    check_push(time, priority);
    std::uint32_t s = 0;
    if (!free_slots_.empty()) [[likely]] {
      s = free_slots_.back();
      free_slots_.pop_back();
    } else {
      s = allocate_slot();
    }
    const std::uint64_t seq = next_seq_++;
    labels_[s] = label;
    slot_seq_[s] = seq;
    const auto biased = static_cast<std::uint64_t>(priority - kMinPriority);
    slot_key_[s] = (Key{detail::time_key(time)} << 64) | Key{(biased << 48) | seq};
    return s;
  }
  EventId close_slot(double time, std::uint32_t s) {
    const Key k = slot_key_[s];
    // The lane's rule (see lane_): only while no tier is active.
    if (bucket_count_ == 0 && time + 0.0 <= near_max_ && lane_admits(k)) [[likely]] {
      lane_.push_back(LaneEntry{k, s});
    } else {
      insert(time + 0.0, s);
    }
    ++live_;
    return EventId{slot_seq_[s], s};
  }
  void check_push(double time, int priority) const noexcept {
    SITESIM_ENGINE_ASSERT(time == time, "event time must not be NaN");
    SITESIM_ENGINE_ASSERT(priority >= kMinPriority && priority <= kMaxPriority,
                          "priority out of range");
    SITESIM_ENGINE_ASSERT(next_seq_ <= kSeqMask, "event sequence exhausted");
  }
  void shift_lane();
  void drop_entry(std::uint32_t s) noexcept { free_slots_.push_back(s); }
  void sift_up(std::size_t hole, std::size_t top, Key k, std::uint32_t s) noexcept;
  void sift_down(std::size_t hole, Key k, std::uint32_t s) noexcept;
  void append(Key k, std::uint32_t s);
  void remove_last() noexcept;
  void settle() noexcept;
  void drop_stale_front();
  // The lane (see lane_ below).
  bool lane_admits(Key k) const noexcept {
    return lane_head_ == lane_.size() || lane_.back().key < k;
  }
  void drop_stale_lane_front() noexcept;
  void spill_lane();
  void purge_lane() noexcept;
  void clear_lane() noexcept;
  void compact() noexcept;
  void purge_heap() noexcept;
  void clear_heap() noexcept;
  // Tiers (event_queue_tiers.cpp).
  void heap_insert(Key k, std::uint32_t s);
  void insert(double time, std::uint32_t s);
  bool refill();
  void load_heap(const std::vector<std::uint32_t>& items);
  void spill_heap();
  void rebuild_from_overflow();
  void purge_tiers() noexcept;
  void clear_tiers() noexcept;

  // keys_[kPad + i] is heap key i; kPad = 3 puts the children 4i+1..4i+4 of
  // node i on one cache line. The kArity keys past the last one are
  // sentinels (all ones), so every node has four readable children.
  static constexpr std::size_t kArity = 4;
  static constexpr std::size_t kPad = kArity - 1;
  std::vector<Key, CacheAlignedAllocator<Key>> keys_;
  std::vector<std::uint32_t> slots_;  // slot of heap key i
  // The lane: a FIFO beside the heap for keys pushed in increasing order
  // (a push whose key exceeds the lane's last one goes to its back), which
  // is how most wake-ups arrive: a grant, a process start or a join at now()
  // comes after every earlier one of that instant. The front live event is
  // the smaller of the lane's front and the heap's root, so the order is
  // exactly the heap's; such a push and its pop cost O(1) instead of two
  // sifts. The lane is used only while the calendar tiers are idle (it is
  // part of the near tier, and spilled with the heap), so every tier event
  // is later than every lane event.
  struct LaneEntry {
    Key key;
    std::uint32_t slot;
  };
  std::vector<LaneEntry> lane_;
  std::size_t lane_head_ = 0;  // lane_[lane_head_..) are queued
  std::size_t size_ = 0;       // heap keys, including a vacant root
  bool vacant_root_ = false;   // the front was popped; key(0) is garbage
  // The far future, in the manner of a calendar/ladder queue (Brown 1988;
  // Tang et al. 2005) but exact: every time t maps to the bucket
  // floor((t - base_) * inv_width_), a monotone function, so the tiers are
  // ordered by time: heap < buckets_[cur_..bucket_count_) < overflow_, and
  // events of equal time share a tier, where the key decides. The heap
  // holds about one bucket, so its sifts stay in L1 at any queue size.
  // Buckets hold slots (4 bytes); the key is in slot_key_. With no active
  // buckets (small queues) the heap holds every event until it outgrows
  // heap_limit_ and is spilled into the overflow for bucketing.
  std::vector<std::vector<std::uint32_t>> buckets_;
  std::vector<std::uint32_t> overflow_;
  std::vector<std::uint32_t> scratch_;
  std::size_t bucket_count_ = 0;
  std::size_t cur_ = 0;
  double base_ = 0.0;
  double inv_width_ = 0.0;
  double near_max_ = std::numeric_limits<double>::infinity();
  std::size_t heap_limit_ = 0;   // set by the constructor
  std::size_t far_entries_ = 0;  // slots in buckets_ and overflow_, live or stale
  std::vector<std::unique_ptr<Slot[]>> chunks_;
  std::vector<Key> slot_key_;              // key of the event in a slot
  std::vector<std::uint64_t> slot_seq_;    // seq of the live event in a slot, 0 if none
  std::vector<const char*> labels_;        // label of the event in a slot
  std::vector<std::uint32_t> free_slots_;  // LIFO: a released slot is reused at once
  std::uint32_t slots_used_ = 0;
  std::uint64_t next_seq_ = 1;
  std::size_t live_ = 0;
};

}  // namespace sitesim::engine
