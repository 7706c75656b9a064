// The raw EventQueue against a reference future-event list: a std::map keyed
// by (time, priority, insertion sequence), on seeded random workloads that
// interleave pushes, pops (with pushes and cancellations "inside" the popped
// event, i.e. while the heap root is vacant), cancellations of live, running,
// finished and already-cancelled events, limits, and bulk purges.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <random>
#include <tuple>
#include <vector>

#include "sitesim/engine/event_queue.h"

namespace sitesim::engine {
namespace {

using RefKey = std::tuple<double, int, std::uint64_t>;

struct Issued {
  EventId id;
  RefKey key;
};

class Driver {
 public:
  explicit Driver(std::uint64_t seed, bool in_order = false) : gen_(seed), in_order_(in_order) {}

  void push_one() {
    const double t = draw_time();
    const int prio = std::uniform_int_distribution<int>(-2, 2)(gen_);
    const int tag = static_cast<int>(issued_.size());
    const EventId id = queue_.push(
        t, prio, [this, tag] { ran_ = tag; }, nullptr);
    ASSERT_TRUE(id.valid());
    const RefKey key{t + 0.0, prio, id.seq};
    issued_.push_back({id, key});
    ref_.emplace(key, tag);
  }

  void cancel_one() {
    if (issued_.empty()) return;
    const Issued& e = issued_[pick(issued_.size())];
    const bool expected = ref_.erase(e.key) == 1;
    ASSERT_EQ(queue_.cancel(e.id), expected);
    ASSERT_FALSE(queue_.cancel(e.id)) << "a second cancel must fail";
    // The purge policy: stale entries never dominate a large heap for long.
    ASSERT_TRUE(queue_.heap_entries() <= 4096 || queue_.heap_entries() <= 2 * queue_.size() + 1);
  }

  // Pops with a random limit; while the popped event "runs", schedules and
  // cancels more, as a callback would. Returns false when nothing was due.
  bool pop_one(int pushes_inside, int cancels_inside) {
    return pop_until(std::uniform_real_distribution<double>(now_, now_ + 20.0)(gen_), pushes_inside,
                     cancels_inside);
  }

  bool pop_until(double limit, int pushes_inside, int cancels_inside) {
    const bool due = !ref_.empty() && std::get<0>(ref_.begin()->first) <= limit;
    PoppedEvent ev;
    EXPECT_EQ(queue_.pop_until(limit, ev), due);
    if (!due) return false;
    const auto [key, tag] = *ref_.begin();
    ref_.erase(ref_.begin());
    EXPECT_EQ(ev.time, std::get<0>(key));
    EXPECT_EQ(ev.priority, std::get<1>(key));
    EXPECT_EQ(ev.seq, std::get<2>(key));
    EXPECT_FALSE(queue_.cancel(issued_[static_cast<std::size_t>(tag)].id)) << "running event";
    now_ = ev.time;
    for (int i = 0; i < pushes_inside; ++i) push_one();
    for (int i = 0; i < cancels_inside; ++i) cancel_one();
    queue_.callback(ev.slot)();
    queue_.release(ev.slot);
    EXPECT_EQ(ran_, tag);
    return true;
  }

  void check_front() {
    ASSERT_EQ(queue_.size(), ref_.size());
    ASSERT_EQ(queue_.empty(), ref_.empty());
    if (!ref_.empty()) {
      ASSERT_EQ(queue_.next_time(), std::get<0>(ref_.begin()->first));
    }
  }

  void drain() {
    const double inf = std::numeric_limits<double>::infinity();
    while (!ref_.empty()) ASSERT_TRUE(pop_until(inf, 0, 0));
    PoppedEvent ev;
    ASSERT_FALSE(queue_.pop_until(std::numeric_limits<double>::infinity(), ev));
  }

  void clear() {
    queue_.clear();
    ref_.clear();
    check_front();
  }

  std::mt19937_64& gen() { return gen_; }
  std::size_t pick(std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(gen_);
  }

 private:
  // Half the times on a coarse grid (ties in time are frequent), a few before
  // the current time (the queue must not assume monotone pushes), a few
  // signed zeros and infinities.
  double draw_time() {
    // In-order mode: most pushes at now (wake-ups) or after every earlier
    // push (a rising clock), the queue's FIFO lane; the rest as below.
    if (in_order_ && std::uniform_int_distribution<int>(0, 9)(gen_) < 8) {
      if (std::uniform_int_distribution<int>(0, 1)(gen_) == 0) return now_;
      rising_ = std::max(rising_, now_) + std::uniform_real_distribution<double>(0.0, 0.01)(gen_);
      return rising_;
    }
    const int kind = std::uniform_int_distribution<int>(0, 19)(gen_);
    if (kind == 0) return -0.0;
    if (kind == 1) return std::numeric_limits<double>::infinity();
    if (kind == 2) return now_ - std::uniform_real_distribution<double>(0.0, 5.0)(gen_);
    if (kind < 11) return now_ + 0.5 * std::uniform_int_distribution<int>(0, 8)(gen_);
    return now_ + std::uniform_real_distribution<double>(0.0, 10.0)(gen_);
  }

  std::mt19937_64 gen_;
  EventQueue queue_;
  std::map<RefKey, int> ref_;
  std::vector<Issued> issued_;
  double now_ = 0.0;
  int ran_ = -1;
  bool in_order_ = false;
  double rising_ = 0.0;
};

TEST(EventQueueOracle, MatchesAReferenceMapOnRandomInterleavedWorkloads) {
  // Prefills below and above the size at which the calendar tiers take over
  // (256), so that pops, pushes into the heap, into buckets and into the
  // overflow, redistributions and purges all interleave.
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    Driver d(seed);
    const int prefill = std::array<int, 4>{0, 200, 3000, 12000}[seed % 4];
    for (int i = 0; i < prefill; ++i) d.push_one();
    for (int step = 0; step < 4000; ++step) {
      const std::size_t op = d.pick(10);
      if (op < 4) {
        d.push_one();
      } else if (op < 5) {
        d.cancel_one();
      } else {
        d.pop_one(static_cast<int>(d.pick(3)), static_cast<int>(d.pick(10) == 0));
      }
      if (step % 97 == 0) d.check_front();
      if (::testing::Test::HasFailure()) FAIL() << "seed " << seed << " step " << step;
    }
    d.drain();
    if (::testing::Test::HasFailure()) FAIL() << "seed " << seed;
  }
}

TEST(EventQueueOracle, MatchesTheReferenceWhenMostPushesArriveInOrder) {
  // Pushes at now() or later than every earlier one go to the FIFO lane
  // beside the heap; the rest interleave with them in the heap. Long lanes
  // (shifted down), lanes spilled with a growing heap into the tiers, and
  // cancellations of lane entries are all crossed.
  for (std::uint64_t seed = 200; seed < 224; ++seed) {
    Driver d(seed, true);
    const int prefill = std::array<int, 4>{0, 100, 2000, 9000}[seed % 4];
    for (int i = 0; i < prefill; ++i) d.push_one();
    for (int step = 0; step < 6000; ++step) {
      const std::size_t op = d.pick(10);
      if (op < 4) {
        d.push_one();
      } else if (op < 5) {
        d.cancel_one();
      } else {
        d.pop_one(static_cast<int>(d.pick(3)), static_cast<int>(d.pick(8) == 0));
      }
      if (step % 89 == 0) d.check_front();
      if (::testing::Test::HasFailure()) FAIL() << "seed " << seed << " step " << step;
    }
    d.drain();
    if (::testing::Test::HasFailure()) FAIL() << "seed " << seed;
  }
}

TEST(EventQueueOracle, MatchesTheReferenceAcrossBulkPurges) {
  for (std::uint64_t seed = 100; seed < 106; ++seed) {
    Driver d(seed);
    for (int i = 0; i < 9000; ++i) d.push_one();
    // Random cancellations (some repeated) push the stale count past the
    // purge threshold several times; pops in between keep the root vacant.
    for (int i = 0; i < 14000; ++i) {
      d.cancel_one();
      if (i % 50 == 0) d.pop_one(1, 1);
      if (::testing::Test::HasFailure()) FAIL() << "seed " << seed << " step " << i;
    }
    d.check_front();
    d.drain();
  }
}

TEST(EventQueueOracle, ClearWithAVacantRootLeavesAnEmptyUsableQueue) {
  Driver d(7);
  for (int i = 0; i < 50; ++i) d.push_one();
  ASSERT_TRUE(d.pop_until(std::numeric_limits<double>::infinity(), 0, 0));
  d.clear();
  for (int i = 0; i < 50; ++i) d.push_one();
  d.check_front();
  d.drain();
}

TEST(EventQueueOracle, HoldModelKeepsExactOrderAtLargeSize) {
  // The benchmark's workload (pop, then push one successor into the vacant
  // root) at a size where the heap has seven levels.
  Driver d(42);
  for (int i = 0; i < 20000; ++i) d.push_one();
  for (int i = 0; i < 60000; ++i) {
    if (!d.pop_one(1, 0)) d.push_one();
    if (::testing::Test::HasFailure()) FAIL() << "step " << i;
  }
  d.check_front();
}

}  // namespace
}  // namespace sitesim::engine
