#pragma once
// report.html of `sitesim run` (docs/cli.md, docs/report.md): one
// self-contained offline page (inline CSS, SVG drawn by inline vanilla JS, the
// run's data as inline JSON) with a site map per layout epoch, an animated
// replay, the (s, t) diagram of a clicked trip and charts.

#include "sitesim/activities/results.h"
#include "sitesim/activities/scenario.h"

#include <cstddef>
#include <string>

namespace sitesim::cli {

/// How much of a run the page embeds (the thinning the page itself states).
struct ReportOptions {
  int replication = 0;               ///< index into RunResult::replications shown (clamped)
  std::size_t max_trips = 300;       ///< trips embedded with path, plan and (s, t) diagram; > 0
  std::size_t max_conflicts = 5000;  ///< conflict markers embedded (those of embedded trips first)
  std::size_t max_layouts = 40;      ///< distinct layouts whose roadmap is drawn
  double knot_tolerance =
      1e-3;  ///< body decimation tolerance as a fraction of the site's diagonal, >= 0
  double window_pad = 60.0;  ///< s of body motion replayed before and after each embedded trip
  std::size_t max_region_pieces = 400;  ///< forbidden pieces drawn per (s, t) diagram
  int region_samples = 8;               ///< arc-length samples per forbidden piece outline, >= 2
  int histogram_bins = 48;              ///< bins of the conflicts-over-time chart, > 0
};

/// The whole page. Deterministic: the same scenario and result give the same
/// bytes (no clock, no addresses, no unordered iteration, fixed rounding).
/// Contains no URL fetched by the browser: no src/href to anything but '#'.
std::string render_report_html(const activities::Scenario& scenario,
                               const activities::RunResult& result,
                               const ReportOptions& options = {});

/// Writes `dir`/report.html atomically (write_file_atomic).
void write_report(const activities::Scenario& scenario, const activities::RunResult& result,
                  const std::string& dir, const ReportOptions& options = {});

/// A standalone page in the report's style around an SVG document (for
/// `sweep.svg`'s trade-off chart): `svg` is inlined as is (any XML prolog
/// dropped), `title` is escaped; `lead` (a reading of the chart) is shown
/// above it and `note` under it, both escaped, each left out when empty.
std::string render_svg_page(const std::string& title, const std::string& svg,
                            const std::string& lead = "", const std::string& note = "");

}  // namespace sitesim::cli
