#pragma once
/// Which part of a machine a forbidden region or a conflict comes from (the
/// `part` column of conflicts.csv, docs/cli.md). One vocabulary for every
/// kind of body: add a part here, with its name, and it is listed everywhere.

#include <array>
#include <cstddef>
#include <string_view>

namespace sitesim::planning {

enum class BodyPart {
  body,            ///< the machine itself: its disk or its box footprint
  reversing_zone,  ///< the blind zone behind a box body while it reverses
};

/// The names as written in outputs, indexed by the enum's value.
inline constexpr std::array<std::string_view, 2> kBodyPartNames{"body", "reversing_zone"};

constexpr std::string_view body_part_name(BodyPart p) { return kBodyPartNames[static_cast<std::size_t>(p)]; }

}  // namespace sitesim::planning
