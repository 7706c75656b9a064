// write_report: kept apart from the renderer so the renderer's tests need no CLI plumbing.
#include "cli_util.h"
#include "report_html.h"

namespace sitesim::cli {

void write_report(const activities::Scenario& scenario, const activities::RunResult& result,
                  const std::string& dir, const ReportOptions& options) {
  write_file_atomic(dir + "/report.html", render_report_html(scenario, result, options));
}

}  // namespace sitesim::cli
