#include "motion_rows.h"

#include "number_format.h"

namespace sitesim::cli {

const CsvTable kTrajectories({"replication", "trip", "t", "x", "y"});
const CsvTable kEquipment({"replication", "body", "t", "x", "y", "heading", "on_site"});

void trajectory_rows(const activities::ReplicationResult& rep, StreamedFile& out) {
  constexpr std::size_t kChunk = 1 << 16;
  std::string rows;
  for (std::size_t i = 0; i < rep.trips.size() && i < rep.trajectories.size(); ++i) {
    for (const auto& k : rep.trajectories[i].knots)
      kTrajectories.row(rows)
          .integer("replication", rep.replication)
          .integer("trip", rep.trips[i].index)
          .number("t", k.t)
          .number("x", k.p.x())
          .number("y", k.p.y())
          .end();
    if (rows.size() >= kChunk) {
      out.write(rows);
      rows.clear();
    }
  }
  out.write(rows);
}

void equipment_rows(const activities::ReplicationResult& rep, StreamedFile& out) {
  constexpr std::size_t kChunk = 1
                                 << 16;  // handed on in small pieces: a month of knots is megabytes
  std::string rows;
  for (const auto& b : rep.body_knots) {
    const std::string body = csv_cell(b.id);
    for (const auto& k : b.knots) {
      kEquipment.row(rows)
          .integer("replication", rep.replication)
          .raw("body", body)
          .number("t", k.t)
          .number("x", k.p.x())
          .number("y", k.p.y())
          .number("heading", k.heading)
          .boolean("on_site", k.on_site)
          .end();
      if (rows.size() >= kChunk) {
        out.write(rows);
        rows.clear();
      }
    }
  }
  out.write(rows);
}

}  // namespace sitesim::cli
