#include <sitesim/activities/loader.h>
#include <sitesim/activities/runner.h>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const auto loaded = sitesim::activities::load_scenario_file(argv[1]);
  if (!loaded.scenario) return 2;
  const auto result = sitesim::activities::run_scenario(*loaded.scenario);
  std::printf("makespan %.1f s, %zu trips\n", result.replications.at(0).makespan,
              result.replications.at(0).trips.size());
  return 0;
}
