#pragma once
// A std::allocator replacement that aligns every allocation to a cache line,
// so that a 4-ary heap node's four 16-byte children share one 64-byte line
// (event_queue.cpp explains the layout).

#include <cstddef>
#include <new>

namespace sitesim::engine {

/// Bytes per cache line assumed by the event queue's layout (x86-64, AArch64).
inline constexpr std::size_t kCacheLineBytes = 64;

/// Allocator for `std::vector<T, CacheAlignedAllocator<T>>`: storage starts on a
/// kCacheLineBytes boundary. Stateless; all instances compare equal.
template <class T>
struct CacheAlignedAllocator {
  using value_type = T;  ///< element type

  CacheAlignedAllocator() noexcept = default;
  /// Rebinding copy (stateless).
  template <class U>
  CacheAlignedAllocator(const CacheAlignedAllocator<U>& /*other*/) noexcept {}  // NOLINT

  /// Storage for `n` objects, aligned to kCacheLineBytes; throws std::bad_alloc.
  T* allocate(std::size_t n) {
    return static_cast<T*>(::operator new (n * sizeof(T), std::align_val_t{kCacheLineBytes}));
  }
  /// Frees storage obtained from allocate(n).
  void deallocate(T* p, std::size_t n) noexcept {
    ::operator delete (p, n * sizeof(T), std::align_val_t{kCacheLineBytes});
  }
  /// Stateless allocators are interchangeable.
  template <class U>
  bool operator==(const CacheAlignedAllocator<U>& /*other*/) const noexcept {
    return true;
  }
};

}  // namespace sitesim::engine
