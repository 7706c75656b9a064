// site.geo: where the site lies on the earth (docs/scenario-format.md,
// "site.geo"), used by the GeoJSON outputs of `sitesim run`.
#include "number_text.h"
#include "scenario_parser.h"

#include <algorithm>
#include <cmath>

namespace sitesim::activities::detail {
namespace {

constexpr double kMaxGeoReach = 100'000.0;  // m

std::string fig(double v) { return significant_text(v, 15); }

}  // namespace

void ScenarioParser::site_geo(const Field& f) {
  if (!r_.expect_map(f, "site.geo")) return;
  GeoReference g;
  g.mark = mark_of(f.node);
  bool ok = true;
  const Field origin = r_.child(f, "origin");
  if (!r_.require(origin)) {
    ok = false;
  } else if (!origin.node.IsSequence() || origin.node.size() != 2) {
    r_.diags().error(origin.node, origin.path,
                     "expected [latitude, longitude] in degrees, found " + describe(origin.node));
    ok = false;
  } else {
    const Field lat = r_.item(origin, 0), lon = r_.item(origin, 1);
    const auto a = r_.number(lat), b = r_.number(lon);
    if (a && std::abs(*a) > 90.0) {
      r_.diags().error(lat.node, lat.path,
                       "latitude must be in [-90, 90] degrees (got " + fig(*a) + ")");
      ok = false;
    }
    if (b && std::abs(*b) > 180.0) {
      r_.diags().error(lon.node, lon.path,
                       "longitude must be in [-180, 180] degrees (got " + fig(*b) + ")");
      ok = false;
    }
    ok = ok && a && b;
    if (a) g.lat = *a;
    if (b) g.lon = *b;
  }
  if (const Field rot = r_.child(f, "rotation"); rot.present()) {
    const auto v = r_.number(rot);
    if (v && std::abs(*v) > 360.0) {
      r_.diags().error(rot.node, rot.path,
                       "rotation (the compass bearing of the site's +x axis) must be in [-360, "
                       "360] degrees (got " +
                           fig(*v) + ")");
      ok = false;
    }
    ok = ok && v;
    if (v) g.rotation = *v;
  }
  // The local projection works in metres: the scenario's unit must be one.
  g.metres_per_unit = label_metres(sc_.length_unit);
  if (g.metres_per_unit <= 0.0) {
    r_.diags().error(f.node, f.path,
                     "placing the site on the earth needs units.length to be a unit of length (m, "
                     "cm, mm, km, ft, "
                     "us-ft, in, yd, mi); got '" +
                         sc_.length_unit + "'");
    ok = false;
  }
  // A local projection stands for a site, not a country: within 100 km of
  // the origin the azimuthal equidistant projection's scale error stays
  // below 0.005%; much farther the site would wrap around the earth.
  if (ok && !sc_.site.boundary.empty()) {
    double far = 0.0;
    for (const Vec2& p : sc_.site.boundary) far = std::max(far, p.norm() * g.metres_per_unit);
    if (far > kMaxGeoReach) {
      r_.diags().error(f.node, f.path,
                       "the site reaches " + fig(std::ceil(far / 100.0) / 10.0) +
                           " km from site.geo.origin (its point (0, 0)); a site "
                           "placed on the earth must lie within " +
                           fig(kMaxGeoReach / 1000.0) + " km of it");
      ok = false;
    }
  }
  if (ok) sc_.site.geo = g;
}

}  // namespace sitesim::activities::detail
