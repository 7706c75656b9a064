#include "junit_xml.h"

#include <sstream>

namespace sitesim::cli {
namespace {

struct Counts {
  std::size_t tests = 0, failures = 0, errors = 0, skipped = 0;
};

Counts count(const ScenarioCheck& c) {
  Counts n;
  if (!c.loaded) return {1, 0, 1, 0};
  if (c.outcomes.empty()) return {1, 0, 0, 1};
  for (const auto& o : c.outcomes) {
    ++n.tests;
    if (!o.pass) ++n.failures;
  }
  return n;
}

std::string attrs(const Counts& n) {
  return " tests=\"" + std::to_string(n.tests) + "\" failures=\"" + std::to_string(n.failures) +
         "\" errors=\"" + std::to_string(n.errors) + "\" skipped=\"" + std::to_string(n.skipped) +
         "\"";
}

void suite(std::ostringstream& o, const ScenarioCheck& c) {
  const std::string cls = xml_escape(c.file);
  o << "  <testsuite name=\"" << cls << "\"" << attrs(count(c)) << ">\n";
  if (!c.loaded) {
    o << "    <testcase classname=\"" << cls
      << "\" name=\"load\">\n      <error message=\"the scenario does not load\">"
      << xml_escape(c.diagnostics) << "</error>\n    </testcase>\n";
  } else if (c.outcomes.empty()) {
    o << "    <testcase classname=\"" << cls
      << "\" name=\"expect\">\n      <skipped message=\"no expect: block\"/>\n"
      << "    </testcase>\n";
  }
  for (const auto& r : c.outcomes) {
    o << "    <testcase classname=\"" << cls << "\" name=\""
      << xml_escape(r.metric + " " + r.expected) << "\"";
    if (r.pass) {
      o << "/>\n";
      continue;
    }
    o << ">\n      <failure message=\"" << xml_escape(r.message) << "\"/>\n    </testcase>\n";
  }
  o << "  </testsuite>\n";
}

}  // namespace

std::string junit_xml(const std::vector<ScenarioCheck>& checks) {
  Counts total;
  for (const auto& c : checks) {
    const Counts n = count(c);
    total = {total.tests + n.tests, total.failures + n.failures, total.errors + n.errors,
             total.skipped + n.skipped};
  }
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"sitesim check\""
    << attrs(total) << ">\n";
  for (const auto& c : checks) suite(o, c);
  o << "</testsuites>\n";
  return o.str();
}

}  // namespace sitesim::cli
