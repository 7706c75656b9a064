#pragma once
// Private to the trip pass: one planned candidate route of a trip and how it
// becomes the trip's record (trip_planner.cpp plans the `paths` mode and
// given paths, trip_search.cpp the roadmap search).

#include "trip_planner.h"

#include <algorithm>

#include "sitesim/planning/safety.h"
#include "sitesim/planning/velocity_plan.h"

namespace sitesim::activities::detail {

/// How far past departure a trip may take. Planning cost grows with the body
/// motion inside the window, so a trip is first planned in a short window
/// (waits of a few minutes), and only when that finds no safe plan in the long
/// one: long enough to wait out any realistic blockage, bounded so that a
/// permanently blocked path ends as `unavoidable` instead of searching the
/// whole horizon.
inline double short_window(double naive_duration) { return 2.0 * naive_duration + 300.0; }
inline double long_window(double naive_duration) {
  return std::max(10.0 * naive_duration, naive_duration + 3600.0);
}

struct Candidate {
  planning::WorkerPath path;
  double min_clearance = 0.0;
  planning::VelocityPlan plan;
  planning::SafetyReport naive;
  planning::SafetyReport executed;
};

/// Fills c.naive and c.executed (each only when it can hold a conflict);
/// bodies from index `timeline_bodies` on are obstacle stand-ins (trip_layout.h).
void evaluate_candidate(Candidate& c, const Worker& worker, double depart, double safety_buffer,
                        const std::vector<planning::MovingBody>& bodies,
                        std::size_t timeline_bodies);

/// The timeline's bodies over [t0, t1] followed by `changing` (stand-ins);
/// `worker`'s own standing bodies are kept off the site.
std::vector<planning::MovingBody> window_bodies(const BodyTimeline& timeline,
                                                const std::vector<planning::MovingBody>& changing,
                                                double t0, double t1, const std::string& worker);

/// The record's plan fields and conflicts from the chosen candidate.
void record_candidate(PlannedTrip& out, const Candidate& c, const Scenario& sc,
                      const Worker& worker, const std::vector<planning::MovingBody>& bodies);

/// plan_trip's roadmap search (planning.search: roadmap) of a from/to trip.
void plan_roadmap_trip(PlannedTrip& out, const Scenario& sc, const TripRequest& req,
                       planning::RoadmapCache& roadmaps, const std::vector<LayoutEpoch>& epochs,
                       const std::vector<int>& present, const BodyTimeline& timeline);

}  // namespace sitesim::activities::detail
