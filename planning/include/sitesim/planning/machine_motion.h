#pragma once
/// What a picture draws of an articulated machine (machine.h): each part's
/// shape in the machine's frame and the machine's motion as knots between
/// which the heading angle and the hook's radius move linearly (each phase
/// of the work cycle is linear in both; a knot sits where either arrives).
/// The report's replay and the roadmap SVG draw from these (docs/report.md,
/// "Machines"); the tests hold them to Machine::pose at every time.

#include "sitesim/planning/machine.h"

#include <vector>

namespace sitesim::planning {

/// A part in the machine's frame: its core's centre lies `offset` along the
/// heading from the pivot (plus the hook's radius when `on_hook`), with
/// half-length `ha` along the heading and half-width `hb`, grown by `radius`.
struct MachinePartShape {
  double offset = 0.0, ha = 0.0, hb = 0.0, radius = 0.0;
  bool on_hook = false;
};

MachinePartShape part_shape(const ExcavatorSpec& spec, MachinePart part);
MachinePartShape part_shape(const CraneSpec& spec, MachinePart part);

/// The machine's state at `t`: heading angle (rad, counter-clockwise from
/// +x; not wrapped, so that interpolation turns the machine's own way), the
/// hook's radius (a crane's; 0 for an excavator), and whether the parts
/// exist until the next knot (a crane's load only during the lifted travel).
struct MachineMotionKnot {
  double t = 0.0, angle = 0.0, radius = 0.0;
  bool loaded = true;
};

/// The knots of `machine` (built from `spec`) over [t0, t1], t0 < t1: the
/// first at t0, the last at t1, one at every phase boundary and arrival
/// between them, in increasing time.
std::vector<MachineMotionKnot> motion_knots(const Machine& machine, const ExcavatorSpec& spec,
                                            double t0, double t1);
std::vector<MachineMotionKnot> motion_knots(const Machine& machine, const CraneSpec& spec,
                                            double t0, double t1);

}  // namespace sitesim::planning
