#pragma once
/// Drawing a scenario's distributions (docs/scenario-format.md section 2.5)
/// from the engine's portable random streams.

#include "sitesim/activities/scenario.h"
#include "sitesim/engine/random.h"

namespace sitesim::activities {

/// One value of `d` from `rng` (the schedule's durations and fleet steps).
double sample(engine::RandomStream& rng, const Distribution& d);

}  // namespace sitesim::activities
