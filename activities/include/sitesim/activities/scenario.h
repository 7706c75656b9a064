#pragma once
/// The scenario format v1 as plain, validated value types (see
/// docs/scenario-format.md). A Scenario that comes out of the loader satisfies
/// every rule of the format's validation list; later stages never re-check.
/// Lengths are in the scenario's length unit, times in seconds.

#include "sitesim/activities/working_calendar.h"
#include "sitesim/planning/geometry.h"
#include "sitesim/planning/machine.h"
#include "sitesim/planning/moving_body.h"
#include "sitesim/planning/velocity_plan.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sitesim::activities {

using planning::Polygon;
using planning::Vec2;

/// Where a value came from in its YAML file: 1-based line and column (0 = unknown).
struct SourceMark {
  int line = 0;
  int column = 0;
};

/// A probability distribution of a duration (seconds) or other positive quantity.
/// Parameters by kind: fixed {a = value}; exponential {a = mean};
/// uniform {a = min, b = max}; triangular and pert {a = min, b = mode, c = max};
/// normal {a = mean, b = sd} (truncated at 0); lognormal {a = mean, b = sd} of the
/// variable itself (not of its logarithm).
struct Distribution {
  enum class Kind { fixed, exponential, uniform, triangular, normal, lognormal, pert };
  Kind kind = Kind::fixed;
  double a = 0.0;
  double b = 0.0;
  double c = 0.0;
  /// The distribution's mean (for normal: of the untruncated distribution).
  double mean() const;
  static Distribution fixed(double value) { return {Kind::fixed, value, 0.0, 0.0}; }
};

/// A named place of the site.
struct NamedPoint {
  std::string name;
  Vec2 xy;
};

/// A static obstacle (building, storage, fence, pit).
struct Obstacle {
  std::string id;
  Polygon polygon;                ///< simple polygon inside the site boundary
  bool initially_present = true;  ///< `initially: absent` makes it false
  SourceMark mark;
  /// `for: workers`: a worker no-go area (a haul road, a crane's swing zone):
  /// in the workers' roadmap and trip checks, not in the equipment's.
  bool workers_only = false;
};

/// A speed-limit zone (`site.zones`): equipment drives at most `speed_limit`
/// inside `polygon` (docs/scenario-format.md, "Speed-limit zones").
struct SpeedLimitZone {
  std::string id;
  Polygon polygon;           ///< simple polygon
  double speed_limit = 0.0;  ///< length units per second, > 0
  SourceMark mark;
};

/// Where the site lies on the earth (`site.geo`, docs/scenario-format.md):
/// the site's origin (0, 0) at WGS84 latitude/longitude `origin`, its +x axis
/// pointing along the compass bearing `rotation` (degrees clockwise from
/// north: 90 = east, the default), +y 90 degrees counter-clockwise from +x.
struct GeoReference {
  double lat = 0.0;              ///< degrees, [-90, 90]
  double lon = 0.0;              ///< degrees, [-180, 180]
  double rotation = 90.0;        ///< bearing of the site's +x axis, degrees
  double metres_per_unit = 1.0;  ///< of the scenario's length unit
  SourceMark mark;
};

/// A walkway or crossing (`site.walkways`): an area workers prefer.
struct Walkway {
  std::string id;
  std::vector<Polygon> area;  ///< the polygon, or the outline of a polyline and width
  SourceMark mark;
};

/// A lane of the road network (`site.roads.lanes`): a polyline through road
/// points, driven both ways unless `one_way` (then from first to last).
struct RoadLane {
  std::vector<std::size_t> points;  ///< indices into Roads::points, >= 2, no zero-length leg
  bool one_way = false;
  SourceMark mark;
};

/// The optional road network (`site.roads`, docs/scenario-format.md "Roads"):
/// a fleet travel step naming only road points drives the shortest lane
/// route between consecutive ones that avoids the obstacles present when it starts.
struct Roads {
  std::vector<NamedPoint> points;  ///< in file order; also in Site::points (names are shared)
  std::vector<RoadLane> lanes;     ///< in file order
  bool empty() const { return lanes.empty(); }
};

struct Site {
  Polygon boundary;                   ///< simple polygon, either orientation
  std::vector<NamedPoint> points;     ///< in file order (road points last)
  std::vector<Obstacle> obstacles;    ///< in file order; ids unique
  std::optional<GeoReference> geo;    ///< none: the site is not placed on the earth
  std::vector<SpeedLimitZone> zones;  ///< in file order; ids unique
  std::vector<Walkway> walkways;      ///< in file order; ids unique
  Roads roads;                        ///< empty: no road network
  /// The named point, or nullptr.
  const NamedPoint* point(const std::string& name) const;
  /// Index of the obstacle with this id, or -1.
  int obstacle_index(const std::string& id) const;
};

/// How a scripted body repeats its route.
enum class Pattern { once, loop, back_and_forth };

/// An individually scripted moving body (the paper's dump truck).
/// Failures of a fleet unit or a scripted equipment body: after `every` of
/// operating time (a unit: travelling, being served, in delays; equipment:
/// moving along its route and dwelling at its waypoints) it stands where it
/// is for `repair`.
struct Breakdowns {
  Distribution every;  ///< mean > 0
  Distribution repair;
};

struct Equipment {
  std::string id;
  double radius = 0.0;  ///< disk footprint, > 0 (0 with a box footprint)
  std::optional<planning::BoxFootprint> footprint;  ///< oriented box instead of the disk
  double speed = 0.0;                               ///< length units per second, > 0
  std::vector<Vec2> route;                          ///< >= 2 points, in free space
  Pattern pattern = Pattern::once;
  double start = 0.0;           ///< s; stands at route[0] before
  std::optional<double> until;  ///< s, > start; stands where it is after
  double dwell = 0.0;           ///< s stopped at every waypoint, >= 0
  /// `accel`, `decel` (m/s^2) and `turn_rate` (read in deg/s, held in rad/s); zeros: constant speed.
  planning::DriveDynamics dynamics{};
  /// Empty, or one flag per route point: the leg arriving there is driven
  /// backwards (`{reverse: P}`; planning::RouteMotion::reverse).
  std::vector<bool> reverse;
  double reversing_zone = 0.0;  ///< m behind a box body while it reverses; 0: none
  /// None: it never fails. Else it stands for each repair where it failed and
  /// then goes on along its route (the rest of the motion shifts later).
  std::optional<Breakdowns> breakdowns;
  /// Its motion (and breakdown operating time) progresses in the site's
  /// working time only; false with `calendar: none` or without a calendar.
  bool on_calendar = true;
  SourceMark mark;
};

/// An articulated machine (docs/scenario-format.md, section 5.2): an
/// excavator swinging on a fixed base or a tower crane lifting loads, its
/// parts covered by certified time slices (docs/spacetime.md, "Articulated
/// machines"). Angles here are in radians, rates in rad/s.
struct MachineEntry {
  std::string id;
  bool crane = false;
  planning::ExcavatorSpec excavator;  ///< when !crane
  planning::CraneSpec tower;          ///< when crane
  double start = 0.0;                 ///< s: cycles back to back from then (own repeat)
  std::optional<double> until;        ///< s, > start: whole cycles that end by then
  /// A resource of capacity 1: the machine instead works one cycle per bucket
  /// while a fleet unit holds it (back to back from the service's start,
  /// whole cycles within it); start and until are unused then.
  std::string loader;
  /// With a calendar the own repeat cycles in working time, whole cycles per
  /// working span; false with `calendar: none` or without a calendar.
  bool on_calendar = true;
  double slice_bound = 0.25;  ///< length units, > 0: the largest grow of a slice
  SourceMark mark;
};

/// Where the units of a resource queue in line (docs/scenario-format.md,
/// "Queues in line"): the unit served stands at `at`, the k-th waiting one
/// at arc length k * spacing along `line`, which runs from `at` back along
/// the approach.
struct QueuePlace {
  Vec2 at{0.0, 0.0};
  /// `approach: [dx, dy]`: the direction units drive in as they move up (unit
  /// vector); the loader then makes `line` a straight one long enough for
  /// every unit that uses the resource.
  std::optional<Vec2> direction;
  /// at, then the approach polyline's points (>= 2 points).
  std::vector<Vec2> line;
  double spacing = 0.0;  ///< > 0, centre to centre along the line
};

/// A capacity-limited server used by fleet cycles (a loader), as the
/// scenario describes it; engine::Resource is that server while the schedule runs.
struct ResourceSpec {
  std::string id;
  std::int64_t capacity = 1;  ///< > 0
  /// None: units wait where they are (on one point); else in line at the place.
  std::optional<QueuePlace> place{};
};

/// One step of a fleet unit's work cycle.
struct CycleStep {
  /// offsite: the unit leaves the site where it stands (no body) and comes
  /// back there after `duration`.
  enum class Kind { use, travel, delay, offsite };
  Kind kind = Kind::delay;
  std::string resource;                  ///< use: the resource's id
  Distribution duration;                 ///< use, delay, offsite
  std::vector<Vec2> route;               ///< travel: >= 2 points
  std::vector<std::string> route_names;  ///< travel: the names as written ("" for [x, y])
  std::optional<double> speed;  ///< travel: its own speed (loaded/empty), > 0; none: the fleet's
  bool reverse = false;         ///< travel written `reverse:`: the route's legs driven backwards
  /// travel naming road points only: `route_roads` holds their indices into
  /// Site::roads.points and each pair is joined by the shortest open lane
  /// route when the step starts (`route` keeps the named points themselves).
  std::vector<std::size_t> route_roads;
};

/// `count` identical units driven by the discrete-event model.
struct Fleet {
  std::string id;
  std::int64_t count = 1;                           ///< > 0
  double radius = 0.0;                              ///< > 0 (0 with a box footprint)
  std::optional<planning::BoxFootprint> footprint;  ///< oriented box instead of the disk
  double speed = 0.0;                               ///< > 0
  Vec2 start_at{0.0, 0.0};
  std::vector<CycleStep> cycle;  ///< non-empty
  /// As Equipment::dynamics: each travel step runs from rest to rest.
  planning::DriveDynamics dynamics{};
  std::optional<Breakdowns> breakdowns;  ///< none: the units never fail
  bool on_calendar = true;      ///< steps progress in working time (`calendar: none`: false)
  double reversing_zone = 0.0;  ///< behind a box unit while it reverses; 0: none
  SourceMark mark;
};

/// A worker trip: from/to (planned on the roadmap) or a given path (evaluated).
/// One-off trips depart at `depart`; recurring trips (`every`) depart at
/// start, start + every, ... while < until (or the end of the run).
struct Trip {
  std::optional<Vec2> from;
  std::optional<Vec2> to;
  std::string from_name;  ///< as written, "" for [x, y]
  std::string to_name;
  std::vector<Vec2> path;  ///< given trajectory; empty for from/to trips
  double depart = 0.0;
  std::optional<double> every;  ///< > 0
  double start = 0.0;
  std::optional<double> until;  ///< > start
  SourceMark mark;
};

/// Stationary work (`work_at`): the worker stands at `point` (a disk of its
/// radius there, a standing body for other workers' trips) or works anywhere
/// in `area` (exposed while a body comes within the worker's radius plus
/// the buffer of the polygon) from `from` until `until`.
struct WorkAt {
  std::optional<Vec2> point;    ///< exactly one of point, area
  std::string point_name;       ///< as written, "" for [x, y]
  Polygon area;                 ///< empty for a point
  double from = 0.0;            ///< s
  std::optional<double> until;  ///< s, > from; none: the end of the project (of the activity)
  /// With a calendar, the work is there in working time only (one station
  /// per working span); false with `calendar: none` (a night watch).
  bool on_calendar = true;
  SourceMark mark;
};

struct Worker {
  std::string id;
  double radius = 0.0;  ///< > 0
  double speed = 0.0;   ///< > 0
  std::vector<Trip> trips;
  SourceMark mark;
  std::vector<WorkAt> work_at;  ///< stationary work (docs/scenario-format.md section 8.2)
};

/// A finish-to-start precedence with a lag (s, >= 0).
struct Precedence {
  std::string id;
  double lag = 0.0;
};

/// Obstacles added to and removed from the layout.
struct LayoutEffect {
  std::vector<std::string> add;
  std::vector<std::string> remove;
  bool empty() const { return add.empty() && remove.empty(); }
};

/// A work-driven activity finishes when `fleet` has completed `cycles` cycles.
struct Work {
  std::string fleet;
  std::int64_t cycles = 0;  ///< > 0
};

/// A trip that exists while its activity runs; `trip.start`/`until` are
/// offsets from the activity's start.
struct ActivityTrip {
  std::string worker;
  Trip trip;
};

/// Stationary work while its activity runs; `work.from`/`until` are offsets
/// from the activity's start.
struct ActivityWorkAt {
  std::string worker;
  WorkAt work;
};

struct Activity {
  std::string id;
  std::vector<Precedence> after;
  std::optional<Distribution> duration;  ///< exactly one of duration, work
  std::optional<Work> work;
  LayoutEffect layout;     ///< applied at the activity's start
  LayoutEffect on_finish;  ///< applied at its finish
  std::vector<ActivityTrip> trips;
  /// Starts at the next working instant and its duration progresses in
  /// working time; false with `calendar: none` (curing) or without a calendar.
  bool on_calendar = true;
  SourceMark mark;
  std::vector<ActivityWorkAt> work_at;  ///< stationary work while it runs
};

enum class RankKey { conflicts, length, arrival, wait, exposure, clearance };
/// roadmap: the earliest safe arrival over the whole roadmap (format 2's
/// default); paths: the ranked candidate paths of format 1 (the paper's).
enum class SearchMode { roadmap, paths };

struct PlanningConfig {
  double sample_spacing = 2.0;  ///< > 0
  double margin = 0.5;          ///< >= 0
  int alternatives = 5;         ///< >= 1
  planning::PlanMode velocity = planning::PlanMode::exact;
  double safety_buffer = 1.0;                                      ///< >= 0
  std::vector<RankKey> rank{RankKey::conflicts, RankKey::length};  ///< format 2: {arrival}
  SearchMode search = SearchMode::paths;                           ///< format 2: roadmap
  bool convexify = false;  ///< replace obstacles by their convex hulls (the paper's approximation)
  /// A route's length off site.walkways counts this many times (>= 1; search: roadmap only).
  double off_walkway_factor = 1.0;
};

struct RunConfig {
  std::uint64_t seed = 42;
  int replications = 1;              ///< >= 1
  double horizon = 30.0 * 86400;     ///< s, > 0
  std::int64_t max_trips = 1000000;  ///< most trips one replication may list (limits.h), 1 to 1e7
};

/// One entry of the `expect:` block.
struct Expectation {
  enum class Kind { exact, range, approx };
  std::string metric;  ///< dotted path into summary.json
  Kind kind = Kind::exact;
  double value = 0.0;  ///< exact, approx
  double rel = 0.0;    ///< approx
  std::optional<double> min;
  std::optional<double> max;
  SourceMark mark;
};

/// One trend of a sweep expectation: how a metric's mean moves along the
/// swept values (docs/scenario-format.md section 13.1).
struct SweepTrend {
  std::string metric;  ///< a sweep.csv metric (dotted path into summary.json)
  bool increasing = true;
  /// Least Spearman rank correlation in the trend's direction; none: every
  /// step between neighbouring variants must go that way (strictly).
  std::optional<double> spearman;
  std::optional<double> over_lo,
      over_hi;  ///< the swept values the trend covers (inclusive); none: all
  SourceMark mark;
};

/// `expect.sweep`: expectations over the variants of a one-key sweep, run by `sitesim check`.
struct SweepExpectation {
  std::string set;                  ///< one `--set KEY=VALUES` spec
  std::optional<int> replications;  ///< none: run.replications
  std::vector<SweepTrend> trends;   ///< at least one
  SourceMark mark;                  ///< of `set`: a sweep that cannot be set up is reported there
};

struct Scenario {
  std::string file;  ///< as given to the loader
  /// Other files the scenario was read from (the site.dxf drawing), as opened.
  std::vector<std::string> inputs;
  int version = 1;
  std::string name;
  std::string description;
  std::string length_unit = "m";
  /// `calendar:`; none: every instant is working time (the clock of format 1).
  std::optional<WorkingCalendar> calendar;
  Site site;
  std::vector<Equipment> equipment;
  std::vector<MachineEntry> machines;
  std::vector<ResourceSpec> resources;
  std::vector<Fleet> fleets;
  std::vector<Worker> workers;
  std::vector<Activity> activities;
  PlanningConfig planning;
  RunConfig run;
  std::vector<Expectation> expect;
  std::optional<SweepExpectation> expect_sweep;

  const Worker* worker(const std::string& id) const;
  const Fleet* fleet(const std::string& id) const;
  const ResourceSpec* resource(const std::string& id) const;
  const Activity* activity(const std::string& id) const;
};

}  // namespace sitesim::activities
