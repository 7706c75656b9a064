#include "check_run.h"
#include "number_format.h"
#include "check_sweep.h"

#include "sitesim/activities/parallel.h"

#include "cli_util.h"
#include "console_text.h"
#include "file_kind.h"
#include "run_outputs.h"

#include "sitesim/activities/loader.h"
#include "sitesim/activities/runner.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace sitesim::cli {
namespace fs = std::filesystem;
namespace {

bool is_scenario(const fs::path& p) { return p.extension() == ".yaml" || p.extension() == ".yml"; }

ScenarioCheck check_one(const std::string& file) {
  ScenarioCheck c;
  c.file = file;
  // Opening a FIFO would block the suite: such entries are reported, never read.
  if (const std::string kind = special_file_kind(file); !kind.empty()) {
    c.diagnostics = file + ": error: not a scenario file: it is " + kind + "\n";
    return c;
  }
  const auto t0 = std::chrono::steady_clock::now();
  activities::LoadResult r = activities::load_scenario_file(file);
  for (const auto& d : r.diagnostics)
    if (d.severity == activities::Diagnostic::Severity::error)
      c.diagnostics += d.to_string() + "\n";
  if (!r.scenario) return c;
  c.loaded = true;
  c.name = r.scenario->name;
  if (r.scenario->expect_sweep) {
    try {
      c.outcomes = check_sweep(file, *r.scenario);
    } catch (const std::runtime_error& e) {  // the sweep cannot be set up: bad input, located
      c.loaded = false;
      c.diagnostics = std::string(e.what()) + "\n";
      return c;
    }
  }
  if (!r.scenario->expect.empty()) {
    // One thread per scenario: the suite is parallel across files. Streamed:
    // only the figures are needed, not the replications' records.
    activities::RunOptions opts;
    opts.bodies_of = -1;  // expectations read figures only
    const activities::RunResult result =
        activities::run_scenario(*r.scenario, opts, [](activities::ReplicationResult&&) {});
    const auto summary = summary_json(*r.scenario, result);
    for (const auto& e : r.scenario->expect) c.outcomes.push_back(evaluate(e, summary));
  }
  c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return c;
}

std::string cell(const std::string& s, std::size_t width) {
  return s.size() > width ? s.substr(0, width - 3) + "..." : s;
}

}  // namespace

bool ScenarioCheck::failed() const {
  return std::any_of(outcomes.begin(), outcomes.end(),
                     [](const CheckOutcome& o) { return !o.pass; });
}

std::vector<std::string> collect_scenarios(const std::vector<std::string>& paths) {
  std::vector<std::string> out;
  for (const auto& p : paths) {
    std::error_code ec;
    if (!fs::exists(p) && !fs::is_symlink(fs::symlink_status(p, ec)))
      throw UsageError("no such file or directory: " + p);
    if (!fs::is_directory(p)) {
      out.push_back(p);
      continue;
    }
    std::vector<std::string> found;
    for (const auto& e : fs::recursive_directory_iterator(p)) {
      if (e.is_directory() && !e.is_symlink()) continue;
      const std::string kind = special_file_kind(e.path().string());
      // A *.yaml that is not a regular file is an error of the suite (check_one
      // reports it); any other special entry gets a warning line.
      if (is_scenario(e.path()))
        found.push_back(e.path().string());
      else if (!kind.empty())
        std::cerr << "sitesim check: warning: " << console_text(e.path().string())
                  << ": skipped: it is " << kind << "\n";
    }
    if (found.empty()) throw UsageError("no scenario files (*.yaml, *.yml) under " + p);
    std::sort(found.begin(), found.end());
    out.insert(out.end(), found.begin(), found.end());
  }
  return out;
}

std::vector<ScenarioCheck> check_all(
    const std::vector<std::string>& files, int jobs,
    const std::function<void(std::size_t, std::size_t)>& progress) {
  std::vector<ScenarioCheck> out(files.size());
  activities::parallel_for(
      files.size(), jobs,
      [&](std::size_t i) {
        try {
          out[i] = check_one(files[i]);
        } catch (const std::exception& e) {
          // An internal failure of one scenario is reported for it, not a crash of the suite.
          out[i].file = files[i];
          out[i].diagnostics = files[i] + ": error: " + e.what() + "\n";
        }
      },
      progress);
  return out;
}

std::string check_table(const std::vector<ScenarioCheck>& checks) {
  std::ostringstream o;
  o << std::left << std::setw(36) << "scenario" << std::setw(34) << "metric" << std::setw(24)
    << "expected" << std::setw(16) << "got"
    << "result\n";
  for (const ScenarioCheck& c : checks) {
    const std::string file = cell(fs::path(c.file).filename().string(), 35);
    if (!c.loaded) {
      o << std::setw(36) << file << std::setw(74) << "(does not load: see the diagnostics)"
        << "ERROR\n";
      continue;
    }
    if (c.outcomes.empty())
      o << std::setw(36) << file << std::setw(74) << "(no expect: block)"
        << "none\n";
    for (const CheckOutcome& r : c.outcomes) {
      o << std::setw(36) << file << std::setw(34) << cell(r.metric, 33) << std::setw(24)
        << cell(r.expected, 23) << std::setw(16) << (r.got ? format_significant(*r.got, 8) : "?")
        << (r.pass ? "pass" : "FAIL") << "\n";
    }
  }
  return o.str();
}

}  // namespace sitesim::cli
