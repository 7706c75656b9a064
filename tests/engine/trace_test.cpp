// Event trace: content, CSV form and determinism (same seed -> same bytes).

#include <gtest/gtest.h>

#include <string>

#include "sitesim/engine/random.h"
#include "sitesim/engine/resource.h"
#include "sitesim/engine/trace.h"

namespace sitesim::engine {
namespace {

Process job(Simulation& sim, Resource& r, RandomStream& rng) {
  co_await r.request();
  co_await sim.timeout(rng.exponential(1.0));
  r.release();
}

Process source(Simulation& sim, Resource& r, RandomStream& rng) {
  for (int i = 0; i < 200; ++i) {
    co_await sim.timeout(rng.exponential(1.25));
    sim.start(job(sim, r, rng), i % 2 == 0 ? "job-even" : "job-odd");
  }
}

std::string traced_run(std::uint64_t seed) {
  Simulation sim;
  TraceRecorder trace;
  sim.set_trace(&trace);
  Resource r(sim, 1);
  RandomStream rng = make_stream(seed, 0, "trace");
  sim.start(source(sim, r, rng), "source");
  sim.schedule(
      50.0, [] {}, 3, "checkpoint");
  sim.run();
  return trace.csv();
}

TEST(Trace, SameSeedGivesIdenticalTraceBytes) {
  const std::string a = traced_run(1);
  EXPECT_EQ(a, traced_run(1));
  EXPECT_NE(a, traced_run(2));
  EXPECT_GT(a.size(), 1000u);
}

TEST(Trace, RecordsEveryExecutedEventWithItsLabel) {
  Simulation sim;
  TraceRecorder trace;
  sim.set_trace(&trace);
  sim.schedule(
      0.5, [] {}, 2, "a");
  const EventId gone = sim.schedule(
      0.75, [] {}, 0, "cancelled");
  sim.schedule(1.0, [] {});
  sim.cancel(gone);
  sim.run();
  EXPECT_EQ(trace.csv(), "time,priority,seq,label\n0.5,2,1,a\n1,0,3,\n");
  EXPECT_EQ(trace.records().size(), sim.executed());
}

TEST(Trace, ProcessEventsCarryTheProcessName) {
  const std::string csv = traced_run(3);
  EXPECT_NE(csv.find(",source\n"), std::string::npos);
  EXPECT_NE(csv.find(",job-odd\n"), std::string::npos);
  EXPECT_NE(csv.find(",3,"), std::string::npos);  // the checkpoint's priority
}

}  // namespace
}  // namespace sitesim::engine
