#pragma once
// Independent re-checks for the planner fuzz target: point location, distances,
// path and trajectory interpolation written here from scratch, so that a bug in
// the planning module's own helpers cannot hide a bug of the planner.

#include "sitesim/planning/moving_body.h"
#include "sitesim/planning/velocity_plan.h"

#include <string>
#include <vector>

namespace sitesim::fuzz {

using planning::Polygon;
using planning::Vec2;

/// Prints the broken invariant and aborts (libFuzzer saves the input).
[[noreturn]] void violated(const std::string& what, const std::string& detail = "");
inline void require(bool ok, const char* what, const std::string& detail = "") {
  if (!ok) violated(what, detail);
}

bool finite(const Vec2& p);
/// "(x, y)" with full precision.
std::string describe(const Vec2& p);

/// Outcome of a sampled check, with the first offending sample described.
struct Verdict {
  bool ok = true;
  std::string detail;
};

/// Samples [a, b] at most `step` apart: every sample inside or on `boundary`
/// and not deeper than a small tolerance inside any of `walls`.
Verdict segment_free(const Vec2& a, const Vec2& b, const Polygon& boundary,
                     const std::vector<Polygon>& walls, double step);

/// The smallest distance from samples of [a, b] (at most `step` apart; `step`
/// holds the spacing used) to any edge of `boundary` or `walls`.
struct SampledDistance {
  double min = 0.0;
  double step = 0.0;
};
SampledDistance sampled_wall_distance(const Vec2& a, const Vec2& b, const Polygon& boundary,
                                      const std::vector<Polygon>& walls, double step);

/// What a plan is checked against.
struct PlanCheck {
  std::vector<Vec2> points;  ///< the worker's path
  const std::vector<planning::MovingBody>& bodies;
  double worker_radius = 0.0;
  double worker_speed = 0.0;
  double depart = 0.0;
  double safety_buffer = 0.0;
};

/// The plan is a contiguous STOP/MOVE profile from (0, depart) to (length,
/// arrive) with consistent wait and arrival; finite throughout; when `safe`,
/// it arrives by `horizon` and no body comes closer than the combined radius
/// at any sampled time (fine steps over [depart, arrive], plus every knot).
void check_plan(const planning::VelocityPlan& plan, const PlanCheck& check, double horizon,
                const char* mode);

}  // namespace sitesim::fuzz
