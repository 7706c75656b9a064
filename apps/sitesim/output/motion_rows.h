#pragma once
// Rows of the motion files `sitesim run` writes so that a run can be audited
// independently (docs/cli.md): trajectories.csv, the knots of every executed
// plan, and equipment.csv, the knots of every body.

#include "sitesim/activities/results.h"

#include "csv_table.h"
#include "streamed_file.h"

namespace sitesim::cli {

/// The columns of trajectories.csv and equipment.csv (docs/cli.md).
extern const CsvTable kTrajectories;
extern const CsvTable kEquipment;

/// One row per knot of each trip's executed plan (none for an unreachable
/// trip), handed on in pieces of about 64 KiB.
void trajectory_rows(const activities::ReplicationResult& replication, StreamedFile& out);

/// One row per knot of each body (ReplicationResult::body_knots), handed on
/// in pieces of 64 KiB so a month of fleet motion is never one string.
void equipment_rows(const activities::ReplicationResult& replication, StreamedFile& out);

}  // namespace sitesim::cli
