#pragma once
// The GeoJSON outputs of `sitesim run` (docs/cli.md "GeoJSON outputs"):
// site.geojson (boundary, named points, routes, obstacles per layout epoch,
// the roadmap of each distinct layout), paths.geojson (one feature per
// trips.csv row) and conflicts.geojson (one Point per conflicts.csv row).
// Written as replications arrive, like the CSVs (run_outputs.h).

#include "geo_projection.h"
#include "streamed_file.h"

#include "sitesim/activities/results.h"
#include "sitesim/activities/scenario.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sitesim::cli {

/// Which replications the files hold: the one report.html shows, all, or no files.
enum class GeojsonMode { report, all, none };

/// "report", "all" or "none"; nullopt otherwise.
std::optional<GeojsonMode> parse_geojson_mode(const std::string& text);

/// The three file names, for the run's list of owned outputs.
extern const std::vector<std::string> kGeojsonFiles;

class GeojsonStream {
 public:
  /// `shown`: the replication number (as in the CSVs' replication column)
  /// written in `report` mode. Throws std::runtime_error (files, PROJ).
  GeojsonStream(const activities::Scenario& scenario, const std::string& dir, GeojsonMode mode,
                int shown);
  /// One replication's features (replications in order; others than `shown` are skipped in report mode).
  void add(const activities::ReplicationResult& replication);
  /// Closes the collections and puts the files in place.
  void finish();

 private:
  struct Collection {
    StreamedFile file;
    bool empty = true;
  };
  const activities::Scenario& sc_;
  GeojsonMode mode_;
  int shown_;
  SiteProjection proj_;
  std::vector<Collection> files_;            ///< site, paths, conflicts
  std::map<std::vector<int>, int> layouts_;  ///< sorted obstacle indices -> layout number

  void emit(std::size_t file,
            const std::string& json);  ///< one feature, comma-separated from the previous
  int layout(const std::vector<int>& present);
};

}  // namespace sitesim::cli
