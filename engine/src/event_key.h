#pragma once
// The packed event key shared by the heap and the tiers of the event queue
// (event_queue.h explains the layout): time_key << 64 | priority << 48 | seq.

#include <bit>
#include <cstddef>
#include <cstdint>

#include "sitesim/engine/event_queue.h"

namespace sitesim::engine::detail {

inline constexpr Key kSentinel = ~Key{0};

/// Events below which the queue is a plain heap (4 KiB of keys); beyond it
/// the calendar tiers take the far future (measured: at 10^3 events the
/// tiers are ~25% faster than the heap alone, docs/perf/engine.md).
inline constexpr std::size_t kMinBucketed = 256;

// time_key, key_time and key_priority are in event_queue.h (its inline paths use them).

}  // namespace sitesim::engine::detail
