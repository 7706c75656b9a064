#pragma once
// The cells of a run record's row, written once for every sink that lists
// them: the CSV files (CsvTable::Row) and the Python module's columns. A
// sink has CsvTable::Row's cell calls (number, optional, integer, text,
// boolean, raw), each naming its column and returning the sink; docs/cli.md
// has one table per file. Rows end with the calendar's wall-clock cells
// when the scenario has a calendar (local site time, docs/cli.md).

#include "sitesim/activities/results.h"
#include "sitesim/activities/scenario.h"

#include <cstdint>
#include <optional>
#include <string>

namespace sitesim::cli {

/// The names of a row's two wall-clock columns.
struct ClockColumns {
  const char* first;
  const char* second;
};
inline constexpr ClockColumns kActivityClock{"start_clock", "finish_clock"};
inline constexpr ClockColumns kTripClock{"depart_clock", "arrive_clock"};
inline constexpr ClockColumns kStationClock{"from_clock", "until_clock"};

/// With a calendar, a row's two wall-clock cells: each time as local site
/// time, an empty cell for a time the run never reached (nullopt).
template <class Cells>
void clock_cells(const activities::Scenario& sc, Cells& row, const ClockColumns& names,
                 const std::optional<double>& first, const std::optional<double>& second) {
  if (!sc.calendar) return;
  const auto cell = [&](const std::optional<double>& t) {
    return t ? sc.calendar->wall_clock(*t) : std::string();
  };
  row.text(names.first, cell(first)).text(names.second, cell(second));
}

/// activities.csv: a start or finish the horizon came before is an empty cell, not 0.
template <class Cells>
void activity_cells(const activities::Scenario& sc, int replication,
                    const activities::ActivityRecord& a, Cells& row) {
  const auto start = a.started ? std::optional(a.start) : std::nullopt;
  const auto finish = a.finished ? std::optional(a.finish) : std::nullopt;
  row.integer("replication", replication)
      .text("activity", a.id)
      .optional("start", start)
      .optional("finish", finish)
      .integer("cycles", a.cycles)
      .boolean("finished", a.finished)
      .number("down_time", a.down_time);
  clock_cells(sc, row, kActivityClock, start, finish);
}

/// trips.csv: an unreachable trip has no arrival clock.
template <class Cells>
void trip_cells(const activities::Scenario& sc, int replication, const activities::TripRecord& t,
                Cells& row) {
  row.integer("replication", replication)
      .integer("trip", t.index)
      .text("worker", t.worker)
      .text("source", t.source)
      .text("activity", t.activity)
      .integer("epoch", t.epoch)
      .number("depart", t.depart)
      .raw("status", activities::to_string(t.status))
      .text("reason", t.reason)
      .number("length", t.length)
      .number("arrive", t.arrive)
      .number("wait", t.wait)
      .number("naive_arrive", t.naive_arrive)
      .integer("alternatives", t.alternatives)
      .integer("naive_conflicts", t.naive_conflicts)
      .integer("residual_conflicts", t.residual_conflicts)
      .number("exposure", t.exposure)
      .number("min_clearance", t.min_clearance)
      .number("shortest_length", t.shortest_length)
      .optional("shortest_arrive", t.shortest_arrive)
      .number("detour", t.detour);
  clock_cells(
      sc, row, kTripClock, t.depart,
      t.status != planning::PlanStatus::unreachable ? std::optional(t.arrive) : std::nullopt);
}

/// stations.csv: a stationary work's row.
template <class Cells>
void station_cells(const activities::Scenario& sc, int replication,
                   const activities::StationRecord& s, Cells& row) {
  row.integer("replication", replication)
      .integer("station", s.index)
      .text("worker", s.worker)
      .text("source", s.source)
      .text("activity", s.activity)
      .raw("shape", s.area ? "polygon" : "point")
      .number("x", s.at.x())
      .number("y", s.at.y())
      .number("from", s.from)
      .number("until", s.until)
      .integer("conflicts", s.conflicts)
      .number("exposure", s.exposure)
      .optional("min_separation", s.min_separation);
  clock_cells(sc, row, kStationClock, s.from, s.until);
}

/// conflicts.csv: `kind` is naive, residual or station (a station's
/// conflict has the station's number as `trip`).
template <class Cells>
void conflict_cells(int replication, const activities::ConflictRecord& c, const char* kind,
                    Cells& row) {
  row.integer("replication", replication)
      .integer("trip", c.trip)
      .text("worker", c.worker)
      .text("body", c.body)
      .raw("kind", kind)
      .number("begin", c.begin)
      .number("end", c.end)
      .number("min_separation", c.min_separation)
      .number("x", c.at.x())
      .number("y", c.at.y())
      .optional("ttc", c.ttc)
      .optional("pet", c.pet)
      .raw("part", c.part);
}

}  // namespace sitesim::cli
