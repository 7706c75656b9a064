#pragma once
/// Articulated machines (docs/spacetime.md, "Articulated machines"; the
/// paper's future work: bodies with several degrees of freedom as found in
/// cranes and excavators): an excavator whose house swings about a fixed base
/// between a dig and a dump angle, and a tower crane whose load slews about
/// the mast and trolleys along the jib. Each part is a rounded rectangle (a
/// core rectangle grown by a radius; a disk is a core of size 0) whose pose is
/// a closed-form function of time. The space-time code covers a moving part by
/// time slices: over each, a stand-in that translates along the chord of the
/// part's centre at the part's middle heading, grown by a certified bound on
/// how far any point of the part strays from it (second order in the slice's
/// length for the centre's curve, first order for the turn about the centre).

#include "sitesim/planning/body_part.h"
#include "sitesim/planning/geometry.h"
#include "sitesim/planning/moving_body.h"

#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace sitesim::planning {

/// The parts of the machines: tail and boom (an excavator), load and
/// drop_zone (a crane) of the one part vocabulary (body_part.h, whose
/// part_name names them).
using MachinePart = BodyPart;

/// An excavator on a fixed base (angles in radians counter-clockwise from +x).
/// The boom points along the house's heading, the counterweight (tail) away
/// from it. One work cycle: swing from `dig` to `dump` (turning by dump - dig,
/// the sign giving the sense), dwell `dwell_dump`, swing back, dwell
/// `dwell_dig`. Between cycles it stands at `dig`.
struct ExcavatorSpec {
  Vec2 base{0.0, 0.0};
  double dig = 0.0;          ///< rad
  double dump = 0.0;         ///< rad, dump != dig
  double swing_rate = 0.5;   ///< rad/s, > 0
  double dwell_dig = 0.0;    ///< s, >= 0
  double dwell_dump = 0.0;   ///< s, >= 0
  double tail_radius = 3.0;  ///< how far the counterweight reaches behind the base, > 0
  double house_width = 3.0;  ///< width of the house and counterweight, > 0
  double reach = 8.0;        ///< how far the boom and stick reach ahead of the base, > 0
  double boom_width = 1.0;   ///< > 0
};

/// A tower crane: the hook carries the load from `pick` to `place` slewing
/// about `mast` (through the smaller angle, counter-clockwise on a tie) at
/// `slew_rate` while trolleying along the jib at `trolley_speed`, both at
/// once, each stopping when it arrives. One work cycle: hook on at `pick`
/// (`dwell_pick`), the lifted travel, unhook at `place` (`dwell_place`), the
/// empty hook's travel back. The load (a box along the jib, or a disk) and
/// its drop zone (a disk of `drop_radius` about it) exist during the lifted
/// travel only.
struct CraneSpec {
  Vec2 mast{0.0, 0.0};
  double jib = 40.0;  ///< > 0; pick and place lie within it of the mast
  Vec2 pick{10.0, 0.0};
  Vec2 place{0.0, 10.0};
  double slew_rate = 0.1;      ///< rad/s, > 0
  double trolley_speed = 0.5;  ///< length/s, > 0
  double dwell_pick = 0.0;     ///< s, >= 0
  double dwell_place = 0.0;    ///< s, >= 0
  double load_length = 0.0;    ///< a box load: > 0 with load_width (along the jib); 0 for a disk
  double load_width = 0.0;
  double load_radius = 0.0;  ///< a disk load: > 0 (when load_length is 0)
  double drop_radius = 0.0;  ///< >= the load's half-diagonal (or radius)
};

/// When the work cycles run: back to back from `start` while a whole cycle
/// ends by `until` (none: forever), or, when `starts` is not empty, at those
/// times (sorted, at least a period apart: a fleet's loader, docs/spacetime.md).
struct CycleSchedule {
  double start = 0.0;
  std::optional<double> until;
  std::vector<double> starts;
};

/// A part at one instant: the points within `radius` of the rectangle centred
/// at `centre`, half-length `ha` along the unit `heading`, half-width `hb`.
struct PartPose {
  Vec2 centre{0.0, 0.0};
  Vec2 heading{1.0, 0.0};
  double ha = 0.0, hb = 0.0;
  double radius = 0.0;
};

/// A translating stand-in of a part over [t0, t1]: `pose` at t0, its centre
/// moving at `velocity` (heading fixed), so at t it is `pose` shifted by
/// velocity (t - t0). Every point of the part stays within `grow` of its
/// counterpart in the stand-in at the same instant (grow = 0 and velocity 0
/// while it stands; grow 0 for a pure trolley travel, which is exact).
struct PartSlice {
  double t0 = 0.0, t1 = 0.0;
  PartPose pose;
  Vec2 velocity{0.0, 0.0};
  double grow = 0.0;
  /// The stand-in's pose at t.
  PartPose at(double t) const {
    PartPose p = pose;
    p.centre += velocity * (t - t0);
    return p;
  }
};

/// A part in the machine's frame: its core's centre lies `offset` along the
/// heading from the pivot (plus the hook's radius when `on_hook`), with
/// half-length `ha` along the heading and half-width `hb`, grown by `radius`.
/// Poses, slices and the pictures (docs/report.md, "Machines") all place
/// the part by it.
struct MachinePartShape {
  double offset = 0.0, ha = 0.0, hb = 0.0, radius = 0.0;
  bool on_hook = false;
};

/// The machine's state at `t`, as pictures draw it: heading angle (rad,
/// counter-clockwise from +x; not wrapped, so that interpolation turns the
/// machine's own way), the hook's radius (a crane's; 0 for an excavator),
/// and whether the parts exist until the next knot (a crane's load only
/// during the lifted travel). Between two knots both move linearly.
struct MachineMotionKnot {
  double t = 0.0, angle = 0.0, radius = 0.0;
  bool loaded = true;
};

/// An excavator or a tower crane with its cycle schedule. Its work cycle is
/// one table of phases (times, angles, hook radius, whether the parts
/// exist): pose, slices and motion_knots all read it.
class Machine {
 public:
  Machine(const ExcavatorSpec& spec, CycleSchedule schedule, double slice_bound);
  Machine(const CraneSpec& spec, CycleSchedule schedule, double slice_bound);

  bool is_crane() const { return crane_; }
  /// The excavator's tail and boom, or the crane's load and drop zone.
  std::vector<MachinePart> parts() const;
  /// The base or the mast.
  Vec2 pivot() const { return pivot_; }
  /// One work cycle (s).
  double period() const { return period_; }
  /// The largest grow of a slice (length units, > 0).
  double slice_bound() const { return slice_bound_; }
  /// Every point the part can ever occupy lies within this of pivot().
  double extent(MachinePart part) const;
  /// The part's pose at t; nullopt while it does not exist (a crane's load
  /// outside its lifted travel).
  std::optional<PartPose> pose(MachinePart part, double t) const;
  /// Slices covering the part over [t0, t1] in time order (gaps where it does
  /// not exist), each moving one growing by at most slice_bound(). They are
  /// aligned on the cycle's phases, so the same whatever the window.
  std::vector<PartSlice> slices(MachinePart part, double t0, double t1) const;
  /// The cycles starting in [t0, t1]: their start times (for the report).
  std::vector<double> cycle_starts(double t0, double t1) const;
  /// The part's shape in the machine's frame.
  MachinePartShape part_shape(MachinePart part) const;
  /// The knots over [t0, t1], t0 < t1: the first at t0, the last at t1, one
  /// at every phase start and at every arrival of the angle or the radius
  /// between them, in increasing time (knots a rounding error apart are one).
  std::vector<MachineMotionKnot> motion_knots(double t0, double t1) const;

 private:
  /// One phase of a cycle: the angle and the radius move linearly (each at
  /// its own rate, stopping when it arrives) over `duration`, from `start`
  /// into the cycle (the phases back to back).
  struct Phase {
    double start = 0.0;
    double duration = 0.0;
    double a0 = 0.0, a1 = 0.0, ta = 0.0;  ///< angle from a0 to a1, arriving after ta
    double r0 = 0.0, r1 = 0.0, tr = 0.0;  ///< radius from r0 to r1, arriving after tr
    bool present = true;                  ///< a crane's load exists
  };
  std::optional<PartPose> part_at(MachinePart part, double angle, double radius) const;
  /// The knots of one cycle, times into it (the phase starts and the
  /// arrivals inside phases; the last at the cycle's end, at rest).
  std::vector<MachineMotionKnot> cycle_knots() const;
  /// A stretch [u0, u1] of a phase (times into it) on which the angle and the
  /// radius each move at a constant rate (or stand): the part's centre has
  /// |c''| <= accel and the part turns about its centre so that its points
  /// move at most at `turn` relative to it.
  struct Stretch {
    double u0, u1;
    double accel, turn;
    bool moving;
  };
  std::vector<Stretch> stretches(MachinePart part, const Phase& p) const;
  /// (n, grow): the fewest equal slices of the stretch whose certified grow
  /// accel dt^2 / 8 + turn dt / 2 is at most slice_bound(), and that grow.
  std::pair<double, double> slice_count(const Stretch& st) const;
  /// The distance of the part's centre from the pivot (a crane's hook at `radius`).
  double part_offset(MachinePart part, double radius) const;
  /// The distance from the part's centre to its core's corners (0 for a disk).
  double part_half_diagonal(MachinePart part) const;
  /// The cycle holding t: (its start, phase index, time into the phase), or
  /// nullopt between cycles (at rest).
  struct Where {
    double cycle_start;
    std::size_t phase;
    double into;
  };
  std::optional<Where> where(double t) const;
  void rest_slice(MachinePart part, double a, double b, std::vector<PartSlice>& out) const;
  /// A slice of one cycle: [ua, ub] into its phase, the stand-in's pose at ua.
  struct CycleSlice {
    double ua, ub;
    PartPose pose;
    Vec2 velocity;
    double grow;
  };
  void build_cycle_slices();
  static constexpr std::size_t kParts = kBodyParts;  ///< MachinePart's values (body_part.h)

  bool crane_ = false;
  ExcavatorSpec ex_{};
  CraneSpec cr_{};
  CycleSchedule schedule_;
  double slice_bound_ = 0.25;
  Vec2 pivot_{0.0, 0.0};
  double period_ = 0.0;
  std::vector<Phase> phases_;
  double rest_angle_ = 0.0, rest_radius_ = 0.0;
  std::vector<std::vector<CycleSlice>> cycle_;  ///< [phase * kParts + part]
};

/// One body per part of `machine` (in parts() order), each with id `id`,
/// standing at the pivot from t0 to t1: the span its slices cover (outside
/// it the part's whole reach stands, conservatively; MovingBody::machine).
std::vector<MovingBody> machine_bodies(const std::string& id,
                                       const std::shared_ptr<const Machine>& machine, double t0,
                                       double t1);

}  // namespace sitesim::planning
