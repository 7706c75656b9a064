#pragma once
// Evaluating a scenario's `expect:` block against its summary.json
// (docs/cli.md).

#include "sitesim/activities/scenario.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace sitesim::cli {

/// The outcome of one expectation.
struct CheckOutcome {
  std::string metric;         ///< the path as written
  std::string expected;       ///< human form: "= 3", "in [1, 2]", ">= 10", "~3600 (rel 0.05)"
  std::optional<double> got;  ///< nullopt when the path names no number
  bool pass = false;
  std::string message;  ///< why it failed ("" when it passed)
};

/// Looks up a dotted path in summary.json. A path ending at a
/// `{mean, sd, ci95}` object means its mean (`makespan` = `makespan.mean`);
/// `true`/`false` read as 1/0. Returns nullopt and sets `why` otherwise.
std::optional<double> lookup_metric(const nlohmann::ordered_json& summary, const std::string& path,
                                    std::string& why);

/// Checks one expectation: exact within 1e-9 relative (summary.json rounds
/// to 15 significant digits), range min <= got <= max (either bound
/// optional), approx |got - value| <= rel * |value| (or 1e-9 when value is 0).
CheckOutcome evaluate(const activities::Expectation& e, const nlohmann::ordered_json& summary);

}  // namespace sitesim::cli
