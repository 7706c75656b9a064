#include "geo_projection.h"

#include "number_format.h"

#include <proj.h>

#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sitesim::cli {
namespace {

std::string num(double v) { return format_number(v); }

double read_back(double v) {
  const std::string s = format_number(v);
  double out = 0.0;
  std::from_chars(s.data(), s.data() + s.size(), out);
  return out;
}

// 1e-9 degree: about 0.1 mm on the ground, finer than any site drawing.
double round_degrees(double v) {
  const double r = std::round(v * 1e9) / 1e9;
  return r == 0.0 ? 0.0 : r;  // no -0
}

}  // namespace

struct SiteProjection::Context {
  PJ_CONTEXT* ctx = nullptr;
  ~Context() {
    if (ctx) proj_context_destroy(ctx);
  }
};

std::string site_pipeline(const activities::GeoReference& g) {
  // +x along the bearing b (clockwise from north), +y 90 degrees to its left:
  // east = m (x sin b - y cos b), north = m (x cos b + y sin b).
  const double m = g.metres_per_unit;
  double s = 0.0, c = 0.0;
  // Whole quarter turns exactly (no 6e-17 in the pipeline for rotation 90).
  const double quarter = g.rotation / 90.0;
  if (quarter == std::round(quarter)) {
    const long q = ((static_cast<long>(quarter) % 4) + 4) % 4;
    s = q == 1 ? 1.0 : q == 3 ? -1.0 : 0.0;
    c = q == 0 ? 1.0 : q == 2 ? -1.0 : 0.0;
  } else {
    const double b = g.rotation * std::numbers::pi / 180.0;
    s = std::sin(b);
    c = std::cos(b);
  }
  return "+proj=pipeline +step +proj=affine +s11=" + num(m * s) + " +s12=" + num(-m * c) +
         " +s21=" + num(m * c) + " +s22=" + num(m * s) +
         " +step +inv +proj=aeqd +lat_0=" + num(g.lat) + " +lon_0=" + num(g.lon) +
         " +ellps=WGS84 +step +proj=unitconvert +xy_in=rad +xy_out=deg";
}

SiteProjection::SiteProjection(const std::optional<activities::GeoReference>& geo)
    : ctx_(new Context) {
  if (!geo) return;
  pipeline_ = site_pipeline(*geo);
  ctx_->ctx = proj_context_create();
  proj_log_level(ctx_->ctx, PJ_LOG_NONE);
  PJ* pj = proj_create(ctx_->ctx, pipeline_.c_str());
  if (!pj) {
    throw std::runtime_error("PROJ refused the site's projection '" + pipeline_ + "': " +
                             proj_context_errno_string(ctx_->ctx, proj_context_errno(ctx_->ctx)));
  }
  pj_ = pj;
}

SiteProjection::~SiteProjection() {
  if (pj_) proj_destroy(static_cast<PJ*>(pj_));
}

std::array<double, 2> SiteProjection::operator()(const activities::Vec2& p) const {
  if (!pj_) return {read_back(p.x()), read_back(p.y())};
  const PJ_COORD out = proj_trans(static_cast<PJ*>(pj_), PJ_FWD, proj_coord(p.x(), p.y(), 0, 0));
  if (!std::isfinite(out.xy.x) || !std::isfinite(out.xy.y))
    throw std::runtime_error("PROJ could not place site point (" + num(p.x()) + ", " + num(p.y()) +
                             ") on the earth (too far from site.geo.origin)");
  return {round_degrees(out.lp.lam), round_degrees(out.lp.phi)};
}

}  // namespace sitesim::cli
