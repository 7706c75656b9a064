// keep_freed_memory: large blocks come from the heap and stay there, instead
// of being mapped and unmapped (page-faulted back) on every plan.
#include "sitesim/activities/allocator.h"

#include <gtest/gtest.h>

#include <cstdlib>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace sitesim::activities {
namespace {

#if defined(__GLIBC__)
TEST(Allocator, LargeBlocksAreNotMappedAfterKeepFreedMemory) {
  keep_freed_memory();
  const std::size_t mapped_before = mallinfo2().hblkhd;
  // 40 MiB: above glibc's mmap threshold whatever the process did before (the
  // default 128 KiB grows with freed mapped blocks, but never past 32 MiB),
  // below the 64 MiB that keep_freed_memory sets.
  void* block = std::malloc(40u << 20);
  ASSERT_NE(block, nullptr);
  static_cast<volatile char*>(block)[0] = 1;
  EXPECT_EQ(mallinfo2().hblkhd, mapped_before);  // served from the heap, not mmap
  std::free(block);
  // Freed memory stays in the heap (trim threshold 256 MiB): the arena keeps it.
  EXPECT_GE(mallinfo2().fordblks, std::size_t{40u << 20});
}
#endif

}  // namespace
}  // namespace sitesim::activities
