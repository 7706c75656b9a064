#include "console_text.h"
#include "cli_util.h"

#include "command.h"
#include "sitesim/activities/limits.h"
#include "sitesim/activities/loader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iostream>

namespace sitesim::cli {

bool Args::flag(const std::string& name) const {
  return std::find(flags_.begin(), flags_.end(), name) != flags_.end();
}

std::optional<std::string> Args::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end() || it->second.empty()) return std::nullopt;
  return it->second.back();
}

std::vector<std::string> Args::values(const std::string& name) const {
  auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

std::string Args::required(const std::string& name) const {
  auto v = value(name);
  if (!v) throw UsageError("missing required option --" + name);
  return *v;
}

std::optional<std::string> Args::output(const std::string& name) const {
  auto v = value(name);
  // An empty path would resolve against the current directory (or "/" for "DIR/file" forms).
  if (v && v->empty()) throw UsageError("--" + name + " expects a path (got an empty one)");
  return v;
}

std::string Args::required_output(const std::string& name) const {
  if (!value(name)) throw UsageError("missing required option --" + name);
  return *output(name);
}

long long Args::integer(const std::string& name, long long fallback, long long min_value) const {
  auto v = value(name);
  if (!v) return fallback;
  long long out = 0;
  auto [ptr, ec] = std::from_chars(v->data(), v->data() + v->size(), out);
  if (ec != std::errc() || ptr != v->data() + v->size()) {
    throw UsageError("--" + name + " expects an integer (got '" + *v + "')");
  }
  if (out < min_value) {
    throw UsageError("--" + name + " must be at least " + std::to_string(min_value) + " (got " +
                     *v + ")");
  }
  return out;
}

int replications_option(const Args& args) {
  const long long r = args.integer("replications", 1, 1);
  if (r > activities::limits::kMaxReplications) {
    throw UsageError("--replications must be at most " +
                     std::to_string(activities::limits::kMaxReplications) + " (got " +
                     std::to_string(r) + "), as run.replications");
  }
  return static_cast<int>(r);
}

int jobs_option(const Args& args) {
  const long long j = args.integer("jobs", 1, 1);
  if (j > kMaxJobs) {
    throw UsageError(
        "--jobs must be at most " + std::to_string(kMaxJobs) + " (got " + std::to_string(j) +
        "): each job is a thread, and more than the machine's cores only adds overhead");
  }
  return static_cast<int>(j);
}

double Args::number(const std::string& name, double fallback) const {
  auto v = value(name);
  if (!v) return fallback;
  double out = 0;
  auto [ptr, ec] = std::from_chars(v->data(), v->data() + v->size(), out);
  if (ec != std::errc() || ptr != v->data() + v->size() || !std::isfinite(out)) {
    throw UsageError("--" + name + " expects a finite number (got '" + *v + "')");
  }
  return out;
}

activities::Scenario load_or_exit(const std::string& path, bool quiet) {
  activities::LoadResult result = activities::load_scenario_file(path);
  for (const auto& d : result.diagnostics) {
    if (d.severity == activities::Diagnostic::Severity::error || !quiet)
      std::cerr << console_text(d.to_string()) << "\n";
  }
  if (!result.scenario) throw ExitWith{kExitBadInput};
  return std::move(*result.scenario);
}

planning::Vec2 parse_point(const activities::Scenario& scenario, const std::string& text,
                           const std::string& option) {
  if (const auto* p = scenario.site.point(text)) return p->xy;
  const auto comma = text.find(',');
  if (comma != std::string::npos) {
    double x = 0, y = 0;
    const char* b = text.data();
    auto r1 = std::from_chars(b, b + comma, x);
    auto r2 = std::from_chars(b + comma + 1, b + text.size(), y);
    if (r1.ec == std::errc() && r1.ptr == b + comma && r2.ec == std::errc() &&
        r2.ptr == b + text.size() && std::isfinite(x) && std::isfinite(y)) {
      return {x, y};
    }
  }
  std::string names;
  for (const auto& p : scenario.site.points) names += (names.empty() ? "" : ", ") + p.name;
  throw UsageError("--" + option + " expects a point name (" +
                   (names.empty() ? "none defined" : names) + ") or x,y (got '" + text + "')");
}

}  // namespace sitesim::cli
