// main() of the benchmarks that time what `sitesim run` does: the CLI's
// allocator settings (activities/allocator.h) first, so that the figures are
// those of the product.
#include "sitesim/activities/allocator.h"

#include <benchmark/benchmark.h>

int main(int argc, char** argv) {
  sitesim::activities::keep_freed_memory();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
