#pragma once
// Programmer-error checks for the engine (programmer errors
// abort with file:line; expected outcomes are status values; bad input is the
// loader's business and never reaches the engine unchecked).

namespace sitesim::engine::detail {
/// Prints "file:line: assertion failed: expr (message)" to stderr and aborts.
[[noreturn]] void assertion_failed(const char* expr, const char* message, const char* file,
                                   int line) noexcept;
}  // namespace sitesim::engine::detail

/// Aborts with file:line when `cond` is false; active in every build type,
/// because a violated precondition would otherwise corrupt the event order.
#define SITESIM_ENGINE_ASSERT(cond, message) \
  ((cond) ? static_cast<void>(0)             \
          : ::sitesim::engine::detail::assertion_failed(#cond, message, __FILE__, __LINE__))
