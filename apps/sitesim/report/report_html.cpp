// report.html: the page around the inline data (report_data.h) and the
// embedded assets (report_assets.h).
#include "report_html.h"
#include "number_format.h"
#include "xml_text.h"

#include "report_assets.h"
#include "report_data.h"

#include "sitesim/activities/metric_catalogue.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace sitesim::cli {
namespace {

using nlohmann::ordered_json;

// JSON inside <script>: '<', '>' and '&' only occur inside JSON strings, where
// \u escapes mean the same, so no "</script>" or "<!--" can end the element.
std::string script_safe_json(const ordered_json& data) {
  const std::string raw = data.dump();
  std::string out;
  out.reserve(raw.size());
  for (char c : raw) {
    if (c == '<')
      out += "\\u003c";
    else if (c == '>')
      out += "\\u003e";
    else if (c == '&')
      out += "\\u0026";
    else
      out += c;
  }
  return out;
}

std::string fmt(double v, int decimals = 1) {
  return format_fixed(report::quantize(v, 9), decimals);
}

// The replication's figures as the summary counts them (metric_catalogue.h).
std::string summary_html(const activities::Scenario& sc, const activities::ReplicationResult& rep) {
  const std::map<std::string, double> fig = activities::replication_metrics(sc, rep);
  const auto count = [&fig](const std::string& name) {
    return std::to_string(std::llround(fig.at(name)));
  };
  std::string s = "<table class=\"summary\">";
  const auto row = [&s](const std::string& k, const std::string& v) {
    s += "<tr><th>" + k + "</th><td>" + v + "</td></tr>";
  };
  // A cut replication has no makespan: its end is the horizon, not a finish.
  if (rep.finished)
    row("makespan", fmt(rep.makespan) + " s (" + fmt(rep.makespan / 3600.0, 2) + " h)");
  else
    row("makespan", "none: run.horizon cut the schedule short at " + fmt(rep.makespan) + " s (" +
                        fmt(rep.makespan / 3600.0, 2) + " h)");
  row("layout epochs", std::to_string(rep.epochs.size()));
  row("worker trips", count("trips.count") + " (" + count("trips.unreachable") + " unreachable)");
  row("conflicts", count("conflicts.naive") + " on the naive walks, " +
                       count("conflicts.residual") + " in the executed plans");
  row("total waiting", fmt(fig.at("trips.total_wait")) + " s");
  // Scripted equipment that breaks down (fleets show theirs in the Gantt chart).
  if (!rep.equipment.empty()) {
    std::string v;
    for (const auto& e : rep.equipment)
      v += (v.empty() ? "" : "; ") + xml_escape(e.id) + ": " +
           count("equipment." + e.id + ".breakdowns") + " breakdowns, " +
           fmt(fig.at("equipment." + e.id + ".repair_time")) + " s in repair";
    row("equipment breakdowns", v);
  }
  row("length unit", xml_escape(sc.length_unit));
  if (sc.calendar) {
    row("project start", sc.calendar->wall_clock(0.0) + " local site time (calendar)");
    if (rep.finished)
      row("project finish", sc.calendar->wall_clock(rep.makespan) + " local site time");
  }
  return s + "</table>";
}

// With a calendar: each activity's start and finish as local site time
// (the Gantt chart's axis stays in seconds from the start).
std::string calendar_html(const activities::Scenario& sc,
                          const activities::ReplicationResult& rep) {
  if (!sc.calendar) return {};
  std::string s =
      "<table class=\"summary\" id=\"activity-clock\"><tr><th>activity</th><th>start (local)</th>"
      "<th>finish (local)</th></tr>";
  for (const auto& a : rep.activities)
    s += "<tr><td>" + xml_escape(a.id) + "</td><td>" +
         (a.started ? sc.calendar->wall_clock(a.start) : "not started") + "</td><td>" +
         (a.finished ? sc.calendar->wall_clock(a.finish) : "not finished") + "</td></tr>";
  return s + "</table>\n";
}

std::string thinning_html(const ordered_json& th) {
  const auto n = [&th](const char* k) { return th[k].dump(); };
  return "<p id=\"thinning\">To stay smooth for long projects the page embeds: " +
         n("trips_embedded") + " of " + n("trips_total") + " trips (cap " + n("max_trips") +
         "; first the notable ones &mdash; residual conflicts, unavoidable, naive conflicts, "
         "longest waits &mdash; "
         "up to half the cap, then trips evenly spread over the departures); body motion only in " +
         n("windows") + " replay windows (each embedded trip &plusmn; " + n("window_pad") +
         " s, merged; " + n("replay_seconds") + " s in all), decimated with a tolerance of " +
         n("knot_tolerance") + " length units (0.1% of the site diagonal; " + n("knots_embedded") +
         " of " + n("knots_total") + " knots of the windows kept); " + n("conflicts_embedded") +
         " of " + n("conflicts_total") + " conflict markers; at most " + n("max_region_pieces") +
         " forbidden pieces per (s, t) diagram. Charts and the summary use every record.</p>";
}

// Static skeleton; the inline script draws into the empty SVG elements.
const char* const kBody = R"html(
<nav><a href="#map-section">Site map</a> <a href="#replay-section">Replay</a> <a href="#trip-section">Trips</a> <a href="#charts">Charts</a></nav>
<section id="map-section"><h2>Site map per layout epoch</h2>
<div class="controls"><label>Epoch <select id="epoch-select"></select></label> <span id="epoch-info"></span>
<label><input type="checkbox" id="show-roadmap" checked> roadmap</label>
<label><input type="checkbox" id="show-routes" checked> equipment routes</label>
<label><input type="checkbox" id="show-paths" checked> worker paths</label>
<label><input type="checkbox" id="show-conflicts" checked> conflicts</label></div>
<svg id="map" class="map" role="img" aria-label="site map"></svg>
<p class="legend"><span class="sw obstacle"></span>obstacle <span class="sw roadmap"></span>roadmap (GVD) <span class="sw route"></span>equipment route <span class="sw path"></span>worker path <span class="sw conflict"></span>conflict (naive walk) <span class="sw residual"></span>conflict (executed plan)</p>
</section>
<section id="replay-section"><h2>Replay</h2>
<div class="controls"><button id="play" type="button">Play</button>
<input type="range" id="slider" min="0" max="1000" step="1" value="0">
<span id="clock"></span> <label>speed <select id="speed"><option value="1">1&times;</option><option value="10" selected>10&times;</option><option value="60">60&times;</option><option value="600">600&times;</option></select></label>
<button id="next-window" type="button">next window</button></div>
<p id="replay-info" class="note"></p>
</section>
<section id="trip-section"><h2>Trips</h2>
<div class="split"><div class="triplist"><table id="trips"><thead><tr><th>#</th><th>worker</th><th>depart</th><th>status</th><th>wait s</th><th>conflicts</th></tr></thead><tbody></tbody></table></div>
<div><h3 id="st-title">(s, t) diagram: click a trip</h3><svg id="st" class="chart" role="img" aria-label="s-t diagram"></svg>
<p class="legend"><span class="sw region"></span>forbidden region (exact pieces) <span class="sw plan"></span>executed STOP/MOVE plan <span class="sw naive"></span>naive walk</p></div></div>
</section>
<section id="charts"><h2>Charts</h2>
<h3>Activities</h3><svg id="gantt" class="chart" role="img" aria-label="activity Gantt chart"></svg>
<h3>Conflicts over time</h3><svg id="conflict-chart" class="chart" role="img" aria-label="conflicts over time"></svg>
<h3>Waiting per worker</h3><svg id="wait-chart" class="chart" role="img" aria-label="waiting per worker"></svg>
</section>
<pre id="selftest-result" hidden></pre>
<noscript><p>The map, replay and charts are drawn by the page's inline script; enable JavaScript to see them.</p></noscript>
)html";

}  // namespace

std::string render_report_html(const activities::Scenario& sc, const activities::RunResult& result,
                               const ReportOptions& opt) {
  const activities::ReplicationResult empty;
  const std::size_t kept = result.replications.size();
  const std::size_t k =
      kept == 0 ? 0 : std::min(static_cast<std::size_t>(std::max(opt.replication, 0)), kept - 1);
  const activities::ReplicationResult& rep = kept == 0 ? empty : result.replications[k];
  // A streamed run keeps only the replication shown; the count is the run's.
  const std::size_t n =
      std::max(kept, static_cast<std::size_t>(std::max(0, result.replication_count)));
  ordered_json data = {{"format", 1},
                       {"scenario", sc.name},
                       {"unit", sc.length_unit},
                       {"seed", result.seed},
                       {"replication", rep.replication},
                       {"replications", n},
                       {"makespan", report::quantize(rep.makespan)}};
  data.update(report::layout_data(sc, rep, opt));
  report::replay_data(sc, rep, opt, data);
  const std::string title = "sitesim report: " + xml_escape(sc.name);
  std::string page =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
      title + "</title>\n<style>\n" + report::report_css() +
      "</style>\n</head>\n<body>\n<header><h1>" + title + "</h1>\n<p class=\"note\">" +
      xml_escape(sc.description) + "</p>\n<p class=\"note\">Seed " + std::to_string(result.seed) +
      ", replication " + std::to_string(rep.replication) + " of " + std::to_string(n) +
      " shown.</p>\n" + summary_html(sc, rep) + "\n" + calendar_html(sc, rep) +
      thinning_html(data["thinning"]) + "\n</header>\n<main>" + kBody + "</main>\n";
  page += "<script type=\"application/json\" id=\"sitesim-data\">" + script_safe_json(data) +
          "</script>\n";
  page += "<script>\n" + report::report_js() + "</script>\n</body>\n</html>\n";
  return page;
}

std::string render_svg_page(const std::string& title, const std::string& svg,
                            const std::string& lead, const std::string& note) {
  std::string body = svg;
  if (body.rfind("<?xml", 0) == 0) {
    const std::size_t end = body.find("?>");
    body.erase(0, end == std::string::npos ? 0 : end + 2);
  }
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
         xml_escape(title) + "</title>\n<style>\n" + report::report_css() +
         "#reading { font-size: 17px; font-weight: 600; max-width: 1000px; "
         "}\n</style>\n</head>\n<body>\n<header><h1>" +
         xml_escape(title) + "</h1>" +
         (lead.empty() ? "" : "\n<p id=\"reading\">" + xml_escape(lead) + "</p>") +
         "</header>\n<main><section class=\"figure\">" + body +
         (note.empty() ? "" : "<p class=\"note\">" + xml_escape(note) + "</p>") +
         "</section></main>\n</body>\n</html>\n";
}

}  // namespace sitesim::cli
