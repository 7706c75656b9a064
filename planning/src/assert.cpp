#include "sitesim/planning/assert.h"

#include <cstdio>
#include <cstdlib>

namespace sitesim::planning::detail {

void precondition_failed(const char* expr, const char* message, const char* file,
                         int line) noexcept {
  std::fprintf(stderr, "%s:%d: planning precondition failed: %s (%s)\n", file, line, expr, message);
  std::abort();
}

}  // namespace sitesim::planning::detail
