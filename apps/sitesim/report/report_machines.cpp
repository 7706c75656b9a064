// Machines in report.html's data: each excavator or tower crane once, with
// its parts' shapes and its motion as knots over the replay windows, so the
// page draws every part at every frame from the planner's own geometry
// (Machine::motion_knots and Machine::part_shape, machine.h; docs/report.md,
// "Machines").
#include "report_data.h"

#include "sitesim/planning/machine.h"

#include <algorithm>
#include <cmath>

namespace sitesim::cli::report {
namespace {

using nlohmann::ordered_json;

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

}  // namespace

ordered_json machines_json(const activities::Scenario& sc, const activities::ReplicationResult& rep,
                           const std::vector<Window>& windows, ordered_json& bodies) {
  ordered_json out = ordered_json::array();
  std::vector<const planning::Machine*> seen;
  for (std::size_t i = 0; i < rep.bodies.size(); ++i) {
    const planning::MovingBody& b = rep.bodies[i];
    if (!b.machine) continue;
    const auto entry_of =
        std::find_if(sc.machines.begin(), sc.machines.end(),
                     [&](const activities::MachineEntry& e) { return e.id == b.id; });
    if (entry_of == sc.machines.end()) continue;  // every machine body comes from an entry
    const activities::MachineEntry& spec = *entry_of;
    std::size_t k = 0;
    while (k < seen.size() && seen[k] != b.machine.get()) ++k;
    const planning::Machine& m = *b.machine;
    if (k == seen.size()) {
      seen.push_back(b.machine.get());
      // Knots per replay window, concatenated: the page hides machines
      // between windows, as it hides the other bodies.
      ordered_json knots = ordered_json::array();
      for (const Window& w : windows) {
        if (!(w.t1 > w.t0)) continue;
        for (const auto& kn : m.motion_knots(w.t0, w.t1)) {
          knots.push_back(quantize(kn.t));
          knots.push_back(quantize(kn.angle * kDegrees));
          knots.push_back(quantize(kn.radius));
          knots.push_back(kn.loaded ? 1 : 0);
        }
      }
      ordered_json entry = {{"id", b.id},
                            {"kind", spec.crane ? "crane" : "excavator"},
                            {"pivot", {quantize(m.pivot().x()), quantize(m.pivot().y())}}};
      if (spec.crane) entry["jib"] = quantize(spec.tower.jib);
      entry["parts"] = ordered_json::array();
      entry["knots"] = knots;
      out.push_back(std::move(entry));
    }
    const planning::MachinePartShape s = m.part_shape(b.part);
    out[k]["parts"].push_back({{"part", planning::part_name(b.part)},
                               {"body", i},
                               {"offset", quantize(s.offset)},
                               {"ha", quantize(s.ha)},
                               {"hb", quantize(s.hb)},
                               {"radius", quantize(s.radius)},
                               {"on_hook", s.on_hook ? 1 : 0}});
    bodies[i]["machine"] = k;
    bodies[i]["part"] = planning::part_name(b.part);
  }
  return out;
}

}  // namespace sitesim::cli::report
