#pragma once
// The future-event list: a 4-ary min-heap of (time, priority, sequence) keys
// with lazy cancellation. Ordering follows SimPy's
// heappush(queue, (now + delay, priority, next(eid), event)): ties in time are
// broken by priority, then by insertion order, never by addresses.

#include <cstdint>
#include <memory>
#include <vector>

#include "sitesim/engine/callback.h"

namespace sitesim::engine {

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
/// (it may schedule more events).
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
  bool pop_until(double limit, PoppedEvent& out);

  /// Time of the front live event; precondition: !empty().
  double next_time();

  /// The stored callback of a popped event.
  Callback& callback(std::uint32_t slot) noexcept { return slot_ref(slot).callback; }
  /// The label of a popped event ("" when none was given).
  const char* label(std::uint32_t slot) const noexcept;
  /// Frees a popped event's storage (destroys its callback).
  void release(std::uint32_t slot) noexcept;

  /// Destroys every pending callback; the queue becomes empty.
  void clear() noexcept;

 private:
  // Heap entry with the ordering packed into two integers, so that the
  // comparison is branch-free (random event times make a branchy
  // three-level comparison mispredict on almost every sift step):
  // time_key is the double's bits mapped to an order-preserving unsigned
  // integer; order_key is (priority + 2^15) << 48 | seq.
  struct Entry {
    std::uint64_t time_key;
    std::uint64_t order_key;
    std::uint32_t slot;
  };
  struct Slot {
    Callback callback;
    const char* label = nullptr;
    std::uint64_t seq = 0;  // 0 while free or cancelled
  };
  static constexpr std::uint32_t kChunkBits = 10;
  static constexpr std::uint32_t kChunkSize = 1u << kChunkBits;

  static bool before(const Entry& a, const Entry& b) noexcept {
    return (a.time_key < b.time_key) | ((a.time_key == b.time_key) & (a.order_key < b.order_key));
  }
  static constexpr std::uint64_t kSeqMask = (std::uint64_t{1} << 48) - 1;
  static std::uint64_t seq_of(const Entry& e) noexcept { return e.order_key & kSeqMask; }
  Slot& slot_ref(std::uint32_t i) noexcept { return chunks_[i >> kChunkBits][i & (kChunkSize - 1)]; }
  const Slot& slot_ref(std::uint32_t i) const noexcept {
    return chunks_[i >> kChunkBits][i & (kChunkSize - 1)];
  }
  bool is_stale(const Entry& e) const noexcept { return slot_ref(e.slot).seq != seq_of(e); }
  std::uint32_t allocate_slot();
  void sift_up(std::size_t hole, Entry e) noexcept;
  void sift_down(std::size_t hole, Entry e) noexcept;
  void pop_front() noexcept;
  void drop_stale_front() noexcept;
  void compact();

  std::vector<Entry> heap_;
  std::vector<std::unique_ptr<Slot[]>> chunks_;
  std::vector<std::uint32_t> free_slots_;
  std::uint32_t slots_used_ = 0;
  std::uint64_t next_seq_ = 1;
  std::size_t live_ = 0;
};

}  // namespace sitesim::engine
