#pragma once
// A project schedule exported by a planning tool (MS Project's MSPDI XML,
// Primavera P6's XML), read into activities and finish-to-start links before
// the scenario's map attaches sitesim's work, layout and trips to them
// (docs/scenario-format.md, section 9.6). Private to activities.

#include "xml_document.h"

#include <optional>
#include <string>
#include <vector>

namespace sitesim::activities::detail {

/// A finish-to-start link from `id`'s finish, `lag` working seconds later.
struct ImportedLink {
  std::string id;
  double lag = 0.0;                ///< working seconds, >= 0
  double lag_hours_per_day = 8.0;  ///< of the calendar the lag is counted in
};

struct ImportedActivity {
  std::string id;              ///< the sitesim id: MSPDI UID, P6 Id
  std::string name;            ///< the tool's name of it, for messages
  double duration = 0.0;       ///< working seconds
  double hours_per_day = 8.0;  ///< working hours per day of its calendar
  bool milestone = false;
  std::vector<ImportedLink> after;
  int line = 0;  ///< of its element in the file
};

struct ImportedSchedule {
  std::vector<ImportedActivity> activities;  ///< in the file's order
  /// Ids in the file that are not activities (MSPDI summary tasks), with
  /// their lines: the map may not name them.
  std::vector<std::pair<std::string, int>> summaries;
};

/// The schedule of an MSPDI document (root element Project); nullopt with
/// `error` ("line L: ...") when it cannot be imported.
std::optional<ImportedSchedule> read_mspdi(const xmlDoc& doc, std::string& error);
/// The schedule of a P6 XML document (root element APIBusinessObjects).
std::optional<ImportedSchedule> read_p6(const xmlDoc& doc, std::string& error);

/// An ISO 8601 duration of MSPDI (`PT8H0M0S`, `P2DT4H`) in seconds; nullopt
/// when malformed. D counts 24 hours, as xsd:duration defines it.
std::optional<double> parse_iso_duration(const std::string& text);

}  // namespace sitesim::activities::detail
