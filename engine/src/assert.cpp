#include "sitesim/engine/assert.h"

#include <cstdio>
#include <cstdlib>

namespace sitesim::engine::detail {

void assertion_failed(const char* expr, const char* message, const char* file, int line) noexcept {
  std::fprintf(stderr, "%s:%d: assertion failed: %s (%s)\n", file, line, expr, message);
  std::abort();
}

}  // namespace sitesim::engine::detail
