#include "sweep_spec.h"

#include "cli_util.h"

#include <charconv>
#include <set>

namespace sitesim::cli {
namespace {

bool parse_integer(const std::string& s, long long& out) {
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return !s.empty() && ec == std::errc() && ptr == s.data() + s.size();
}

bool parse_size(const std::string& s, std::size_t& out) {
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return !s.empty() && ec == std::errc() && ptr == s.data() + s.size();
}

// `lo..hi` -> lo, lo + 1, ..., hi.
std::vector<std::string> expand_range(const std::string& spec, const std::string& text,
                                      std::size_t dots) {
  long long lo = 0, hi = 0;
  const std::string a = text.substr(0, dots), b = text.substr(dots + 2);
  if (!parse_integer(a, lo) || !parse_integer(b, hi))
    throw UsageError("--set " + spec + ": a range lo..hi needs integer bounds (got '" + text +
                     "')");
  if (lo > hi)
    throw UsageError("--set " + spec + ": empty range " + text + " (lo must not exceed hi)");
  if (hi - lo >= 1000000)
    throw UsageError("--set " + spec + ": range " + text + " has more than 1000000 values");
  std::vector<std::string> out;
  for (long long v = lo; v <= hi; ++v) out.push_back(std::to_string(v));
  return out;
}

std::vector<std::string> split_list(const std::string& spec, const std::string& text) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i < text.size() && text[i] != ',') continue;
    const std::string item = text.substr(begin, i - begin);
    if (item.empty())
      throw UsageError("--set " + spec + ": empty value in the list '" + text + "'");
    out.push_back(item);
    begin = i + 1;
  }
  return out;
}

}  // namespace

SweepAxis parse_axis(const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0)
    throw UsageError("--set expects KEY=VALUES such as fleets.trucks.count=1..8 (got '" + spec +
                     "')");
  SweepAxis axis{spec, spec.substr(0, eq), {}};
  const std::string text = spec.substr(eq + 1);
  if (text.empty()) throw UsageError("--set " + spec + ": no values after '='");
  const auto dots = text.find("..");
  axis.values = dots != std::string::npos && text.find(',') == std::string::npos
                    ? expand_range(spec, text, dots)
                    : split_list(spec, text);
  return axis;
}

std::size_t SweepPlan::variants() const {
  std::size_t n = 1;
  for (const auto& a : axes) n *= a.values.size();
  return n;
}

std::vector<std::string> SweepPlan::values_of(std::size_t variant) const {
  std::vector<std::string> out(axes.size());
  for (std::size_t i = axes.size(); i-- > 0;) {
    out[i] = axes[i].values[variant % axes[i].values.size()];
    variant /= axes[i].values.size();
  }
  return out;
}

std::vector<activities::Override> SweepPlan::overrides_of(std::size_t variant) const {
  const auto values = values_of(variant);
  std::vector<activities::Override> out;
  for (std::size_t i = 0; i < axes.size(); ++i) out.push_back({axes[i].key, values[i]});
  return out;
}

std::vector<std::string> SweepPlan::keys() const {
  std::vector<std::string> out;
  for (const auto& a : axes) out.push_back(a.key);
  return out;
}

std::vector<std::string> SweepPlan::specs() const {
  std::vector<std::string> out;
  for (const auto& a : axes) out.push_back(a.spec);
  return out;
}

SweepPlan make_plan(const std::vector<std::string>& specs, int replications, std::size_t max_runs) {
  if (specs.empty()) throw UsageError("a sweep needs at least one --set KEY=VALUES");
  if (replications < 1)
    throw UsageError("a sweep needs at least 1 replication (got " + std::to_string(replications) +
                     ")");
  SweepPlan plan;
  plan.replications = replications;
  std::set<std::string> seen;
  for (const auto& s : specs) {
    plan.axes.push_back(parse_axis(s));
    if (!seen.insert(plan.axes.back().key).second)
      throw UsageError("--set " + plan.axes.back().key + " is given twice (sweep each key once)");
  }
  // Divide instead of multiplying so that a huge product cannot overflow.
  std::size_t runs = static_cast<std::size_t>(replications);
  for (const auto& a : plan.axes) {
    if (a.values.size() > max_runs / runs)
      throw UsageError("the sweep has more than " + std::to_string(max_runs) + " runs");
    runs *= a.values.size();
  }
  return plan;
}

RunId run_id(const SweepPlan& plan, std::size_t index) {
  const auto r = static_cast<std::size_t>(plan.replications);
  return {index, index / r, static_cast<int>(index % r)};
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  if (slash == std::string::npos || !parse_size(text.substr(0, slash), s.k) ||
      !parse_size(text.substr(slash + 1), s.n))
    throw UsageError("--shard expects K/N with integers, e.g. 2/8 (got '" + text + "')");
  if (s.n < 1 || s.k < 1 || s.k > s.n)
    throw UsageError("--shard " + text + " is out of range (K must be between 1 and N, N >= 1)");
  return s;
}

}  // namespace sitesim::cli
