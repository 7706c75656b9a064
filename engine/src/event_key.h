#pragma once
// The packed event key shared by the heap and the tiers of the event queue
// (event_queue.h explains the layout): time_key << 64 | priority << 48 | seq.

#include <bit>
#include <cstddef>
#include <cstdint>

#include "sitesim/engine/event_queue.h"

namespace sitesim::engine::detail {

__extension__ typedef unsigned __int128 Key;  // same type as EventQueue::Key
inline constexpr Key kSentinel = ~Key{0};

/// Events below which the queue is a plain heap (4 KiB of keys); beyond it
/// the calendar tiers take the far future (measured: at 10^3 events the
/// tiers are ~25% faster than the heap alone, docs/perf/engine.md).
inline constexpr std::size_t kMinBucketed = 256;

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
  return static_cast<int>(static_cast<std::uint64_t>(k) >> 48) + EventQueue::kMinPriority;
}

}  // namespace sitesim::engine::detail
