#pragma once
// A move-only `void()` callable with a small inline buffer, so that scheduling
// a lambda that captures a few pointers or numbers allocates nothing (the hot
// path of the event loop; std::function's buffer is 16 bytes in libstdc++ and
// it requires copyable targets).

#include <cstddef>
#include <cstring>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>

namespace sitesim::engine {

/// Move-only type-erased `void()` callable. Targets up to `kInlineBytes` bytes
/// (and alignment <= alignof(std::max_align_t)) that are nothrow-movable live
/// inline; larger ones are heap-allocated once, at construction.
class Callback {
 public:
  /// Bytes of inline storage; 48 holds six pointers or doubles.
  static constexpr std::size_t kInlineBytes = 48;

  /// An empty callback; invoking it is a programmer error.
  Callback() noexcept = default;

  /// Wraps any callable `f` with signature `void()`.
  template <
      class F, class D = std::decay_t<F>,
      class = std::enable_if_t<!std::is_same_v<D, Callback> && std::is_invocable_r_v<void, D&>>>
  Callback(F&& f) {  // NOLINT(google-explicit-constructor): lambdas convert implicitly
    construct<D>(std::forward<F>(f));
  }

  /// Replaces the target with `f`, built in place. Scheduling through this
  /// (EventQueue::emplace) skips the move of a temporary Callback, whose
  /// 48-byte copy reads back a buffer written moments ago by narrower stores
  /// (a store-forwarding stall that showed as the M/M/1 bench's top cost).
  template <
      class F, class D = std::decay_t<F>,
      class = std::enable_if_t<!std::is_same_v<D, Callback> && std::is_invocable_r_v<void, D&>>>
  void emplace(F&& f) {
    reset();
    construct<D>(std::forward<F>(f));
  }

  Callback(Callback&& other) noexcept { take(other); }
  Callback& operator=(Callback&& other) noexcept {
    if (this != &other) {
      reset();
      take(other);
    }
    return *this;
  }
  Callback(const Callback&) = delete;
  Callback& operator=(const Callback&) = delete;
  ~Callback() { reset(); }

  /// Invokes the target; precondition: not empty.
  void operator()() { ops_->invoke(buffer_); }

  /// True when a target of type D is stored inline and built without throwing.
  template <class D>
  static constexpr bool stores_inline_nothrow() {
    return fits_inline<D>() && std::is_nothrow_constructible_v<D, D&&>;
  }

  /// True when a target is held.
  explicit operator bool() const noexcept { return ops_ != nullptr; }

  /// Destroys the target (if any); the callback becomes empty.
  void reset() noexcept {
    if (ops_ != nullptr) {
      if (ops_->destroy != nullptr) ops_->destroy(buffer_);
      ops_ = nullptr;
    }
  }

 private:
  struct Ops {
    void (*invoke)(void*);
    void (*relocate)(void* from, void* to) noexcept;  // null: memcpy is enough
    void (*destroy)(void*) noexcept;                  // null: nothing to do
  };

  template <class D, class F>
  void construct(F&& f) {
    if constexpr (fits_inline<D>()) {
      ::new (static_cast<void*>(buffer_)) D(std::forward<F>(f));
      ops_ = &inline_ops<D>;
    } else {
      ::new (static_cast<void*>(buffer_)) D*(new D(std::forward<F>(f)));
      ops_ = &heap_ops<D>;
    }
  }

  template <class D>
  static constexpr bool fits_inline() {
    return sizeof(D) <= kInlineBytes && alignof(D) <= alignof(std::max_align_t) &&
           std::is_nothrow_move_constructible_v<D>;
  }
  template <class D>
  static constexpr bool trivial() {
    return std::is_trivially_copyable_v<D> && std::is_trivially_destructible_v<D>;
  }

  template <class D>
  static constexpr Ops inline_ops{
      [](void* p) { (*std::launder(static_cast<D*>(p)))(); },
      trivial<D>() ? nullptr
                   : +[](void* from, void* to) noexcept {
                       D* src = std::launder(static_cast<D*>(from));
                       ::new (to) D(std::move(*src));
                       src->~D();
                     },
      trivial<D>() ? nullptr : +[](void* p) noexcept { std::launder(static_cast<D*>(p))->~D(); }};

  template <class D>
  static constexpr Ops heap_ops{
      [](void* p) { (**std::launder(static_cast<D**>(p)))(); }, nullptr,
      [](void* p) noexcept { delete *std::launder(static_cast<D**>(p)); }};

  void take(Callback& other) noexcept {
    ops_ = other.ops_;
    if (ops_ == nullptr) return;
    if (ops_->relocate != nullptr) {
      ops_->relocate(other.buffer_, buffer_);
    } else {
      std::memcpy(buffer_, other.buffer_, kInlineBytes);
    }
    other.ops_ = nullptr;
  }

  alignas(std::max_align_t) unsigned char buffer_[kInlineBytes];
  const Ops* ops_ = nullptr;
};

}  // namespace sitesim::engine
