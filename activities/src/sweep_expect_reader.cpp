// expect.sweep: trends over the variants of a one-key sweep (docs/scenario-format.md 13.1).
#include "scenario_parser.h"

#include "sitesim/activities/limits.h"

#include <algorithm>

namespace sitesim::activities::detail {

void ScenarioParser::sweep_expect(const Field& f) {
  if (!r_.expect_map(f, "expect.sweep")) return;
  SweepExpectation sw;
  bool ok = true;
  const Field set = r_.child(f, "set");
  if (r_.require(set)) {
    sw.mark = mark_of(set.node);
    const auto spec = r_.string(set);
    const std::size_t eq = spec ? spec->find('=') : std::string::npos;
    if (spec && (eq == 0 || eq == std::string::npos || eq + 1 == spec->size())) {
      r_.diags().error(set.node, set.path,
                       "expected one sweep axis KEY=VALUES (as after --set), e.g. "
                       "'fleets.trucks.count=1..8', found '" +
                           *spec + "'");
      ok = false;
    }
    if (spec) sw.set = *spec;
    ok = ok && spec.has_value();
  } else {
    ok = false;
  }
  if (const Field reps = r_.child(f, "replications"); reps.present()) {
    const auto v = r_.integer(reps, 1, limits::kMaxReplications);
    if (v) sw.replications = static_cast<int>(*v);
    ok = ok && v.has_value();
  }
  const Field trends = r_.child(f, "trends");
  if (!r_.require(trends) || !r_.expect_sequence(trends, 1)) return;
  for (std::size_t i = 0; i < trends.node.size(); ++i) {
    auto t = sweep_trend(r_.item(trends, i));
    if (t) sw.trends.push_back(*t);
    ok = ok && t.has_value();
  }
  if (ok) sc_.expect_sweep = std::move(sw);
}

std::optional<SweepTrend> ScenarioParser::sweep_trend(const Field& f) {
  if (!r_.expect_map(f, "expect.sweep.trends.*")) return std::nullopt;
  SweepTrend t;
  t.mark = mark_of(f.node);
  const Field metric = r_.child(f, "metric"), trend = r_.child(f, "trend");
  if (!r_.require(metric) || !r_.require(trend)) return std::nullopt;
  const auto m = r_.string(metric);
  if (!m) return std::nullopt;
  const std::string root = m->substr(0, m->find('.'));
  if (std::find(kSummaryRoots.begin(), kSummaryRoots.end(), root) == kSummaryRoots.end()) {
    std::string msg = "unknown metric '" + *m + "' (a sweep.csv metric, a path into summary.json";
    if (auto hint = closest_match(root, kSummaryRoots); !hint.empty())
      msg += "; did you mean '" + hint + "'?";
    r_.diags().error(metric.node, metric.path, msg + ")");
    return std::nullopt;
  }
  if (const std::string defect = clock_metric_defect(*m); !defect.empty()) {
    r_.diags().error(metric.node, metric.path, defect);
    return std::nullopt;
  }
  t.metric = *m;
  const auto dir = r_.choice(trend, {"increasing", "decreasing"});
  if (!dir) return std::nullopt;
  t.increasing = *dir == "increasing";
  if (const Field rho = r_.child(f, "spearman"); rho.present()) {
    const auto v = r_.number(rho);
    if (!v) return std::nullopt;
    if (*v < -1.0 || *v > 1.0) {
      r_.diags().error(rho.node, rho.path,
                       "a rank correlation is between -1 and 1 (got " + rho.node.Scalar() + ")");
      return std::nullopt;
    }
    t.spearman = *v;
  }
  if (const Field over = r_.child(f, "over"); over.present()) {
    if (!r_.expect_sequence(over, 2)) return std::nullopt;
    if (over.node.size() != 2) {
      r_.diags().error(over.node, over.path,
                       "expected [LOW, HIGH], the swept values the trend covers");
      return std::nullopt;
    }
    t.over_lo = r_.number(r_.item(over, 0));
    t.over_hi = r_.number(r_.item(over, 1));
    if (!t.over_lo || !t.over_hi) return std::nullopt;
    if (*t.over_lo > *t.over_hi) {
      r_.diags().error(over.node, over.path, "LOW must not exceed HIGH");
      return std::nullopt;
    }
  }
  return t;
}

}  // namespace sitesim::activities::detail
