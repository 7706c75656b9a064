#pragma once
/// Time in conflict (docs/cli.md, trips.csv `exposure`; docs/spacetime.md,
/// "Time in conflict"): a measure of a union of intervals, so that a time
/// when several parts of one body (a truck's footprint and its reversing
/// zone, an excavator's tail and boom, a crane's load and drop zone, the
/// stand-ins of an obstacle) are all in conflict with the worker counts once.

#include "sitesim/planning/moving_body.h"
#include "sitesim/planning/safety.h"

#include <cstddef>
#include <utility>
#include <vector>

namespace sitesim::planning {

/// The length of the union of the spans [begin, end] (any order; overlaps
/// and repeats allowed; a span with end <= begin adds nothing).
double union_length(std::vector<std::pair<double, double>> spans);

/// For each body, the index of the first body with its id (the parts of one
/// machine, the stand-ins of one obstacle share it).
std::vector<std::size_t> body_groups(const std::vector<MovingBody>& bodies);

/// Time in conflict of a worker's trajectory: per body (the MovingBody id
/// its conflicts name: all parts and pieces of one body are one), the
/// length of the union of its conflicts' spans; summed over the bodies in
/// the order of their first index in `bodies`.
/// `bodies` are those the conflicts' `body` indices refer to.
double conflict_time(const std::vector<Conflict>& conflicts, const std::vector<MovingBody>& bodies);

}  // namespace sitesim::planning
