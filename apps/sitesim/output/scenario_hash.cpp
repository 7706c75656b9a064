#include "scenario_hash.h"

#include <cstdint>
#include <cstdio>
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

std::string content_hash(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a offset basis and prime (64-bit)
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return std::string("fnv1a64:") + buf;
}

std::string scenario_hash(const activities::Scenario& scenario) {
  std::string bytes = bytes_of(scenario.file);
  for (const std::string& path : scenario.inputs) bytes += bytes_of(path);
  return content_hash(bytes);
}

}  // namespace sitesim::cli
