#include "check_sweep.h"
#include "check_trend.h"

#include "cli_util.h"
#include "sweep_runner.h"

#include <numeric>
#include <stdexcept>

namespace sitesim::cli {

std::vector<CheckOutcome> check_sweep(const std::string& file, const activities::Scenario& sc) {
  const activities::SweepExpectation& sw = *sc.expect_sweep;
  const std::string where = file + ":" + std::to_string(sw.mark.line) + ":" +
                            std::to_string(sw.mark.column) + ": error: expect.sweep.set: ";
  const int reps = sw.replications.value_or(sc.run.replications);
  SweepSetup setup;
  try {
    make_plan({sw.set}, reps,
              kMaxCheckSweepRuns);  // refuses an absurd sweep before loading any variant
    setup = prepare_sweep(file, {sw.set}, reps, std::nullopt, true);
  } catch (const UsageError& e) {
    throw std::runtime_error(where + e.what());
  } catch (const ExitWith&) {
    throw std::runtime_error(where + "the sweep's variants have errors (see above)");
  }
  std::vector<std::size_t> all(setup.plan.runs());
  std::iota(all.begin(), all.end(), 0);
  const SweepTable table = aggregate(setup.plan.keys(), run_records(
                                                            setup, all, 1, [](const RunRecord&) {},
                                                            [](std::size_t, std::size_t) {}));
  std::vector<CheckOutcome> out;
  for (const auto& t : sw.trends) out.push_back(evaluate_trend(t, table));
  return out;
}

}  // namespace sitesim::cli
