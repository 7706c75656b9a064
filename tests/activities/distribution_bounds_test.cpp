// Distributions at the edges of what the loader accepts (parameters 0 or
// 1e-12 .. 1e12 s) give finite, non-negative samples: loaded from YAML, then
// sampled many times with the engine's streams, as the schedule model does.
#include "sitesim/activities/distribution_sample.h"
#include "sitesim/activities/loader.h"
#include "sitesim/engine/random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace sitesim::activities {
namespace {

const char* kBoundary[] = {
    "{exponential: {mean: 1e-12}}",
    "{exponential: {mean: 1e12}}",
    "{uniform: {min: 0, max: 1e12}}",
    "{uniform: {min: 1e-12, max: 1e-12}}",
    "{triangular: {min: 0, mode: 0, max: 1e-12}}",
    "{triangular: {min: 0, mode: 1e12, max: 1e12}}",
    "{triangular: {min: 1e-12, mode: 5e11, max: 1e12}}",
    "{normal: {mean: 0, sd: 1e12}}",
    "{normal: {mean: 0, sd: 1e-12}}",
    "{normal: {mean: 1e12, sd: 1e-12}}",
    "{normal: {mean: 1e-12, sd: 1e12}}",
    "{lognormal: {mean: 1e-12, sd: 1e12}}",
    "{lognormal: {mean: 1e-12, sd: 1e-12}}",
    "{lognormal: {mean: 1e12, sd: 1e12}}",
    "{lognormal: {mean: 1e12, sd: 1e-12}}",
    "{pert: {min: 0, mode: 0, max: 1e-12}}",
    "{pert: {min: 0, mode: 1e12, max: 1e12}}",
    "{pert: {min: 1e-12, mode: 1e-12, max: 1e12}}",
};

Distribution load(const std::string& dist) {
  const std::string text =
      "sitesim: 1\nsite: {boundary: [[0, 0], [10, 0], [10, 10], [0, 10]]}\n"
      "activities:\n  - {id: a, duration: " +
      dist + "}\n";
  const LoadResult r = load_scenario_text(text, "d.yaml");
  EXPECT_TRUE(r.scenario) << dist
                          << (r.diagnostics.empty() ? ""
                                                    : ": " + r.diagnostics.front().to_string());
  if (!r.scenario) return {};
  return *r.scenario->activities.at(0).duration;
}

TEST(DistributionBounds, AcceptedBoundaryParametersGiveFiniteSamples) {
  for (const char* text : kBoundary) {
    const Distribution d = load(text);
    engine::RandomStream rng(engine::stream_key(42, 0, text));
    for (int i = 0; i < 200000; ++i) {
      const double x = sample(rng, d);
      ASSERT_TRUE(std::isfinite(x) && x >= 0.0) << text << " gave " << x << " at draw " << i;
    }
  }
}

TEST(DistributionBounds, ParametersBeyondTheBoundsAreRejected) {
  for (const char* dist : {"{lognormal: {mean: 1e-160, sd: 1}}", "{exponential: {mean: 1e-320}}",
                           "{normal: {mean: 1, sd: 1e13}}", "{uniform: {min: 0, max: 5e-13}}"}) {
    const std::string text =
        "sitesim: 1\nsite: {boundary: [[0, 0], [10, 0], [10, 10], [0, 10]]}\n"
        "activities:\n  - {id: a, duration: " +
        std::string(dist) + "}\n";
    EXPECT_FALSE(load_scenario_text(text, "d.yaml").scenario) << dist;
  }
}

}  // namespace
}  // namespace sitesim::activities
