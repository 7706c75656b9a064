#pragma once
// The format v1 parser: one method per section, spread over *_reader.cpp files.
// Sections are read in dependency order (site, resources, equipment, fleets,
// workers, activities) so that references are checked where they are written.

#include "dxf_drawing.h"
#include "yaml_reader.h"

#include "sitesim/planning/polygon_index.h"

#include <initializer_list>
#include <map>
#include <memory>
#include <unordered_set>
#include <utility>

namespace sitesim::activities::detail {

/// The ids of one kind in file order, with constant-time membership.
struct IdList {
  std::vector<std::string> names;
  std::unordered_set<std::string> set;
  /// False when `id` was already there.
  bool add(const std::string& id) {
    if (!set.insert(id).second) return false;
    names.push_back(id);
    return true;
  }
  bool has(const std::string& id) const { return set.count(id) > 0; }
};

struct ImportedSchedule;  // schedule_import.h

/// The first parts a metric path of `expect` may start with (config_reader.cpp).
extern const std::vector<std::string> kSummaryRoots;

/// Why `metric` cannot be expected because it names one of summary.json's
/// wall-clock texts (`makespan.finish_clock`, `activities.ID.start_clock`),
/// with the seconds figure to expect instead; "" for any other path.
std::string clock_metric_defect(const std::string& metric);

/// Metres per scenario length unit ("m", "ft", ...), 0 for a label that is no known unit (dxf_site.cpp).
double label_metres(const std::string& label);

class ScenarioParser {
 public:
  ScenarioParser(Diagnostics& diags, Scenario& out);
  ~ScenarioParser();
  /// Parses the document's root map into the scenario.
  void parse(const YAML::Node& root);

 private:
  // site_reader.cpp
  void site(const Field& f);
  void named_points(const Field& f);
  void obstacles(const Field& f);
  std::optional<Obstacle> obstacle(const Field& f);
  void check_obstacle_overlaps();
  // roads_reader.cpp: site.roads (read after the obstacles)
  void roads(const Field& f);
  /// A travel step whose points are all road points drives lanes: sets step.route_roads.
  void road_step(const Field& travel, CycleStep& step);
  /// Once the activities are read: lanes through obstacles present
  /// throughout, and road travel steps with no lane route in any layout.
  void check_roads();
  // site_geo.cpp
  void walkways(const Field& f);
  void site_geo(const Field& f);
  /// Inside the site boundary (touching allowed); true while there is none.
  bool inside_site(const Polygon& poly);
  // dxf_site.cpp, dxf_site_items.cpp: site.dxf
  struct DxfLayers {
    std::pair<std::string, Field> boundary{"", Field{{}, "", {}}};
    std::vector<std::pair<std::string, Field>> obstacles;
    std::optional<std::pair<std::string, Field>> points;
  };
  struct DrawnSite {
    Field dxf;         ///< the site.dxf value: where the drawing's errors are reported
    std::string name;  ///< the file as written there
    DxfLayers layers;
    DxfContent content;
  };
  void drawn_site(const Field& site);
  std::optional<DxfLayers> dxf_layers(const Field& f);
  std::optional<double> dxf_scale(const Field& site, const Field& dxf, const DxfDrawing& d,
                                  const std::string& shown);
  bool dxf_layers_exist(const DxfLayers& l, const DxfDrawing& d, const std::string& shown);
  std::optional<Polygon> drawn_polygon(const DrawnSite& s, const DxfShape& shape);
  bool drawn_boundary(const DrawnSite& s);
  void drawn_obstacles(const DrawnSite& s);
  void add_drawn_obstacle(const DrawnSite& s, const std::string& id, const DxfRef& named_by,
                          const Polygon& poly);
  void drawn_points(const DrawnSite& s);
  void drawn_ignored(const DrawnSite& s);
  bool drawn_obstacle_entry(const Field& of);
  // motion_reader.cpp
  void equipment(const Field& f);
  /// `radius` or `footprint` of an equipment or fleet entry (exactly one).
  void body_shape(const Field& entry, const char* footprint_section, double& radius,
                  std::optional<planning::BoxFootprint>& box);
  void resources(const Field& f);
  void fleets(const Field& f);
  /// `machines` (machine_reader.cpp): excavators and tower cranes.
  void machines(const Field& f);
  void excavator(const Field& f, MachineEntry& m);
  void crane(const Field& f, MachineEntry& m);
  /// `accel`, `decel` and `turn_rate` of an equipment or fleet entry.
  planning::DriveDynamics drive_dynamics(const Field& entry);
  /// `site.zones`: speed-limit zones.
  void speed_zones(const Field& f);
  std::optional<CycleStep> cycle_step(const Field& f);
  std::optional<Breakdowns> breakdowns(const Field& f, const char* section);
  /// A route's points; with `reverse`, items may be {reverse: POINT} (one flag per point).
  std::optional<std::vector<Vec2>> route(const Field& f, std::vector<std::string>* names = nullptr,
                                         std::vector<bool>* reverse = nullptr);
  /// `reversing_zone` of an equipment or fleet entry: positive, only with a box footprint.
  void reversing_zone(const Field& entry, const std::optional<planning::BoxFootprint>& box,
                      bool reverses, double& zone);
  /// `equipment`: a point of a body's route, which worker no-go areas (`for: workers`) do not block.
  void check_in_free_space(const Field& f, const Vec2& p,
                           const std::vector<std::string>& extra_present, bool equipment = false);
  void check_route_free(const Field& f, const std::vector<Vec2>& route,
                        const std::vector<std::string>& extra_present = {});
  /// Every leg of `route` inside the site boundary (obstacles aside).
  void check_route_in_site(const Field& f, const std::vector<Vec2>& route);
  // queue_reader.cpp: resources' queues in line and off-site cycle steps
  std::optional<QueuePlace> queue_place(const Field& resource, std::int64_t capacity);
  std::optional<CycleStep> offsite_step(const Field& f);
  /// Once fleets and activities are read: spacing against the footprints that
  /// queue, the line's length and its places in free space.
  void check_queue_lines(const Field& top);
  // route_layout_check.cpp: equipment routes and fleet travel legs against
  // every obstacle that can be present while they are driven (checked once
  // the activities, which add and remove obstacles, are read).
  struct DrivenRoute {
    Field route;                ///< the `route` or `travel` key; its items are the points
    std::vector<Vec2> points;   ///< as driven: a loop's closing leg appended
    std::size_t equipment = 0;  ///< index into sc_.equipment (fleet == npos)
    std::size_t fleet = std::string::npos;  ///< index into sc_.fleets
    std::size_t step = 0;                   ///< fleets: the step's index in the cycle
  };
  void check_driven_routes();
  // plausibility_reader.cpp: warnings for values that are allowed but unlikely
  /// Warns at the entry's `speed` when it is above `limit` metres per second
  /// (converted from units.length; an unknown unit label is not judged).
  void warn_fast(const Field& entry, double speed, double limit, const char* what);
  /// Warns when a from/to trip starts where it ends.
  void warn_round_trip(const Field& trip, const Trip& t);
  // schedule_reader.cpp
  void workers(const Field& f);
  std::optional<Trip> trip(const Field& f, const std::vector<std::string>& present);
  /// `work_at`: one map or a list of maps (section `section`), each read by work_at_entry.
  std::vector<Field> work_at_fields(const Field& f, const char* section);
  std::optional<WorkAt> work_at_entry(const Field& f, const std::vector<std::string>& present);
  void activities(const Field& f);
  std::optional<Activity> activity(const Field& f, const IdList& ids);
  void precedence(const Field& f, const IdList& ids, Activity& a);
  std::optional<Work> fleet_work(const Field& f);
  /// layout, on_finish and trips of an activity entry (or of a schedule.map entry).
  bool activity_effects(const Field& f, Activity& a);
  LayoutEffect layout_effect(const Field& f);
  /// `source` prefixes the message (the imported file: "plan.xml: ").
  void check_cycles(const Field& f, const std::string& source = "");
  // schedule_import_reader.cpp: schedule.import
  void schedule(const Field& f);
  void imported_activities(const Field& f, const Field& import, const std::string& name,
                           const ImportedSchedule& plan, bool days);
  // calendar_reader.cpp
  void calendar(const Field& f);
  std::optional<DaySpan> day_span(const Field& f);
  /// One span or a list of spans (or `off` when `allow_off`), sorted; overlaps are errors.
  std::optional<std::vector<DaySpan>> day_spans(const Field& f, bool allow_off);
  /// The entry's `calendar` key: false for `none` (it keeps elapsed time).
  bool on_calendar(const Field& entry);
  // config_reader.cpp
  void header(const Field& root);
  void planning(const Field& f);
  void search_mode(const Field& f);
  void run(const Field& f);
  void expect(const Field& f);
  // sweep_expect_reader.cpp
  void sweep_expect(const Field& f);
  std::optional<SweepTrend> sweep_trend(const Field& f);
  // limits_reader.cpp: the hard limits, judged once everything parsed cleanly
  void check_limits(const Field& top);
  void check_speed_limits(const Field& top);
  void check_route_limits(const Field& equipment);
  void check_repeating_route(const Field& entry, const Equipment& equipment);
  void check_sample_limit(const Field& top);
  void warn_coarse_spacing(const Field& top);
  void warn_tiny_obstacles();
  void check_trip_limit(const Field& top);
  void check_cycle_limit(const Field& top);
  void check_breakdown_limit(const Field& top);

  /// The entry's required `id` ("" when missing, not a string or breaking the
  /// id rule); an id already read for entries of the same `kind` is an error.
  std::string entry_id(const Field& entry, const char* kind) {
    const Field id = r_.child(entry, "id");
    auto v = r_.require(id) ? r_.id(id) : std::nullopt;
    if (!v) return {};
    if (!ids_[kind].add(*v))
      r_.diags().error(id.node, id.path, std::string("duplicate ") + kind + " id '" + *v + "'");
    return *v;
  }
  /// Reads the required, positive numbers `keys` of the map `entry` into their destinations.
  void positive_numbers(const Field& entry,
                        std::initializer_list<std::pair<const char*, double*>> keys);

  /// The reference `name` exists among `ids`; records an error with a hint otherwise.
  bool known(const Field& f, const std::string& name, const IdList& ids, const char* what);
  /// Edge indexes of the boundary and of obstacle k (built on first use): a
  /// long route around a huge obstacle must not cost routes x vertices.
  const planning::PolygonIndex& boundary_shape();
  const planning::PolygonIndex& obstacle_shape(std::size_t k);
  /// The obstacles present initially or named in `extra` (those first, in
  /// their order, then the initial ones by index) whose bounding boxes meet
  /// the box [lo, hi]: the only candidates of a point or leg test (an R-tree of all obstacles' boxes, built on first
  /// use), so points x obstacles is never scanned.
  std::vector<std::size_t> present_near(const Vec2& lo, const Vec2& hi,
                                        const std::vector<std::string>& extra,
                                        bool equipment = false);
  /// Every obstacle, present or not, whose bounding box meets [lo, hi], by index.
  std::vector<std::size_t> obstacles_near(const Vec2& lo, const Vec2& hi);

  Reader r_;
  Scenario& sc_;
  /// Ids read so far, by kind ("obstacle", "resource", "equipment", "fleet", "worker", "activity").
  std::map<std::string, IdList> ids_;
  std::unordered_map<std::string, std::size_t>
      obstacle_index_;  ///< id -> index into site.obstacles
  std::unique_ptr<planning::PolygonIndex> boundary_shape_;
  std::vector<std::unique_ptr<planning::PolygonIndex>> obstacle_shapes_;
  struct ObstacleBoxes;
  std::unique_ptr<ObstacleBoxes> obstacle_boxes_;
  std::vector<YAML::Node> activity_nodes_;  ///< for cycle diagnostics
  std::vector<DrivenRoute> driven_routes_;  ///< checked by check_driven_routes
  /// site.roads: point name -> index into Roads::points; names in file order;
  /// each kept lane's point list (parallel to Roads::lanes), for messages.
  std::unordered_map<std::string, std::size_t> road_index_;
  std::vector<std::string> road_names_;
  std::vector<Field> lane_fields_;
  bool roads_broken_ = false;  ///< a road point or lane was dropped for its errors
  /// schedule.map entries of imported activities, by id: where their work
  /// and trips are blamed.
  std::unordered_map<std::string, Field> imported_entries_;
  /// Lines of imported activities in the schedule file, by id (for the cycle message).
  std::unordered_map<std::string, int> imported_lines_;
  /// The YAML entry of sc_.activities[a]: activities[a], or its schedule.map entry.
  Field activity_entry(const Field& top, std::size_t a) {
    if (auto it = imported_entries_.find(sc_.activities[a].id); it != imported_entries_.end())
      return it->second;
    return r_.item(r_.child(top, "activities"), a);
  }
  /// Obstacles and points drawn in site.dxf: id -> the entity, for messages.
  std::unordered_map<std::string, std::string> drawn_;
  std::unordered_map<std::string, std::string> drawn_points_;
};

}  // namespace sitesim::activities::detail
