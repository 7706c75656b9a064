#include "motion_rows.h"

#include "number_format.h"

namespace sitesim::cli {

void trajectory_rows(const activities::ReplicationResult& rep, StreamedFile& out) {
  constexpr std::size_t kChunk = 1 << 16;
  std::string rows;
  const std::string r = std::to_string(rep.replication) + ",";
  for (std::size_t i = 0; i < rep.trips.size() && i < rep.trajectories.size(); ++i) {
    const std::string trip = r + std::to_string(rep.trips[i].index) + ",";
    for (const auto& k : rep.trajectories[i].knots)
      rows += trip + format_number(k.t) + "," + format_number(k.p.x()) + "," + format_number(k.p.y()) + "\n";
    if (rows.size() >= kChunk) {
      out.write(rows);
      rows.clear();
    }
  }
  out.write(rows);
}

void equipment_rows(const activities::ReplicationResult& rep, StreamedFile& out) {
  constexpr std::size_t kChunk = 1 << 16;  // handed on in small pieces: a month of knots is megabytes
  std::string rows;
  for (const auto& b : rep.body_knots) {
    const std::string head = std::to_string(rep.replication) + "," + csv_cell(b.id) + ",";
    for (const auto& k : b.knots) {
      rows += head + format_number(k.t) + "," + format_number(k.p.x()) + "," + format_number(k.p.y()) + "," +
              format_number(k.heading) + "," + (k.on_site ? "true" : "false") + "\n";
      if (rows.size() >= kChunk) {
        out.write(rows);
        rows.clear();
      }
    }
  }
  out.write(rows);
}

}  // namespace sitesim::cli
