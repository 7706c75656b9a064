// Processes that wait on timeouts, any_of / all_of conditions and plain
// events while being interrupted at random times, against a reference model
// computed by hand: a step ends at its start plus its duration (the minimum
// member delay for any_of, the maximum for all_of) unless an interrupt comes
// first, in which case the process goes on with its next step from the
// interrupt time. Withdrawn waits must never resume a process later, and a
// condition's value must list exactly the members processed by then.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "sitesim/engine/event.h"
#include "sitesim/engine/simulation.h"

namespace sitesim::engine {
namespace {

enum class Kind { sleep, any, all, event };

struct Step {
  Kind kind;
  std::vector<double> delays;  // one for sleep/event, k >= 1 for conditions
};

struct Entry {
  double time;
  std::size_t step;
  bool interrupted;
  std::vector<int> values;  // member indices in the condition's value
  bool operator==(const Entry&) const = default;
};

std::ostream& operator<<(std::ostream& os, const Entry& e) {
  os << e.time << " step " << e.step << (e.interrupted ? " interrupted" : " done") << " [";
  for (int v : e.values) os << v << ' ';
  return os << ']';
}

std::vector<int> indices(const std::any& condition_value) {
  std::vector<int> out;
  for (const std::any& v : std::any_cast<const ConditionValue&>(condition_value).values()) {
    out.push_back(std::any_cast<int>(v));
  }
  return out;
}

Event step_event(Simulation& sim, const Step& s) {
  std::vector<Event> members;
  for (std::size_t i = 0; i < s.delays.size(); ++i) {
    members.push_back(timeout_event(sim, s.delays[i], static_cast<int>(i)));
  }
  if (s.kind == Kind::any) return any_of(sim, members);
  if (s.kind == Kind::all) return all_of(sim, members);
  Event e(sim);  // a plain event another party succeeds later
  sim.schedule(s.delays[0], [e]() mutable { e.succeed(0); });
  return e;
}

Process runner(Simulation& sim, const std::vector<Step>& script, std::vector<Entry>& log) {
  for (std::size_t i = 0; i < script.size(); ++i) {
    const Step& s = script[i];
    bool interrupted = false;
    std::vector<int> values;
    try {
      if (s.kind == Kind::sleep) {
        co_await sim.timeout(s.delays[0]);
      } else {
        const Event e = step_event(sim, s);
        const std::any v = co_await e;
        if (s.kind != Kind::event) values = indices(v);
      }
    } catch (const Interrupt&) {
      interrupted = true;
    }
    log.push_back({sim.now(), i, interrupted, values});
  }
}

std::vector<Entry> reference(const std::vector<Step>& script,
                             const std::vector<double>& interrupts) {
  std::vector<Entry> out;
  double cur = 0.0;
  std::size_t next = 0;
  for (std::size_t i = 0; i < script.size(); ++i) {
    const Step& s = script[i];
    double d = s.delays[0];
    if (s.kind == Kind::any) d = *std::min_element(s.delays.begin(), s.delays.end());
    if (s.kind == Kind::all) d = *std::max_element(s.delays.begin(), s.delays.end());
    const double end = cur + d;
    if (next < interrupts.size() && interrupts[next] < end) {
      cur = interrupts[next++];
      out.push_back({cur, i, true, {}});
      continue;
    }
    std::vector<int> values;
    for (std::size_t m = 0; m < s.delays.size(); ++m) {
      const bool processed = s.kind == Kind::all || cur + s.delays[m] == end;
      if (s.kind != Kind::sleep && s.kind != Kind::event && processed)
        values.push_back(static_cast<int>(m));
    }
    cur = end;
    out.push_back({cur, i, false, values});
  }
  return out;
}

TEST(ProcessOracle, InterruptsAndConditionsMatchTheReferenceOnRandomWorkloads) {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    std::mt19937_64 gen(seed);
    std::uniform_real_distribution<double> delay(0.1, 10.0);
    const int processes = 6;
    std::vector<std::vector<Step>> scripts(processes);
    std::vector<std::vector<double>> interrupts(processes);
    for (int p = 0; p < processes; ++p) {
      const int steps = std::uniform_int_distribution<int>(1, 12)(gen);
      for (int i = 0; i < steps; ++i) {
        const auto kind = static_cast<Kind>(std::uniform_int_distribution<int>(0, 3)(gen));
        const int k = kind == Kind::any || kind == Kind::all
                          ? std::uniform_int_distribution<int>(1, 4)(gen)
                          : 1;
        Step s{kind, {}};
        for (int m = 0; m < k; ++m) s.delays.push_back(delay(gen));
        scripts[p].push_back(s);
      }
      const int n = std::uniform_int_distribution<int>(0, 5)(gen);
      for (int i = 0; i < n; ++i)
        interrupts[p].push_back(std::uniform_real_distribution<double>(0.0, 60.0)(gen));
      std::sort(interrupts[p].begin(), interrupts[p].end());
    }
    Simulation sim;
    std::vector<std::vector<Entry>> logs(processes);
    for (int p = 0; p < processes; ++p) {
      const ProcessId id = sim.start(runner(sim, scripts[p], logs[p]));
      for (double t : interrupts[p]) {
        sim.schedule_at(t, [&sim, id] {
          if (sim.is_alive(id)) sim.interrupt(id);
        });
      }
    }
    sim.run();
    for (int p = 0; p < processes; ++p) {
      // Interrupts after the script's end are ignored by the reference too.
      EXPECT_EQ(logs[p], reference(scripts[p], interrupts[p]))
          << "seed " << seed << " process " << p;
    }
    EXPECT_EQ(sim.live_processes(), 0u);
  }
}

}  // namespace
}  // namespace sitesim::engine
