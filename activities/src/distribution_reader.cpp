// Reading the format's distributions: a fixed duration, or a one-key map
// {exponential|uniform|triangular|normal|lognormal|pert: {parameters}}.
#include "yaml_reader.h"

#include <cmath>
#include <sstream>

namespace sitesim::activities::detail {
namespace {

using Kind = Distribution::Kind;

struct KindSpec {
  const char* name;
  Kind kind;
  std::vector<const char*> params;
};

const std::vector<KindSpec>& kinds() {
  static const std::vector<KindSpec> all{
      {"exponential", Kind::exponential, {"mean"}},
      {"uniform", Kind::uniform, {"min", "max"}},
      {"triangular", Kind::triangular, {"min", "mode", "max"}},
      {"normal", Kind::normal, {"mean", "sd"}},
      {"lognormal", Kind::lognormal, {"mean", "sd"}},
      {"pert", Kind::pert, {"min", "mode", "max"}},
  };
  return all;
}

std::string fmt(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

// The lognormal's underlying mu and sigma as the engine derives them
// (engine/src/distributions.cpp): a tiny mean squared underflows and a huge
// sd / mean overflows, which would make every sample NaN. Standard normal
// draws stay within 13 in magnitude, so the extreme samples are checked too.
bool lognormal_representable(double mean, double sd) {
  if (sd == 0.0) return true;
  const double mean2 = mean * mean;
  const double sigma2 = std::log(1.0 + (sd * sd) / mean2);
  const double mu = std::log(mean) - 0.5 * sigma2;
  if (!std::isnormal(mean2) || !std::isfinite(sigma2) || !std::isfinite(mu)) return false;
  const double spread = 13.0 * std::sqrt(sigma2);
  return std::isfinite(std::exp(mu + spread)) && std::isnormal(std::exp(mu - spread));
}

// Parameter constraints per kind; records an error and returns false when violated.
// With every parameter a duration (0 or 1e-12 .. 1e12 s) the samples of the
// other kinds are finite: at most about 40 * 1e12 (exponential, normal).
bool check(Diagnostics& d, const Field& f, const KindSpec& spec, const double* p) {
  auto fail = [&](const std::string& m) {
    d.error(f.node, f.path + "." + spec.name, m);
    return false;
  };
  switch (spec.kind) {
    case Kind::exponential:
      return p[0] > 0.0 || fail("mean must be positive (got " + fmt(p[0]) + ")");
    case Kind::uniform:
      return p[0] <= p[1] ||
             fail("needs min <= max (got min " + fmt(p[0]) + ", max " + fmt(p[1]) + ")");
    case Kind::triangular:
    case Kind::pert:
      if (!(p[0] <= p[1] && p[1] <= p[2]))
        return fail("needs min <= mode <= max (got " + fmt(p[0]) + ", " + fmt(p[1]) + ", " +
                    fmt(p[2]) + ")");
      return p[0] < p[2] ||
             fail("needs min < max (got both " + fmt(p[0]) + "); use a fixed value instead");
    case Kind::normal:
      return p[1] >= 0.0 || fail("sd must not be negative (got " + fmt(p[1]) + ")");
    case Kind::lognormal:
      if (!(p[0] > 0.0)) return fail("mean must be positive (got " + fmt(p[0]) + ")");
      if (!(p[1] >= 0.0)) return fail("sd must not be negative (got " + fmt(p[1]) + ")");
      return lognormal_representable(p[0], p[1]) ||
             fail("mean " + fmt(p[0]) + " and sd " + fmt(p[1]) +
                  " give samples a double cannot hold");
    case Kind::fixed:
      return true;
  }
  return true;
}

}  // namespace

std::optional<Distribution> Reader::distribution(const Field& f) {
  if (f.node.IsScalar()) {
    auto v = duration(f);
    if (!v) return std::nullopt;
    return Distribution::fixed(*v);
  }
  if (f.node.IsMap()) return distribution_map(f);
  d_.error(f.blame(), f.path,
           "expected a duration or a distribution such as {exponential: {mean: 2min}}, found " +
               describe(f.node));
  return std::nullopt;
}

std::optional<Distribution> Reader::distribution_map(const Field& f) {
  std::vector<std::string> names;
  for (const auto& k : kinds()) names.push_back(k.name);
  if (f.node.size() != 1) {
    d_.error(f.node, f.path,
             "a distribution has exactly one key (exponential, uniform, triangular, normal, "
             "lognormal or pert), found " +
                 std::to_string(f.node.size()));
    return std::nullopt;
  }
  const auto kv = *f.node.begin();
  const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "";
  const KindSpec* spec = nullptr;
  for (const auto& k : kinds())
    if (key == k.name) spec = &k;
  if (!spec) {
    std::string msg = "unknown distribution '" + key + "'";
    if (auto hint = closest_match(key, names); !hint.empty())
      msg += " (did you mean '" + hint + "'?)";
    else
      msg += " (expected exponential, uniform, triangular, normal, lognormal or pert)";
    d_.error(kv.first, f.path, msg);
    return std::nullopt;
  }
  const Field body{kv.second, f.path + "." + key, f.node};
  if (!body.node.IsMap()) {
    d_.error(body.blame(), body.path, "expected a map of parameters, found " + describe(body.node));
    return std::nullopt;
  }
  std::vector<std::string> allowed(spec->params.begin(), spec->params.end());
  for (const auto& p : body.node) {
    const std::string pk = p.first.IsScalar() ? p.first.Scalar() : "?";
    if (std::find(allowed.begin(), allowed.end(), pk) != allowed.end()) continue;
    std::string msg = "unknown parameter '" + pk + "' of " + key;
    if (auto hint = closest_match(pk, allowed); !hint.empty())
      msg += " (did you mean '" + hint + "'?)";
    d_.error(p.first, body.path + "." + pk, msg);
  }
  double values[3] = {0.0, 0.0, 0.0};
  bool ok = true;
  for (std::size_t i = 0; i < spec->params.size(); ++i) {
    const Field pf = child(body, spec->params[i]);
    if (!require(pf)) {
      ok = false;
      continue;
    }
    // Parameters accept duration strings; `normal`'s mean may not be negative either
    // (durations are non-negative), which duration() enforces.
    auto v = duration(pf);
    if (v)
      values[i] = *v;
    else
      ok = false;
  }
  if (!ok || !check(d_, f, *spec, values)) return std::nullopt;
  return Distribution{spec->kind, values[0], values[1], values[2]};
}

}  // namespace sitesim::activities::detail
