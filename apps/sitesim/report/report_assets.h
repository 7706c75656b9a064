#pragma once
// The page's CSS and JS, embedded at build time from apps/sitesim/report/report_assets/
// (report_sources.cmake generates their definitions into the build tree).

#include <string>

namespace sitesim::cli::report {

/// report_assets/report.css, verbatim.
const std::string& report_css();
/// report_assets/report.js, verbatim.
const std::string& report_js();

}  // namespace sitesim::cli::report
