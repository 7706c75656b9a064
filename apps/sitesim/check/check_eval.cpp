#include "check_eval.h"
#include "number_format.h"

#include "sitesim/activities/metric_catalogue.h"

#include <cmath>
#include <sstream>

namespace sitesim::cli {
namespace {

using nlohmann::ordered_json;

std::string show(double v) { return format_significant(v, 10); }

std::string keys_of(const ordered_json& node) {
  std::string out;
  for (const auto& [k, v] : node.items()) out += (out.empty() ? "" : ", ") + k;
  return out;
}

std::string describe(const activities::Expectation& e) {
  using K = activities::Expectation::Kind;
  switch (e.kind) {
    case K::exact:
      return "= " + show(e.value);
    case K::approx:
      return "~" + show(e.value) + " (rel " + show(e.rel) + ")";
    case K::range:
      if (e.min && e.max) return "in [" + show(*e.min) + ", " + show(*e.max) + "]";
      return e.min ? ">= " + show(*e.min) : "<= " + show(*e.max);
  }
  return "";
}

bool holds(const activities::Expectation& e, double got) {
  using K = activities::Expectation::Kind;
  switch (e.kind) {
    case K::exact:
      return std::abs(got - e.value) <= 1e-9 * std::max(1.0, std::abs(e.value));
    case K::approx:
      return std::abs(got - e.value) <= (e.value == 0.0 ? 1e-9 : e.rel * std::abs(e.value));
    case K::range:
      return (!e.min || got >= *e.min) && (!e.max || got <= *e.max);
  }
  return false;
}

}  // namespace

std::optional<double> lookup_metric(const ordered_json& summary, const std::string& path,
                                    std::string& why) {
  const ordered_json* node = &summary;
  std::string walked;
  // The catalogue splits the path (an entity id may hold dots: metric_catalogue.h).
  for (const std::string& part : activities::metric_path_parts(path)) {
    if (!node->is_object() || !node->contains(part)) {
      why = "unknown metric path '" + path + "': summary.json has no '" + part + "'" +
            (walked.empty() ? "" : " under '" + walked + "'") +
            (node->is_object() ? " (it has: " + keys_of(*node) + ")" : "");
      return std::nullopt;
    }
    node = &(*node)[part];
    walked += (walked.empty() ? "" : ".") + part;
  }
  if (node->is_object() && node->contains("mean")) node = &(*node)["mean"];
  if (node->is_boolean()) return node->get<bool>() ? 1.0 : 0.0;
  if (node->is_null()) {  // absent in every replication (a cut run's makespan, an unfinished activity's finish)
    why = "metric '" + path +
          "' does not exist in this run (null: run.horizon cut the schedule short before it; "
          "raise run.horizon, or expect finished: true / finished_fraction)";
    return std::nullopt;
  }
  if (node->is_number()) return node->get<double>();
  why = "metric path '" + path + "' names a " + std::string(node->type_name()) + ", not a number";
  return std::nullopt;
}

CheckOutcome evaluate(const activities::Expectation& e, const ordered_json& summary) {
  CheckOutcome out{e.metric, describe(e), std::nullopt, false, ""};
  out.got = lookup_metric(summary, e.metric, out.message);
  if (!out.got) return out;
  out.pass = holds(e, *out.got);
  if (!out.pass) out.message = e.metric + ": expected " + out.expected + ", got " + show(*out.got);
  return out;
}

}  // namespace sitesim::cli
