#include "scenario_hash.h"

#include "sweep_record.h"

#include <fstream>
#include <sstream>

namespace sitesim::cli {

namespace {
std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

std::string scenario_hash(const activities::Scenario& scenario) {
  std::string bytes = bytes_of(scenario.file);
  for (const std::string& path : scenario.inputs) bytes += bytes_of(path);
  return content_hash(bytes);
}

}  // namespace sitesim::cli
