#pragma once
/// Which part of a body a forbidden region or a conflict comes from (the
/// `part` column of conflicts.csv, docs/cli.md). One vocabulary for every
/// kind of body: a disk or box body and its reversing zone, and the parts of
/// the articulated machines (machine.h). Add a part here, with its name in
/// part_name, and it is listed everywhere.

#include <cstddef>
#include <string_view>

namespace sitesim::planning {

enum class BodyPart : unsigned char {
  body,            ///< a disk or box body itself: its disk or its box footprint
  reversing_zone,  ///< the blind zone behind a box body while it reverses
  tail,            ///< an excavator's house and counterweight
  boom,            ///< an excavator's boom and stick
  load,            ///< a tower crane's load
  drop_zone,       ///< the zone under a crane's load
};

/// How many parts there are (tables indexed by a part's value).
inline constexpr std::size_t kBodyParts = static_cast<std::size_t>(BodyPart::drop_zone) + 1;

/// The part's name as written in outputs: "body", "reversing_zone", "tail",
/// "boom", "load", "drop_zone".
constexpr std::string_view part_name(BodyPart p) {
  switch (p) {
    case BodyPart::body:
      return "body";
    case BodyPart::reversing_zone:
      return "reversing_zone";
    case BodyPart::tail:
      return "tail";
    case BodyPart::boom:
      return "boom";
    case BodyPart::load:
      return "load";
    case BodyPart::drop_zone:
      return "drop_zone";
  }
  return "body";
}

}  // namespace sitesim::planning
