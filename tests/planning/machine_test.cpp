// Articulated machines (docs/spacetime.md, "Articulated machines"): the
// slices are certified against the machine's own kinematics written again
// here, plans reported safe are checked by FCL distance sampled every 0.01 s
// on 500 seeded instances, and a worker standing in the swing circle gets
// the closed-form time at which the boom reaches it.
#include "sitesim/planning/machine.h"
#include "sitesim/planning/safety.h"
#include "sitesim/planning/trajectory_window.h"
#include "sitesim/planning/velocity_plan.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <random>

namespace sitesim::planning {
namespace {

constexpr double kPi = 3.14159265358979323846;

double uniform(std::mt19937_64& g, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(g);
}

/// The oracle's pose of a part: centre, heading angle, half-extents, radius.
struct TruePose {
  Vec2 c;
  double angle, ha, hb, radius;
};

/// The excavator's house angle at t by the format's rule (cycles back to back from `start`).
double excavator_angle(const ExcavatorSpec& e, double start, double t) {
  const double swing = std::abs(e.dump - e.dig) / e.swing_rate;
  const double period = 2.0 * swing + e.dwell_dump + e.dwell_dig;
  if (t < start) return e.dig;
  const double tau = std::fmod(t - start, period);
  if (tau < swing) return e.dig + (e.dump - e.dig) * tau / swing;
  if (tau < swing + e.dwell_dump) return e.dump;
  if (tau < 2.0 * swing + e.dwell_dump)
    return e.dump + (e.dig - e.dump) * (tau - swing - e.dwell_dump) / swing;
  return e.dig;
}

std::optional<TruePose> excavator_part(const ExcavatorSpec& e, double start, MachinePart part,
                                       double t) {
  const double a = excavator_angle(e, start, t);
  const Vec2 h(std::cos(a), std::sin(a));
  if (part == MachinePart::boom)
    return TruePose{e.base + h * (e.reach / 2), a, e.reach / 2, e.boom_width / 2, 0.0};
  return TruePose{e.base - h * (e.tail_radius / 2), a, e.tail_radius / 2, e.house_width / 2, 0.0};
}

/// The crane's load by the format's rule: lifted from pick after dwell_pick,
/// slewing the smaller way and trolleying at once, each stopping on arrival.
std::optional<TruePose> crane_part(const CraneSpec& c, double start, MachinePart part, double t) {
  const Vec2 p = c.pick - c.mast, q = c.place - c.mast;
  const double ap = std::atan2(p.y(), p.x());
  double turn = std::atan2(q.y(), q.x()) - ap;
  while (turn > kPi) turn -= 2 * kPi;
  while (turn < -kPi) turn += 2 * kPi;
  const double ta = std::abs(turn) / c.slew_rate,
               tr = std::abs(q.norm() - p.norm()) / c.trolley_speed;
  const double travel = std::max(ta, tr), period = c.dwell_pick + 2 * travel + c.dwell_place;
  if (t < start) return std::nullopt;
  const double tau = std::fmod(t - start, period) - c.dwell_pick;
  if (tau < 0.0 || tau >= travel) return std::nullopt;
  const double a = ap + turn * (ta > 0 ? std::min(1.0, tau / ta) : 1.0);
  const double r = p.norm() + (q.norm() - p.norm()) * (tr > 0 ? std::min(1.0, tau / tr) : 1.0);
  const Vec2 centre = c.mast + Vec2(std::cos(a), std::sin(a)) * r;
  if (part == MachinePart::drop_zone) return TruePose{centre, a, 0, 0, c.drop_radius};
  if (c.load_length > 0) return TruePose{centre, a, c.load_length / 2, c.load_width / 2, 0.0};
  return TruePose{centre, a, 0, 0, c.load_radius};
}

/// FCL's distance from point p to the part (0 inside).
double fcl_distance(const TruePose& pose, const Vec2& p) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = fcl::Vector3d(pose.c.x(), pose.c.y(), 0.0);
  tf.linear() = fcl::AngleAxisd(pose.angle, fcl::Vector3d::UnitZ()).toRotationMatrix();
  std::shared_ptr<fcl::CollisionGeometryd> g;
  if (pose.radius > 0)
    g = std::make_shared<fcl::Cylinderd>(pose.radius, 1.0);
  else
    g = std::make_shared<fcl::Boxd>(2 * pose.ha, 2 * pose.hb, 1.0);
  fcl::CollisionObjectd part(g, tf);
  fcl::Transform3d tp = fcl::Transform3d::Identity();
  tp.translation() = fcl::Vector3d(p.x(), p.y(), 0.0);
  fcl::CollisionObjectd point(std::make_shared<fcl::Sphered>(1e-9), tp);
  fcl::DistanceRequestd req;
  req.gjk_solver_type = fcl::GJKSolverType::GST_INDEP;  // exact; libccd's GJK is off by decimetres
  fcl::DistanceResultd res;
  fcl::distance(&part, &point, req, res);
  return std::max(0.0, res.min_distance);
}

struct Instance {
  std::shared_ptr<Machine> machine;
  ExcavatorSpec ex;
  CraneSpec cr;
  bool crane = false;
  double start = 0.0;
  std::optional<TruePose> truth(MachinePart part, double t) const {
    return crane ? crane_part(cr, start, part, t) : excavator_part(ex, start, part, t);
  }
};

Instance random_machine(std::mt19937_64& g) {
  Instance in;
  in.start = uniform(g, 0.0, 10.0);
  const double bound = uniform(g, 0.05, 0.5);
  if (g() % 5 < 3) {
    ExcavatorSpec& e = in.ex;
    e.base = Vec2(uniform(g, -5, 5), uniform(g, -5, 5));
    e.dig = uniform(g, -kPi, kPi);
    e.dump = e.dig + (g() % 2 ? 1 : -1) * uniform(g, 0.3, 2.5);
    e.swing_rate = uniform(g, 0.2, 1.0);
    e.dwell_dig = uniform(g, 0.0, 8.0);
    e.dwell_dump = uniform(g, 0.0, 4.0);
    e.tail_radius = uniform(g, 1.5, 4.0);
    e.house_width = uniform(g, 2.0, 3.5);
    e.reach = uniform(g, 4.0, 10.0);
    e.boom_width = uniform(g, 0.5, 1.5);
    in.machine = std::make_shared<Machine>(e, CycleSchedule{in.start, std::nullopt, {}}, bound);
  } else {
    CraneSpec& c = in.cr;
    in.crane = true;
    c.mast = Vec2(uniform(g, -5, 5), uniform(g, -5, 5));
    c.jib = uniform(g, 15.0, 30.0);
    const double a = uniform(g, -kPi, kPi), b = a + uniform(g, -3.0, 3.0);
    c.pick = c.mast + Vec2(std::cos(a), std::sin(a)) * uniform(g, 3.0, c.jib);
    c.place = c.mast + Vec2(std::cos(b), std::sin(b)) * uniform(g, 3.0, c.jib);
    c.slew_rate = uniform(g, 0.05, 0.3);
    c.trolley_speed = uniform(g, 0.3, 1.5);
    c.dwell_pick = uniform(g, 0.0, 10.0);
    c.dwell_place = uniform(g, 0.0, 10.0);
    if (g() % 2) {
      c.load_length = uniform(g, 1.0, 6.0), c.load_width = uniform(g, 0.5, 3.0);
    } else {
      c.load_radius = uniform(g, 0.5, 2.0);
    }
    c.drop_radius = uniform(g, 2.0, 5.0);
    in.machine = std::make_shared<Machine>(c, CycleSchedule{in.start, std::nullopt, {}}, bound);
  }
  return in;
}

// Every point of the part stays within the slice's grow of its translating
// stand-in at the same instant: checked on the true part's corners (boxes:
// convex, so the whole rectangle follows) and centre (disks), 25 samples per
// slice.
TEST(MachineSlices, CoverTheTrueMotion) {
  std::mt19937_64 g(20261222);
  std::size_t moving = 0;
  for (int n = 0; n < 300; ++n) {
    const Instance in = random_machine(g);
    const double t0 = uniform(g, 0.0, 20.0), t1 = t0 + uniform(g, 5.0, 60.0);
    for (MachinePart part : in.machine->parts()) {
      const auto slices = in.machine->slices(part, t0, t1);
      for (std::size_t i = 0; i < slices.size(); ++i) {
        const PartSlice& s = slices[i];
        ASSERT_LT(s.t0, s.t1);
        if (s.t1 - s.t0 < 1e-9)
          continue;  // a rounding-size sliver at a phase's end: covers more, never less
        if (i > 0) {
          ASSERT_LE(slices[i - 1].t1, s.t0);
        }
        ASSERT_LE(s.grow, in.machine->slice_bound() * (1 + 1e-12));
        if (s.grow > 0) ++moving;
        for (int k = 0; k < 25; ++k) {
          const double t =
              s.t0 + (s.t1 - s.t0) * (k + 0.5) / 25.0;  // inside: the ends are the neighbours' too
          const auto truth = in.truth(part, t);
          ASSERT_TRUE(truth) << "slice where the part does not exist: instance " << n << " part "
                             << part_name(part) << " slice [" << s.t0 << ", " << s.t1 << "] grow "
                             << s.grow << " t " << t;
          const Vec2 h(std::cos(truth->angle), std::sin(truth->angle)), n2(-h.y(), h.x());
          const PartPose stand_in = s.at(t);
          const Vec2 ph = stand_in.heading, pn(-ph.y(), ph.x());
          for (const auto& [x, y] :
               {std::pair(1, 1), std::pair(1, -1), std::pair(-1, 1), std::pair(-1, -1)}) {
            const Vec2 corner =
                truth->c + h * (x * truth->ha) + n2 * (y * truth->hb) - stand_in.centre;
            const double dx = std::max(std::abs(corner.dot(ph)) - stand_in.ha, 0.0);
            const double dy = std::max(std::abs(corner.dot(pn)) - stand_in.hb, 0.0);
            ASSERT_LE(std::hypot(dx, dy) + truth->radius - stand_in.radius, s.grow + 1e-9)
                << "instance " << n << " part " << part_name(part) << " slice [" << s.t0 << ", "
                << s.t1 << "] t " << t;
          }
        }
      }
      // Where no slice is, the part does not exist (a crane's empty hook).
      for (int k = 0; k < 200; ++k) {
        const double t = t0 + (t1 - t0) * (k + 0.5) / 200.0;
        bool covered = false;
        for (const PartSlice& s : slices) covered = covered || (s.t0 <= t && t < s.t1);
        if (!covered) {
          ASSERT_FALSE(in.truth(part, t)) << "t " << t;
        }
      }
    }
  }
  EXPECT_GT(moving, 1000u);
}

// The closed-form grow of a translating stand-in (the chord's interpolation
// error plus the turn about the centre) against FCL: on 600 seeded machines,
// at random instants of random slices, FCL's distance from a random point to
// the true part and to the stand-in differ by at most the slice's grow, and
// the grow is used (some stand-ins are off by more than half of it).
TEST(MachineSlices, StandInWithinItsGrowByFclDistance) {
  std::mt19937_64 g(4242);
  std::size_t checked = 0, tight = 0;
  for (int n = 0; n < 600; ++n) {
    const Instance in = random_machine(g);
    const double t0 = uniform(g, 0.0, 20.0), t1 = t0 + uniform(g, 20.0, 60.0);
    for (MachinePart part : in.machine->parts()) {
      const auto slices = in.machine->slices(part, t0, t1);
      for (int k = 0; k < 6 && !slices.empty(); ++k) {
        const PartSlice& s = slices[g() % slices.size()];
        if (!(s.grow > 0.0) || s.t1 - s.t0 < 1e-9)
          continue;  // (a rounding sliver at a phase's end)
        const double t =
            s.t0 +
            (s.t1 - s.t0) * uniform(g, 0.01, 0.99);  // inside: the ends are the neighbours' too
        const auto truth = in.truth(part, t);
        ASSERT_TRUE(truth) << "instance " << n;
        const PartPose p = s.at(t);
        const TruePose stand_in{p.centre, std::atan2(p.heading.y(), p.heading.x()), p.ha, p.hb,
                                p.radius};
        const double reach = std::hypot(p.ha, p.hb) + p.radius + 3.0;
        const Vec2 q = p.centre + Vec2(uniform(g, -reach, reach), uniform(g, -reach, reach));
        const double d_true = fcl_distance(*truth, q), d_stand = fcl_distance(stand_in, q);
        // Distances of 0 (inside) only bound one way.
        if (d_true > 0.0) {
          EXPECT_LE(d_stand, d_true + s.grow + 1e-6)
              << "instance " << n << " part " << part_name(part) << " t " << t;
        }
        if (d_stand > 0.0) {
          EXPECT_LE(d_true, d_stand + s.grow + 1e-6)
              << "instance " << n << " part " << part_name(part) << " t " << t;
        }
        EXPECT_LE(s.grow, in.machine->slice_bound() * (1 + 1e-12));
        ++checked;
        // How far the stand-in is off at t (the centre's offset bounds it below).
        const double off = (p.centre - truth->c).norm();
        if (off > 0.5 * s.grow) ++tight;
      }
    }
  }
  EXPECT_GT(checked, 3000u);
  EXPECT_GT(tight, 10u);
}

// 500 seeded trips past a machine: every plan reported safe keeps the worker
// at least r_worker + buffer from every part by FCL distance at every 0.01 s
// (the machine's own kinematics of this test, not the planner's).
TEST(MachineOracle, NoSafePlanComesWithinReachOfAPart) {
  std::mt19937_64 g(777);
  int safe = 0, waited = 0;
  for (int n = 0; n < 500; ++n) {
    const Instance in = random_machine(g);
    const double rw = uniform(g, 0.3, 0.6), buffer = uniform(g, 0.0, 0.5),
                 speed = uniform(g, 1.0, 2.0);
    const double depart = uniform(g, 0.0, 30.0);
    const Vec2 pivot = in.machine->pivot();
    const double reach = in.crane ? in.cr.jib : in.ex.reach;
    // A path across the machine's reach, its ends outside it.
    const double a = uniform(g, -kPi, kPi), off = uniform(g, -0.8, 0.8) * reach;
    const Vec2 dir(std::cos(a), std::sin(a)), nrm(-dir.y(), dir.x());
    const Vec2 from = pivot + nrm * off - dir * (reach + 6),
               to = pivot + nrm * off + dir * (reach + 6);
    const WorkerPath path({from, to});
    const auto bodies = machine_bodies("m", in.machine, 0.0, depart + 400.0);
    PlanOptions opt;
    opt.safety_buffer = buffer;
    opt.horizon = depart + 300.0;
    const VelocityPlan plan = plan_velocity(path, bodies, rw, speed, depart, opt);
    if (plan.status != PlanStatus::safe) continue;
    ++safe;
    if (plan.wait > 1e-6) ++waited;
    const Trajectory tr = plan_trajectory(path, plan);
    // The reach of this test's own kinematics: the crane's jib plus its load
    // or drop zone, the excavator's boom or tail corner.
    const double far =
        (in.crane ? in.cr.jib + in.cr.drop_radius + in.cr.load_length + in.cr.load_radius
                  : std::hypot(std::max(in.ex.reach, in.ex.tail_radius), in.ex.house_width)) +
        rw + buffer + 1.0;
    for (double t = tr.start_time(); t <= tr.end_time(); t += 0.01) {
      const Vec2 p = tr.position(t);
      if ((p - pivot).norm() > far) continue;  // out of every part's reach
      for (MachinePart part : in.machine->parts()) {
        const auto truth = in.truth(part, t);
        if (!truth) continue;
        ASSERT_GE(fcl_distance(*truth, p), rw + buffer - 1e-6)
            << "instance " << n << " part " << part_name(part) << " t " << t;
      }
    }
    EXPECT_TRUE(evaluate_safety(tr, rw, bodies, buffer).conflicts.empty()) << "instance " << n;
  }
  // The oracle must have seen plans, and plans that wait for a swing.
  EXPECT_GT(safe, 300);
  EXPECT_GT(waited, 50);
}

/// The hand cases' excavator: at the origin, swinging a quarter turn from +x
/// to +y at 0.4 rad/s (dwell 2 s at dump, 5 s at dig), reach 9, boom 1 wide.
ExcavatorSpec hand_excavator() {
  ExcavatorSpec e;
  e.base = Vec2(0, 0);
  e.dig = 0.0;
  e.dump = kPi / 2;
  e.swing_rate = 0.4;
  e.dwell_dig = 5.0;
  e.dwell_dump = 2.0;
  e.tail_radius = 2.0;
  e.house_width = 2.0;
  e.reach = 9.0;
  e.boom_width = 1.0;
  return e;
}

// A worker standing at polar (rho, phi) from the base while the boom swings
// from 0 towards phi at omega: the conflict begins when the boom's near side
// comes within r_worker of the worker's centre, at angle
// phi - asin((r_worker + w/2) / rho), time (that angle) / omega. The slices
// put it never later, and no earlier than the true boom comes within
// r_worker + 2 slice_bound (the stand-in is within its grow of the part, and
// the conflict is with the stand-in grown by it).
TEST(MachineHandCase, StandingWorkerMeetsTheSwingingBoomAtTheClosedFormTime) {
  const ExcavatorSpec e = hand_excavator();
  for (const double bound : {0.02, 0.1, 0.3}) {
    auto m = std::make_shared<Machine>(e, CycleSchedule{0.0, std::nullopt, {}}, bound);
    const double rho = 6.0, phi = kPi / 4, rw = 0.5;
    const Vec2 p(rho * std::cos(phi), rho * std::sin(phi));
    Trajectory worker;
    worker.knots = {{0.0, p}, {20.0, p}};
    const auto bodies = machine_bodies("exc", m, 0.0, 100.0);
    const SafetyReport r = evaluate_safety(worker, rw, bodies, 0.0);
    const double closed = (phi - std::asin((rw + 0.5) / rho)) / e.swing_rate;
    const double earliest = (phi - std::asin((rw + 0.5 + 2.0 * bound) / rho)) / e.swing_rate;
    ASSERT_FALSE(r.conflicts.empty());
    const Conflict& c = r.conflicts.front();
    EXPECT_EQ(c.body, 1u);  // the boom (parts: tail, boom)
    EXPECT_LE(c.begin, closed + 1e-9) << "bound " << bound;
    EXPECT_GE(c.begin, earliest - 1e-9) << "bound " << bound;
    EXPECT_EQ(c.min_separation, 0.0);  // the boom sweeps through the worker's centre
    // The tail swings on the other side: no conflict with it.
    for (const Conflict& x : r.conflicts) EXPECT_EQ(x.body, 1u);
  }
}

// A machine part cut to a window (the report's (s, t) diagrams cut every
// body with planning::window) is still that part: the same conflicts as the
// whole body, not a disk at the pivot.
TEST(MachineHandCase, AWindowedPartKeepsItsMachine) {
  const ExcavatorSpec e = hand_excavator();
  auto m = std::make_shared<Machine>(e, CycleSchedule{0.0, std::nullopt, {}}, 0.1);
  const Vec2 p(6.0 * std::cos(kPi / 4), 6.0 * std::sin(kPi / 4));
  Trajectory worker;
  worker.knots = {{0.0, p}, {20.0, p}};
  const auto bodies = machine_bodies("exc", m, 0.0, 100.0);
  std::vector<MovingBody> cut;
  for (const MovingBody& b : bodies) {
    cut.push_back(window(b, 0.0, 50.0));
    EXPECT_EQ(cut.back().machine, b.machine);
    EXPECT_EQ(cut.back().part, b.part);
  }
  const SafetyReport whole = evaluate_safety(worker, 0.5, bodies, 0.0);
  const SafetyReport windowed = evaluate_safety(worker, 0.5, cut, 0.0);
  ASSERT_FALSE(whole.conflicts.empty());
  ASSERT_EQ(windowed.conflicts.size(), whole.conflicts.size());
  for (std::size_t i = 0; i < whole.conflicts.size(); ++i) {
    EXPECT_EQ(windowed.conflicts[i].body, whole.conflicts[i].body);
    EXPECT_DOUBLE_EQ(windowed.conflicts[i].begin, whole.conflicts[i].begin);
    EXPECT_DOUBLE_EQ(windowed.conflicts[i].end, whole.conflicts[i].end);
  }
}

// The safety evaluation's FCL separation agrees with the closed-form
// distance to the slice's pose, minus the slice's bound.
TEST(MachineSafety, SeparationIsALowerBoundOfTheTrueDistance) {
  std::mt19937_64 g(99);
  for (int n = 0; n < 200; ++n) {
    const Instance in = random_machine(g);
    const Vec2 a = in.machine->pivot() + Vec2(uniform(g, -20, 20), uniform(g, -20, 20));
    const Vec2 b = in.machine->pivot() + Vec2(uniform(g, -20, 20), uniform(g, -20, 20));
    const double t0 = uniform(g, 0, 30), t1 = t0 + uniform(g, 5, 40);
    Trajectory worker;
    worker.knots = {{t0, a}, {t1, b}};
    const auto bodies = machine_bodies("m", in.machine, 0.0, 200.0);
    const SafetyReport r = evaluate_safety(worker, 0.5, bodies, 0.0);
    for (const BodySafety& s : r.bodies) {
      if (std::isinf(s.min_separation)) continue;
      double truth = std::numeric_limits<double>::infinity();
      for (double t = t0; t <= t1; t += 0.01) {
        const auto pose = in.truth(bodies[s.body].part, t);
        if (pose) truth = std::min(truth, fcl_distance(*pose, worker.position(t)));
      }
      EXPECT_LE(s.min_separation, truth + 1e-6)
          << "instance " << n << " diff " << s.min_separation - truth << " part "
          << part_name(bodies[s.body].part);
      EXPECT_GE(s.min_separation, truth - 2 * in.machine->slice_bound() - 0.02) << "instance " << n;
    }
  }
}

// The report draws machines from their motion knots (docs/report.md,
// "Machines"): each part's shape at the angle and hook radius interpolated
// between two knots is the part of this test's own kinematics at every time,
// and a crane's load exists exactly where the knot before says `loaded`.
TEST(MachineKnots, InterpolateToTheTrueMotion) {
  std::mt19937_64 g(20261223);
  std::size_t checked = 0, absent = 0;
  for (int n = 0; n < 300; ++n) {
    const Instance in = random_machine(g);
    const double t0 = uniform(g, 0.0, 20.0), t1 = t0 + uniform(g, 5.0, 200.0);
    const auto knots = in.machine->motion_knots(t0, t1);
    ASSERT_GE(knots.size(), 2u);
    ASSERT_EQ(knots.front().t, t0);
    ASSERT_EQ(knots.back().t, t1);
    for (std::size_t k = 1; k < knots.size(); ++k) ASSERT_LT(knots[k - 1].t, knots[k].t);
    // Compact: at most 4 phase starts and 2 arrivals per cycle, plus the ends.
    const double cycles = std::ceil((t1 - t0) / in.machine->period()) + 1.0;
    EXPECT_LE(static_cast<double>(knots.size()), 6.0 * cycles + 2.0) << "instance " << n;
    for (int j = 0; j < 400; ++j) {
      const double t = uniform(g, t0, t1);
      auto it = std::upper_bound(knots.begin(), knots.end(), t,
                                 [](double v, const MachineMotionKnot& k) { return v < k.t; });
      const auto& a = *(it - 1);
      const auto& b = it == knots.end() ? a : *it;
      if (t - a.t < 1e-6 || (it != knots.end() && b.t - t < 1e-6))
        continue;  // phase edges: either side
      const double f = b.t > a.t ? (t - a.t) / (b.t - a.t) : 0.0;
      const double angle = a.angle + f * (b.angle - a.angle),
                   radius = a.radius + f * (b.radius - a.radius);
      for (MachinePart part : in.machine->parts()) {
        const auto truth = in.truth(part, t);
        ASSERT_EQ(a.loaded, truth.has_value()) << "instance " << n << " t " << t;
        if (!truth) {
          ++absent;
          continue;
        }
        const MachinePartShape s = in.machine->part_shape(part);
        const Vec2 h(std::cos(angle), std::sin(angle));
        const Vec2 c = in.machine->pivot() + h * (s.offset + (s.on_hook ? radius : 0.0));
        ASSERT_NEAR((c - truth->c).norm(), 0.0, 1e-9)
            << "instance " << n << " part " << part_name(part) << " t " << t;
        ASSERT_NEAR(std::remainder(angle - truth->angle, 2 * kPi), 0.0, 1e-9);
        ASSERT_NEAR(s.ha, truth->ha, 1e-12);
        ASSERT_NEAR(s.hb, truth->hb, 1e-12);
        ASSERT_NEAR(s.radius, truth->radius, 1e-12);
        // The planner's own pose agrees (one geometry for both).
        const auto pose = in.machine->pose(part, t);
        ASSERT_TRUE(pose);
        ASSERT_NEAR((pose->centre - c).norm(), 0.0, 1e-9);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 50000u);
  EXPECT_GT(absent, 5000u);
}

// Hand case: dig 180 deg, dump 90 deg at 30 deg/s (3 s swings), dwells 3 s
// at dump and 6 s at dig, from t = 0: knots at 0, 3, 6, 9, 15, ...; a
// quarter swing (t = 0.75 s) is at 157.5 deg.
TEST(MachineKnots, ExcavatorCycleHandCase) {
  ExcavatorSpec e;
  e.base = Vec2(40, 20);
  e.dig = kPi;
  e.dump = kPi / 2;
  e.swing_rate = kPi / 6;
  e.dwell_dump = 3;
  e.dwell_dig = 6;
  const Machine m(e, CycleSchedule{0.0, 30.0, {}}, 0.25);
  const auto k = m.motion_knots(0.0, 40.0);
  const std::vector<double> times{0, 3, 6, 9, 15, 18, 21, 24, 30, 40};
  ASSERT_EQ(k.size(), times.size());
  for (std::size_t i = 0; i < k.size(); ++i) EXPECT_NEAR(k[i].t, times[i], 1e-9) << i;
  const std::vector<double> deg{180, 90, 90, 180, 180, 90, 90, 180, 180, 180};
  for (std::size_t i = 0; i < k.size(); ++i) EXPECT_NEAR(k[i].angle * 180 / kPi, deg[i], 1e-9) << i;
  const double quarter = k[0].angle + 0.25 * (k[1].angle - k[0].angle);
  EXPECT_NEAR(quarter * 180 / kPi, 157.5, 1e-9);
  EXPECT_NEAR(m.part_shape(MachinePart::boom).offset, e.reach / 2, 1e-12);
  EXPECT_NEAR(m.part_shape(MachinePart::tail).offset, -e.tail_radius / 2, 1e-12);
}

}  // namespace
}  // namespace sitesim::planning
