#pragma once
// Precondition checks at the planning module's public entry points. A
// violated precondition is a caller's bug (the loader validates every
// scenario value before it reaches planning), so it stops the program with
// the entry point and the broken condition instead of planning on garbage:
// a negative radius or a zero speed would otherwise give plans that look
// safe and are not.

namespace sitesim::planning::detail {
/// Prints "file:line: planning precondition failed: expr (message)" to stderr and aborts.
[[noreturn]] void precondition_failed(const char* expr, const char* message, const char* file,
                                      int line) noexcept;
}  // namespace sitesim::planning::detail

/// Checks `cond` in every build type (the checks are a few comparisons per call).
#define SITESIM_PLANNING_EXPECTS(cond, message) \
  ((cond) ? static_cast<void>(0)                \
          : ::sitesim::planning::detail::precondition_failed(#cond, message, __FILE__, __LINE__))
