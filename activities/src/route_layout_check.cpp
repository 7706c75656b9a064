// Equipment routes and fleet travel legs against every obstacle that can be
// present while they are driven (docs/scenario-format.md section 10). The
// paper's bodies move in free space (section II), and the activities that add
// and remove obstacles are known before the run: bounds on when each activity
// starts and finishes (least and greatest durations along the precedence
// graph), with the graph's order itself, tell when an obstacle can be there.
//
// What counts: the leg's centreline entering the obstacle's interior is an
// error; running along an edge is not, nor is the body's disk reaching over
// an edge. The paper's own case study (section IV) drives its truck, radius
// 7.5, 0.45 from the office: outlines and footprints are drawn apart, and the
// planner keeps workers clear of the bodies, not the bodies of the outlines.
//
// Timing: scripted equipment has fixed times, so a leg is cleared when the
// obstacle is provably absent over the whole stretch the leg can be driven
// (dwells counted as if taken before every leg); with `breakdowns` its
// repairs push the motion later, so each leg may be driven until `until`. A fleet drives only while
// one of its work activities runs; a leg is cleared for one of them when the
// obstacle is provably added after that activity finishes or removed before
// it starts (and not added again). Anything not provable counts as present.
#include "scenario_parser.h"

#include <algorithm>
#include <limits>
#include <map>
#include <unordered_map>

namespace sitesim::activities::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double least(const Distribution& d) {
  switch (d.kind) {
    case Distribution::Kind::fixed:
    case Distribution::Kind::uniform:
    case Distribution::Kind::triangular:
    case Distribution::Kind::pert:
      return d.a;
    default:
      return 0.0;  // exponential, normal (truncated at 0), lognormal
  }
}

double greatest(const Distribution& d) {
  switch (d.kind) {
    case Distribution::Kind::fixed:
      return d.a;
    case Distribution::Kind::uniform:
      return d.b;
    case Distribution::Kind::triangular:
    case Distribution::Kind::pert:
      return d.c;
    default:
      return kInf;
  }
}

/// An instant of the run: bounds on its time and, for an activity's start or
/// finish, which one (so that the precedence graph can order two of them).
struct When {
  double lo = 0.0, hi = kInf;
  int activity = -1;  ///< -1: a fixed time (scripted equipment)
  bool finish = false;
};

/// The schedule as far as it is known before the run.
class Timing {
 public:
  explicit Timing(const Scenario& sc) : sc_(sc) {
    const auto& acts = sc.activities;
    for (std::size_t i = 0; i < acts.size(); ++i) index_.emplace(acts[i].id, i);
    succ_.resize(acts.size());
    std::vector<int> indeg(acts.size(), 0);
    for (std::size_t i = 0; i < acts.size(); ++i)
      for (const auto& p : acts[i].after)
        if (auto it = index_.find(p.id); it != index_.end()) {
          succ_[it->second].push_back(i);
          ++indeg[i];
        }
    start_.assign(acts.size(), When{});
    finish_.assign(acts.size(), When{});
    std::map<std::string, int> fleet_users;
    for (const auto& a : acts)
      if (a.work) ++fleet_users[a.work->fleet];
    // Kahn's order; activities on a cycle (an error reported elsewhere) keep [0, inf].
    std::vector<std::size_t> ready;
    for (std::size_t i = 0; i < acts.size(); ++i)
      if (indeg[i] == 0) ready.push_back(i);
    while (!ready.empty()) {
      const std::size_t i = ready.back();
      ready.pop_back();
      const Activity& a = acts[i];
      double lo = 0.0, hi = 0.0;
      for (const auto& p : a.after) {
        const auto it = index_.find(p.id);  // an activity dropped for its errors is not there
        if (it == index_.end()) continue;
        const When& f = finish_[it->second];
        lo = std::max(lo, f.lo + p.lag);
        hi = std::max(hi, f.hi + p.lag);
      }
      // A work activity waits for its fleet while another activity holds it.
      if (a.work && fleet_users[a.work->fleet] > 1) hi = kInf;
      start_[i] = {lo, hi, static_cast<int>(i), false};
      finish_[i] = {a.duration ? lo + least(*a.duration) : lo,
                    a.duration ? hi + greatest(*a.duration) : kInf, static_cast<int>(i), true};
      for (std::size_t j : succ_[i])
        if (--indeg[j] == 0) ready.push_back(j);
    }
  }

  const When& start(std::size_t i) const { return start_[i]; }
  const When& finish(std::size_t i) const { return finish_[i]; }
  /// The run stops at the horizon: what cannot happen before it never happens.
  bool can_happen(const When& w) const { return w.lo <= sc_.run.horizon; }

  /// True when `a` provably happens no later than `b`.
  bool before(const When& a, const When& b) {
    if (a.hi <= b.lo) return true;
    if (a.activity < 0 || b.activity < 0) return false;
    if (a.activity == b.activity) return !a.finish || b.finish;
    // b's activity comes (transitively) after a's: b >= its start >= a's finish + lag >= a.
    return reaches(static_cast<std::size_t>(a.activity), static_cast<std::size_t>(b.activity));
  }

 private:
  bool reaches(std::size_t from, std::size_t to) {
    auto [it, fresh] = reach_.try_emplace(from);
    if (fresh) {
      it->second.assign(succ_.size(), false);
      std::vector<std::size_t> stack{from};
      while (!stack.empty()) {
        const std::size_t v = stack.back();
        stack.pop_back();
        for (std::size_t w : succ_[v])
          if (!it->second[w]) {
            it->second[w] = true;
            stack.push_back(w);
          }
      }
    }
    return it->second[to];
  }

  const Scenario& sc_;
  std::unordered_map<std::string, std::size_t> index_;
  std::vector<std::vector<std::size_t>> succ_;
  std::vector<When> start_, finish_;
  std::map<std::size_t, std::vector<bool>> reach_;  ///< successors of the sources asked about
};

/// When one obstacle is added and removed.
struct Changes {
  std::vector<When> adds, removes;
  std::vector<std::size_t> adders;  ///< activity indices, for messages
};

/// Time windows over which a leg can be driven: (from, to) pairs.
using Drives = std::vector<std::pair<When, When>>;

}  // namespace

void ScenarioParser::check_driven_routes() {
  if (driven_routes_.empty() || sc_.site.obstacles.empty()) return;
  Timing timing(sc_);
  std::vector<Changes> changes(sc_.site.obstacles.size());
  for (std::size_t i = 0; i < sc_.activities.size(); ++i) {
    const Activity& a = sc_.activities[i];
    for (auto [effect, at] :
         {std::pair{&a.layout, timing.start(i)}, std::pair{&a.on_finish, timing.finish(i)}}) {
      if (!timing.can_happen(at)) continue;
      for (const auto& id : effect->add)
        if (auto it = obstacle_index_.find(id); it != obstacle_index_.end()) {
          changes[it->second].adds.push_back(at);
          changes[it->second].adders.push_back(i);
        }
      for (const auto& id : effect->remove)
        if (auto it = obstacle_index_.find(id); it != obstacle_index_.end())
          changes[it->second].removes.push_back(at);
    }
  }
  // Can obstacle k be present at some instant of [from, to]?
  auto may_be_present = [&](std::size_t k, const When& from, const When& to) {
    const Changes& c = changes[k];
    const bool late = std::all_of(c.adds.begin(), c.adds.end(),
                                  [&](const When& a) { return timing.before(to, a); });
    if (!sc_.site.obstacles[k].initially_present && late) return false;
    for (const When& r : c.removes) {
      if (!timing.before(r, from)) continue;
      // Gone before the drive, unless an add may come after this removal.
      if (std::all_of(c.adds.begin(), c.adds.end(),
                      [&](const When& a) { return timing.before(a, r) || timing.before(to, a); }))
        return false;
    }
    return true;
  };
  auto ever_present = [&](std::size_t k) {
    return sc_.site.obstacles[k].initially_present || !changes[k].adds.empty();
  };
  auto how_present = [&](std::size_t k) -> std::string {
    const Obstacle& o = sc_.site.obstacles[k];
    std::string out = "obstacle '" + o.id + "' (site.obstacles[" + std::to_string(k) + "]";
    if (o.mark.line > 0)
      out +=
          " at line " + std::to_string(o.mark.line) + ", column " + std::to_string(o.mark.column);
    out += ")";
    if (o.initially_present) return out + ", present from the start,";
    const Activity& a = sc_.activities[changes[k].adders.front()];
    out += ", which activity '" + a.id + "'";
    if (a.mark.line > 0)
      out += " (line " + std::to_string(a.mark.line) + ", column " + std::to_string(a.mark.column) +
             ")";
    return out + " adds,";
  };

  for (const DrivenRoute& d : driven_routes_) {
    std::vector<Drives> per_leg(d.points.size() > 0 ? d.points.size() - 1 : 0);
    // Legs (from, to, its drives, where to report, what to call it).
    struct Leg {
      Vec2 a, b;
      std::size_t drives;  ///< index into per_leg, or npos: the fleet's drives
      Field at;
      std::string name;
    };
    std::vector<Leg> legs;
    Drives fleet_drives;
    if (d.fleet == std::string::npos) {
      const Equipment& e = sc_.equipment[d.equipment];
      if (!(e.speed > 0.0)) continue;  // already an error
      const double end = e.until.value_or(kInf);
      double t = e.start;
      const bool repeats = e.pattern != Pattern::once;
      // Acceleration, turns and speed zones only make a leg end later than
      // at constant speed: its window then runs to the end (conservative).
      const bool slower =
          e.dynamics.accelerates() || e.dynamics.turn_rate > 0.0 || !sc_.site.zones.empty();
      for (std::size_t i = 0; i + 1 < d.points.size(); ++i) {
        const double drive = (d.points[i + 1] - d.points[i]).norm() / e.speed;
        // Repairs push the rest of a failing body's motion later, up to `until`.
        const double t0 = repeats ? e.start : t, t1 = repeats || e.breakdowns || slower
                                                          ? end
                                                          : std::min(end, t + e.dwell + drive);
        if (t0 < end) per_leg[i].push_back({When{t0, t0}, When{t1, t1}});
        t += e.dwell + drive;
      }
    } else {
      const Fleet& fl = sc_.fleets[d.fleet];
      for (std::size_t i = 0; i < sc_.activities.size(); ++i) {
        const Activity& a = sc_.activities[i];
        if (a.work && a.work->fleet == fl.id && timing.can_happen(timing.start(i)))
          fleet_drives.push_back({timing.start(i), timing.finish(i)});
      }
      // Not used by any activity: it never drives, but its route is checked
      // against the whole run so that a fleet put to work later is not trusted blindly.
      if (std::none_of(sc_.activities.begin(), sc_.activities.end(),
                       [&](const Activity& a) { return a.work && a.work->fleet == fl.id; }))
        fleet_drives.push_back({When{0.0, 0.0}, When{kInf, kInf}});
      // A unit not at the route's first point drives straight there first:
      // from start_at, or from the end of the travel step before (cyclically).
      // The travel step before this one in the cycle (wrapping: itself when it is the only one).
      std::optional<Vec2> before_step;
      for (std::size_t n = 1; n <= fl.cycle.size(); ++n) {
        const std::size_t s = (d.step + fl.cycle.size() - n) % fl.cycle.size();
        if (fl.cycle[s].kind == CycleStep::Kind::travel) {
          before_step = fl.cycle[s].route.back();
          break;
        }
      }
      const bool first_travel =
          std::none_of(fl.cycle.begin(), fl.cycle.begin() + static_cast<std::ptrdiff_t>(d.step),
                       [](const CycleStep& s) { return s.kind == CycleStep::Kind::travel; });
      const Field first = r_.item(d.route, 0);
      if (first_travel && fl.start_at != d.points.front())
        legs.push_back({fl.start_at, d.points.front(), std::string::npos, first,
                        "the drive from start_at to the route's first point"});
      if (before_step && *before_step != d.points.front() &&
          !(first_travel && *before_step == fl.start_at))
        legs.push_back(
            {*before_step, d.points.front(), std::string::npos, first,
             "the drive from the previous travel step's last point to the route's first point"});
    }
    // A step on site.roads drives lanes open when it starts, not its named
    // points' straight legs (docs/scenario-format.md "Roads").
    const bool on_roads =
        d.fleet != std::string::npos && !sc_.fleets[d.fleet].cycle[d.step].route_roads.empty();
    for (std::size_t i = 0; !on_roads && i + 1 < d.points.size(); ++i) {
      const std::size_t at =
          i + 1 < d.route.node.size() ? i : d.route.node.size() - 1;  // a loop's closing leg
      legs.push_back({d.points[i], d.points[i + 1],
                      d.fleet == std::string::npos ? i : std::string::npos, r_.item(d.route, at),
                      "leg " + std::to_string(i) + " of the route"});
    }
    for (const Leg& leg : legs) {
      const Drives& drives = leg.drives == std::string::npos ? fleet_drives : per_leg[leg.drives];
      if (drives.empty() || leg.a == leg.b) continue;
      const planning::Segment seg{leg.a, leg.b};
      for (const std::size_t k : obstacles_near(leg.a.cwiseMin(leg.b), leg.a.cwiseMax(leg.b))) {
        if (!ever_present(k) || sc_.site.obstacles[k].workers_only)
          continue;  // equipment may drive there
        const bool present = std::any_of(drives.begin(), drives.end(), [&](const auto& w) {
          return may_be_present(k, w.first, w.second);
        });
        if (!present) continue;
        if (obstacle_shape(k).crosses_interior(seg))
          r_.diags().error(
              leg.at.node, leg.at.path,
              leg.name + " crosses " + how_present(k) + " while the leg may be driven");
      }
    }
  }
}

}  // namespace sitesim::activities::detail
