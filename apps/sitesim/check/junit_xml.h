#pragma once

#include "xml_text.h"
// JUnit XML for CI systems (Jenkins, GitLab, GitHub test reporters): one
// <testsuite> per scenario file, one <testcase> per expectation.

#include "check_run.h"

#include <string>
#include <vector>

namespace sitesim::cli {

/// The XML document. A failed expectation is a <failure>, a scenario that does
/// not load an <error>, a scenario without `expect:` one <skipped> case.
/// No timings, so the same suite gives the same bytes.
std::string junit_xml(const std::vector<ScenarioCheck>& checks);

}  // namespace sitesim::cli
