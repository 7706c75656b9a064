#pragma once
/// Process-wide allocator settings for long runs of the planner.

namespace sitesim::activities {

/// Planning a trip allocates and frees a few hundred kB (region pieces, the
/// R-tree, reachable sets). With glibc's defaults the freed top of the heap
/// is returned to the kernel after each trip and page-faulted back in by the
/// next one, which costs 10-40% of planning time on a VM (docs/performance.md).
/// This keeps freed memory in the process (trim threshold 256 MiB, mmap
/// threshold 64 MiB). Call once at start-up from a program (the CLI and the
/// benchmarks do); a no-op where the C library has no mallopt.
void keep_freed_memory();

}  // namespace sitesim::activities
