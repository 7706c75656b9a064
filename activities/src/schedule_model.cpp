#include "schedule_model.h"

#include "calendar_motion.h"
#include "resource_queue.h"
#include "road_network.h"
#include "trip_layout.h"

#include "sitesim/activities/bodies.h"

#include "sitesim/activities/distribution_sample.h"

#include "sitesim/engine/random.h"
#include "sitesim/engine/resource.h"
#include "sitesim/engine/signal.h"
#include "sitesim/engine/simulation.h"
#include "sitesim/engine/trace.h"

#include <algorithm>
#include <map>
#include <memory>
#include <optional>

namespace sitesim::activities::detail {
namespace {

using engine::Process;

// Work of a fleet-driven activity: exactly `target` cycles are started and
// the activity finishes when the last of them ends (its last step).
struct WorkState {
  std::int64_t target = 0;
  std::int64_t started = 0;
  std::int64_t completed = 0;
  std::unique_ptr<engine::Signal> done;
};

struct Unit {
  Vec2 pos;
  std::optional<Vec2> heading;  // of its last travel (a driven fleet turns from it)
  planning::Trajectory trajectory;
  double busy = 0.0;        // s travelling, served or in delays (not queueing)
  double busy_until = 0.0;  // end of the step in progress (busy is counted ahead to it)
  std::unique_ptr<engine::RandomStream> rng;
  // Breakdowns only (the stream stays null without them):
  std::unique_ptr<engine::RandomStream> failures;  // own stream: `every` and `repair` draws
  double to_failure = 0.0;                         // operating time left before the next failure
  std::int64_t breakdowns = 0;
  double repair_time = 0.0;  // counted ahead to repair_until
  double repair_until = 0.0;
  std::size_t repair_activity = 0;  // the activity whose work the last repair interrupted
};

struct FleetState {
  std::vector<Unit> units;
  std::int64_t cycles = 0;
  double active = 0.0;                     // s the fleet spent working for activities
  std::optional<double> working_since;     // start of the activity using it now
  std::unique_ptr<engine::Resource> lock;  // one activity at a time uses the fleet
  std::int64_t lane_waiting = 0;           // units waiting now for a lane route to open
};

class ScheduleModel {
 public:
  ScheduleModel(const Scenario& sc, std::uint64_t seed, int rep)
      : sc_(sc), seed_(seed), rep_(rep), zones_(speed_zones(sc.site)) {
    for (const auto& r : sc.resources) {
      resources_[r.id] = std::make_unique<engine::Resource>(sim_, static_cast<int>(r.capacity));
      if (r.place) lines_[r.id] = std::make_unique<QueueLine>(*r.place, line_calendar(r.id));
    }
    away_ = away_from(sc.site.boundary);
    if (!sc.site.roads.points.empty()) roads_.emplace(sc.site);
    layout_changed_ = std::make_unique<engine::Signal>(sim_);
    for (const auto& f : sc.fleets) {
      FleetState fs;
      fs.lock = std::make_unique<engine::Resource>(sim_, 1);
      for (std::int64_t u = 0; u < f.count; ++u) {
        Unit unit;
        unit.pos = f.start_at;
        unit.trajectory.knots.push_back({0.0, f.start_at});
        unit.rng = std::make_unique<engine::RandomStream>(engine::make_stream(
            seed, static_cast<std::uint64_t>(rep), "fleet/" + f.id + "/" + std::to_string(u)));
        if (f.breakdowns) {
          unit.failures = std::make_unique<engine::RandomStream>(
              engine::make_stream(seed, static_cast<std::uint64_t>(rep),
                                  "breakdowns/" + f.id + "/" + std::to_string(u)));
          unit.to_failure = sample(*unit.failures, f.breakdowns->every);
        }
        fs.units.push_back(std::move(unit));
      }
      fleets_.push_back(std::move(fs));
    }
    for (std::size_t i = 0; i < sc.activities.size(); ++i) {
      finished_.push_back(std::make_unique<engine::Signal>(sim_));
      records_.push_back({sc.activities[i].id, 0.0, 0.0, 0, 0.0, false, false});
    }
    present_.assign(sc.site.obstacles.size(), false);
    for (std::size_t i = 0; i < sc.site.obstacles.size(); ++i)
      present_[i] = sc.site.obstacles[i].initially_present;
    record_epoch();
  }

  ScheduleOutcome run(bool trace) {
    engine::TraceRecorder recorder;
    if (trace) sim_.set_trace(&recorder);
    for (std::size_t i = 0; i < sc_.activities.size(); ++i)
      sim_.start(activity(i), "activity:" + sc_.activities[i].id);
    // Stop at the horizon, or as soon as the last activity finishes, so that
    // time-averages (resource utilisation) cover [0, makespan].
    sim_.schedule_at(
        sc_.run.horizon, [this] { stopped_ = true; }, engine::kNormalPriority, "horizon");
    stopped_ = sc_.activities.empty();
    while (!stopped_ && sim_.step()) {}
    return outcome(recorder.take_records());
  }

 private:
  Process activity(std::size_t i) {
    const Activity& a = sc_.activities[i];
    double ready = 0.0;
    for (const auto& p : a.after) {
      const std::size_t j = index_of(p.id);
      co_await finished_[j]->wait();
      ready = std::max(ready, records_[j].finish + p.lag);
    }
    if (ready > sim_.now()) co_await sim_.timeout(ready - sim_.now());
    if (a.work) {
      FleetState& fleet = fleets_[fleet_index(a.work->fleet)];
      co_await fleet.lock->request();
    }
    // A calendar activity starts with the next shift (docs/scenario-format.md, Calendar).
    if (const WorkingCalendar* cal = calendar(a.on_calendar); cal && !cal->is_working(sim_.now()))
      co_await sim_.timeout(cal->next_working(sim_.now()) - sim_.now());
    records_[i].start = sim_.now();
    records_[i].started = true;
    apply(a.layout);
    if (a.duration) {
      auto rng = engine::make_stream(seed_, static_cast<std::uint64_t>(rep_), "activity/" + a.id);
      co_await sim_.timeout(elapsed(calendar(a.on_calendar), sample(rng, *a.duration)));
    } else {
      co_await start_work(i, *a.work).wait();
    }
    records_[i].finish = sim_.now();
    records_[i].finished = true;
    apply(a.on_finish);
    finished_[i]->fire();
    if (++finished_count_ == sc_.activities.size()) stopped_ = true;
  }

  // Starts the fleet's units on the activity's work; the signal fires when
  // the last cycle ends.
  engine::Signal& start_work(std::size_t i, const Work& w) {
    const std::size_t f = fleet_index(w.fleet);
    auto state = std::make_unique<WorkState>();
    state->target = w.cycles;
    state->done = std::make_unique<engine::Signal>(sim_);
    WorkState* ws = state.get();
    work_.push_back(std::move(state));
    fleets_[f].working_since = sim_.now();
    for (std::size_t u = 0; u < fleets_[f].units.size(); ++u) {
      const std::string name = sc_.fleets[f].id + "#" + std::to_string(u + 1);
      if (sc_.fleets[f].breakdowns)
        sim_.start(failing_unit_cycles(f, u, ws, i), name);
      else
        sim_.start(unit_cycles(f, u, ws, i), name);
    }
    return *ws->done;
  }

  // A cycle ended: counts it and ends the activity's work after the last one.
  void cycle_done(std::size_t f, WorkState* ws, std::size_t activity_index) {
    ++ws->completed;
    ++fleets_[f].cycles;
    ++records_[activity_index].cycles;
    if (ws->completed != ws->target) return;
    fleets_[f].active += worked(f, records_[activity_index].start, sim_.now());
    fleets_[f].working_since.reset();
    fleets_[f].lock->release();
    ws->done->fire();
  }

  // One stretch of a travel step: `dt` s to reach `to` (standing while it
  // turns in place: `to` is where it is).
  struct Move {
    double dt;
    Vec2 to;
    bool reverse = false;  ///< driven backwards (a `reverse:` step's legs)
  };

  // A travel step's stretches from where the unit is. A unit that is not at
  // the route's first point drives straight there first. Constant speed: one
  // stretch per leg. A driven fleet (accel, turn_rate or speed zones) goes
  // from rest to rest by drive_run, stopping to turn at the step's start and
  // where its heading changes when it has a turn rate (docs/spacetime.md,
  // "Accelerating bodies"). A `reverse:` step drives its route's legs
  // backwards (the unit facing away from its motion), the drive to its first
  // point forwards; a driven unit stops between the two.
  // `route` is the step's route, or its lane route on site.roads.
  std::vector<Move> travel_moves(Unit& unit, const CycleStep& step, const std::vector<Vec2>& route,
                                 const Fleet& fleet) const {
    const double speed = step.speed.value_or(fleet.speed);
    std::vector<Move> out;
    const std::size_t first = unit.pos == route.front() ? 1 : 0;
    if (!fleet.dynamics.accelerates() && !(fleet.dynamics.turn_rate > 0.0) && zones_.empty()) {
      Vec2 at = unit.pos;
      for (std::size_t k = first; k < route.size(); ++k) {
        out.push_back({(route[k] - at).norm() / speed, route[k], step.reverse && k > 0});
        at = route[k];
      }
      return out;
    }
    std::vector<Vec2> run{unit.pos};
    bool back = false;  // the run's legs are driven backwards
    double t = 0.0;
    auto drive = [&]() {
      for (const planning::Knot& k :
           planning::drive_run(planning::speed_spans(run, speed, zones_), fleet.dynamics, t)) {
        out.push_back({k.t - t, k.p, back});
        t = k.t;
      }
      run.assign(1, run.back());
    };
    for (std::size_t k = first; k < route.size(); ++k) {
      const Vec2 leg = route[k] - run.back();
      if (leg.norm() <= 1e-12) continue;
      const bool reverse = step.reverse && k > 0;
      if (reverse != back && run.size() > 1)
        drive();  // it stops to change between forwards and backwards
      back = reverse;
      const Vec2 facing = reverse ? Vec2(-leg.normalized()) : Vec2(leg.normalized());
      const double turn =
          unit.heading ? planning::turn_seconds(*unit.heading, facing, fleet.dynamics.turn_rate)
                       : 0.0;
      if (turn > 0.0) {
        if (run.size() > 1) drive();
        out.push_back({turn, run.back()});
        t += turn;
      }
      unit.heading = facing;
      run.push_back(route[k]);
    }
    if (run.size() > 1) drive();
    return out;
  }

  // The shortest lane route of a step on site.roads through its road points
  // in the layout present now, or none while a pair has no open lane route.
  std::optional<std::vector<Vec2>> lane_route(const CycleStep& step) const {
    std::vector<Vec2> out{step.route.front()};
    for (std::size_t k = 0; k + 1 < step.route_roads.size(); ++k) {
      auto r = roads_->route(step.route_roads[k], step.route_roads[k + 1], present_);
      if (!r) return std::nullopt;
      for (std::size_t i = 1; i < r->size(); ++i) out.push_back(roads_->at((*r)[i]));
    }
    if (out.size() == 1) out.push_back(out.front());  // from a road point to itself
    return out;
  }

  // How long driving `run` seconds from unit.pos to `to` takes: `run`, or on
  // the fleet's working calendar until the drive's end in working time
  // (mid-leg at a shift's end it stands where it is until the next one; the
  // standing knots are added and busy_until is that end).
  double drive_wait(Unit& unit, const Fleet& fleet, const Vec2& to, double run, bool reverse) {
    const WorkingCalendar* cal = calendar(fleet.on_calendar);
    if (!cal) return run;
    unit.busy_until =
        working_leg(*cal, sim_.now(), unit.pos, to, run, unit.trajectory.knots, reverse);
    return unit.busy_until - sim_.now();
  }

  Process unit_cycles(std::size_t f, std::size_t u, WorkState* ws, std::size_t activity_index) {
    const Fleet& fleet = sc_.fleets[f];
    Unit& unit = fleets_[f].units[u];
    std::optional<std::vector<Vec2>> lanes;
    while (ws->started < ws->target) {
      ++ws->started;
      for (const CycleStep& step : fleet.cycle) {
        if (step.kind == CycleStep::Kind::travel) {
          // On site.roads the unit stands where it is until a layout change
          // opens a lane route (docs/scenario-format.md "Roads").
          while (!step.route_roads.empty() && !(lanes = lane_route(step))) {
            ++fleets_[f].lane_waiting;
            co_await layout_changed_->wait();
            --fleets_[f].lane_waiting;
          }
          for (const Move& mv :
               travel_moves(unit, step, step.route_roads.empty() ? step.route : *lanes, fleet)) {
            const Vec2 target = mv.to;
            const double dt = mv.dt;
            if (dt <= 0.0) continue;
            add_knot(unit, sim_.now(), unit.pos);
            unit.trajectory.knots.back().reverse = mv.reverse;
            unit.busy += dt;
            unit.busy_until = sim_.now() + dt;
            co_await sim_.timeout(drive_wait(unit, fleet, target, dt, mv.reverse));
            unit.pos = target;
            add_knot(unit, sim_.now(), target);
          }
          continue;
        }
        if (step.kind == CycleStep::Kind::offsite) {
          // Off the site, the step's duration still counts in working time.
          const double d = sample(*unit.rng, step.duration);
          const double wait = elapsed(calendar(fleet.on_calendar), d);
          go_offsite(unit, wait);
          unit.busy += d;
          unit.busy_until = sim_.now() + wait;
          co_await sim_.timeout(wait);
          continue;
        }
        engine::Resource* r =
            step.kind == CycleStep::Kind::use ? resources_.at(step.resource).get() : nullptr;
        QueueLine* line = r ? queue_line(step.resource) : nullptr;
        if (line) line->join(unit.trajectory, unit.pos, fleet.speed, sim_.now());
        if (r) co_await r->request();
        if (line) {
          // Granted: the unit is the head of the line; it is served once it has driven up to the place.
          if (line->head_ready() > sim_.now())
            co_await sim_.timeout(line->head_ready() - sim_.now());
          unit.pos = unit.trajectory.knots.back().p;
        }
        const double d = sample(*unit.rng, step.duration);
        unit.busy += d;
        const double wait = elapsed(calendar(fleet.on_calendar), d);
        if (r) note_service(step.resource, wait, calendar(fleet.on_calendar));
        unit.busy_until = sim_.now() + wait;
        co_await sim_.timeout(wait);
        if (line) line->leave(sim_.now(), fleet.speed);
        if (r) r->release();
      }
      cycle_done(f, ws, activity_index);
    }
  }

  // unit_cycles for a fleet with breakdowns (kept apart so that runs without
  // them keep their hot path): every operating stretch ends at the failure
  // instant at the latest; a failure falls due there and happens when the
  // unit next operates (at once within a step, before it queues for a
  // resource). The unit stands for the repair where it is, then goes on with
  // what is left of the step. A failure in service releases the resource; the
  // unit queues again for the rest of its service.
  Process failing_unit_cycles(std::size_t f, std::size_t u, WorkState* ws,
                              std::size_t activity_index) {
    const Fleet& fleet = sc_.fleets[f];
    Unit& unit = fleets_[f].units[u];
    std::optional<std::vector<Vec2>> lanes;
    while (ws->started < ws->target) {
      ++ws->started;
      for (const CycleStep& step : fleet.cycle) {
        if (step.kind == CycleStep::Kind::travel) {
          // On site.roads the unit stands where it is until a layout change
          // opens a lane route (docs/scenario-format.md "Roads").
          while (!step.route_roads.empty() && !(lanes = lane_route(step))) {
            ++fleets_[f].lane_waiting;
            co_await layout_changed_->wait();
            --fleets_[f].lane_waiting;
          }
          // A failure stops a driven unit at once where it is; the rest of
          // its motion resumes after the repair (as scripted equipment's).
          for (const Move& mv :
               travel_moves(unit, step, step.route_roads.empty() ? step.route : *lanes, fleet)) {
            const Vec2 from = unit.pos, target = mv.to;
            const double dt = mv.dt;
            for (double left = dt; left > 0.0;) {
              if (unit.to_failure <= 0.0) {
                co_await sim_.timeout(begin_repair(unit, fleet, activity_index));
                add_knot(unit, sim_.now(), unit.pos);
              }
              add_knot(unit, sim_.now(), unit.pos);
              unit.trajectory.knots.back().reverse = mv.reverse;
              const double run = operate(unit, left);
              const double rest = left - run;  // exactly 0 after the last stretch
              const Vec2 to =
                  rest > 0.0 ? Vec2(from + (target - from) * ((dt - rest) / dt)) : target;
              co_await sim_.timeout(drive_wait(unit, fleet, to, run, mv.reverse));
              left = rest;
              unit.pos = to;
              add_knot(unit, sim_.now(), unit.pos);
            }
          }
          continue;
        }
        engine::Resource* r =
            step.kind == CycleStep::Kind::use ? resources_.at(step.resource).get() : nullptr;
        double left = sample(*unit.rng, step.duration);
        // Off the site for the whole step, repairs in it included (they happen away).
        const Vec2 gate = unit.pos;
        if (step.kind == CycleStep::Kind::offsite) {
          add_knot(unit, sim_.now(), gate);
          unit.pos = away_;
          add_knot(unit, sim_.now(), away_);
        }
        do {
          if (unit.to_failure <= 0.0) {
            co_await sim_.timeout(begin_repair(unit, fleet, activity_index));
            add_knot(unit, sim_.now(), unit.pos);
          }
          if (r) co_await r->request();
          const double run = operate(unit, left);
          const double wait = elapsed(calendar(fleet.on_calendar), run);
          if (r) note_service(step.resource, wait, calendar(fleet.on_calendar));
          unit.busy_until = sim_.now() + wait;
          co_await sim_.timeout(wait);
          left -= run;
          if (r) r->release();
        } while (left > 0.0);
        if (step.kind == CycleStep::Kind::offsite) {
          add_knot(unit, sim_.now(), away_);
          unit.pos = gate;
          add_knot(unit, sim_.now(), gate);
        }
      }
      cycle_done(f, ws, activity_index);
    }
  }

  // A service of a resource that drives a machine (a loader: one swing
  // cycle per bucket) from now for d s.
  // On a calendar (`cal`) only its working stretches: the machine stands
  // outside working time like the unit it serves.
  void note_service(const std::string& resource, double d, const WorkingCalendar* cal) {
    for (const MachineEntry& m : sc_.machines) {
      if (m.loader != resource) continue;
      auto& out = services_[resource];
      const double end = sim_.now() + d;
      if (!cal) {
        out.emplace_back(sim_.now(), end);
        continue;
      }
      for (double t = cal->next_working(sim_.now()); t < end; t = cal->next_working(t)) {
        const double e = std::min(cal->span_end(t), end);
        out.emplace_back(t, e);
        t = e;
      }
    }
  }

  // Books an operating stretch of at most `left` that ends at the next
  // failure; returns its length.
  double operate(Unit& unit, double left) const {
    const double run = std::min(left, unit.to_failure);
    unit.to_failure -= run;
    unit.busy += run;
    unit.busy_until = sim_.now() + run;
    return run;
  }

  // A failure now: books the repair (the unit stands where it is: a knot
  // now and one at its end), draws the next time to failure and returns the
  // repair's duration.
  double begin_repair(Unit& unit, const Fleet& fleet, std::size_t activity_index) {
    const double repair = sample(*unit.failures, fleet.breakdowns->repair);
    add_knot(unit, sim_.now(), unit.pos);
    ++unit.breakdowns;
    unit.repair_time += repair;
    const double wait = elapsed(calendar(fleet.on_calendar), repair);
    unit.repair_until = sim_.now() + wait;
    unit.repair_activity = activity_index;
    records_[activity_index].down_time += repair;
    unit.to_failure = sample(*unit.failures, fleet.breakdowns->every);
    return wait;
  }

  // The site calendar when `on` (the entry did not opt out), else null.
  const WorkingCalendar* calendar(bool on) const {
    return on && sc_.calendar ? &*sc_.calendar : nullptr;
  }
  // Elapsed seconds from now that `work` seconds of working time take.
  double elapsed(const WorkingCalendar* cal, double work) const {
    return cal ? cal->add_working(sim_.now(), work) - sim_.now() : work;
  }
  // Seconds of fleet f's clock in [a, b]: working seconds on a calendar.
  double worked(std::size_t f, double a, double b) const {
    const WorkingCalendar* cal = calendar(sc_.fleets[f].on_calendar);
    return cal ? cal->working_between(a, b) : b - a;
  }

  // An off-site leg of d s from now: the unit jumps to the point away from
  // the site (no body on it, docs/runner.md) and back where it left.
  void go_offsite(Unit& unit, double d) const {
    const double t = sim_.now();
    add_knot(unit, t, unit.pos);
    add_knot(unit, t, away_);
    add_knot(unit, t + d, away_);
    add_knot(unit, t + d, unit.pos);
  }

  // A queue line drives on the site calendar when every fleet that queues
  // in it follows the calendar; with a fleet on `calendar: none` among them
  // the line keeps elapsed time (docs/scenario-format.md section 9.7).
  const WorkingCalendar* line_calendar(const std::string& resource) const {
    if (!sc_.calendar) return nullptr;
    for (const Fleet& f : sc_.fleets)
      for (const CycleStep& step : f.cycle)
        if (step.kind == CycleStep::Kind::use && step.resource == resource && !f.on_calendar)
          return nullptr;
    return &*sc_.calendar;
  }

  QueueLine* queue_line(const std::string& resource) const {
    const auto it = lines_.find(resource);
    return it == lines_.end() ? nullptr : it->second.get();
  }

  static void add_knot(Unit& unit, double t, const Vec2& p) {
    auto& k = unit.trajectory.knots;
    if (!k.empty() && k.back().t == t && k.back().p == p) return;
    k.push_back({t, p});
  }

  void apply(const LayoutEffect& e) {
    if (e.empty()) return;
    for (const auto& id : e.add)
      present_[static_cast<std::size_t>(sc_.site.obstacle_index(id))] = true;
    for (const auto& id : e.remove)
      present_[static_cast<std::size_t>(sc_.site.obstacle_index(id))] = false;
    record_epoch();
    layout_changed_->pulse();  // units waiting for a lane route look again
  }

  void record_epoch() {
    LayoutEpoch e{sim_.now(), {}};
    for (std::size_t i = 0; i < present_.size(); ++i)
      if (present_[i]) e.present.push_back(static_cast<int>(i));
    // Changes at one instant collapse into one epoch; an unchanged set is no new epoch.
    if (!epochs_.empty() && epochs_.back().start == e.start) epochs_.pop_back();
    if (!epochs_.empty() && epochs_.back().present == e.present) return;
    epochs_.push_back(std::move(e));
  }

  // What a step or repair ending at `until` still had to do at the horizon,
  // on the clock of fleet `fs` (working seconds on a calendar).
  double remaining(const FleetState& fs, double until) const {
    const auto f = static_cast<std::size_t>(&fs - fleets_.data());
    return worked(f, std::min(until, sim_.now()), until);
  }

  ScheduleOutcome outcome(std::vector<engine::TraceRecord> trace) {
    ScheduleOutcome out;
    out.finished =
        std::all_of(finished_.begin(), finished_.end(), [](const auto& s) { return s->fired(); });
    double makespan = 0.0;
    for (const auto& r : records_) makespan = std::max(makespan, r.finish);
    out.makespan = out.finished ? makespan : sc_.run.horizon;
    out.activities = records_;
    // A repair still running at the horizon counts up to it.
    for (const FleetState& fs : fleets_)
      for (const Unit& u : fs.units)
        out.activities[u.repair_activity].down_time -= remaining(fs, u.repair_until);
    out.epochs = epochs_;
    for (std::size_t f = 0; f < sc_.fleets.size(); ++f) out.fleets.push_back(fleet_record(f, out));
    for (const auto& r : sc_.resources) {
      const engine::Resource& res = *resources_.at(r.id);
      out.resources.push_back(
          {r.id, res.utilisation(), res.mean_queue_length(), res.mean_wait(), res.grants()});
    }
    out.trace = std::move(trace);
    for (const Fleet& f : sc_.fleets)
      for (const CycleStep& s : f.cycle)
        if (s.kind == CycleStep::Kind::offsite) out.offsite_point = away_;
    out.services = std::move(services_);
    return out;
  }

  // A fleet's figures up to now (the horizon when it cut the run): a step in
  // progress counts as busy only up to now, and the activity still using the
  // fleet as worked time up to now.
  FleetRecord fleet_record(std::size_t f, ScheduleOutcome& out) const {
    const FleetState& fs = fleets_[f];
    FleetRecord fr{sc_.fleets[f].id, sc_.fleets[f].count, fs.cycles, 0.0, 0.0};
    fr.breaks_down = sc_.fleets[f].breakdowns.has_value();
    fr.lane_waiting = fs.lane_waiting;
    double busy = 0.0;
    for (std::size_t u = 0; u < fs.units.size(); ++u) {
      busy += fs.units[u].busy - remaining(fs, fs.units[u].busy_until);
      fr.breakdowns += fs.units[u].breakdowns;
      fr.repair_time += fs.units[u].repair_time - remaining(fs, fs.units[u].repair_until);
      out.units.push_back({sc_.fleets[f].id + "#" + std::to_string(u + 1), sc_.fleets[f].radius,
                           fs.units[u].trajectory, sc_.fleets[f].footprint});
      planning::set_drive_allowances(out.units.back(), sc_.fleets[f].dynamics);
      out.units.back().reversing_zone = sc_.fleets[f].reversing_zone;
    }
    const double active =
        fs.active + (fs.working_since ? worked(f, *fs.working_since, sim_.now()) : 0.0);
    fr.worked = active;
    const double denom = static_cast<double>(fr.count) * active;
    fr.utilization = denom > 0.0 ? std::min(1.0, busy / denom) : 0.0;
    return fr;
  }

  std::size_t index_of(const std::string& id) const {
    for (std::size_t j = 0; j < sc_.activities.size(); ++j)
      if (sc_.activities[j].id == id) return j;
    return 0;  // the loader guarantees the id exists
  }
  std::size_t fleet_index(const std::string& id) const {
    for (std::size_t j = 0; j < sc_.fleets.size(); ++j)
      if (sc_.fleets[j].id == id) return j;
    return 0;
  }

  const Scenario& sc_;
  std::uint64_t seed_;
  int rep_;
  std::vector<planning::SpeedZone> zones_;  // the site's speed-limit zones
  std::optional<RoadNetwork> roads_;        // site.roads, when it has points
  engine::Simulation sim_;
  std::unique_ptr<engine::Signal> layout_changed_;  // pulsed at every layout change
  std::map<std::string, std::unique_ptr<engine::Resource>> resources_;
  std::map<std::string, std::unique_ptr<QueueLine>> lines_;  // resources with a place
  Vec2 away_{0.0, 0.0};  // where off-site units are (outside the site, see trip_layout.h)
  std::vector<FleetState> fleets_;
  std::vector<std::unique_ptr<engine::Signal>> finished_;
  std::vector<std::unique_ptr<WorkState>> work_;
  std::vector<ActivityRecord> records_;
  std::vector<bool> present_;
  std::vector<LayoutEpoch> epochs_;
  std::map<std::string, std::vector<std::pair<double, double>>> services_;
  std::size_t finished_count_ = 0;
  bool stopped_ = false;
};

}  // namespace

ScheduleOutcome simulate_schedule(const Scenario& scenario, std::uint64_t seed, int replication,
                                  bool trace) {
  return ScheduleModel(scenario, seed, replication).run(trace);
}

}  // namespace sitesim::activities::detail
