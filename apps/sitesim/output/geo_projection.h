#pragma once
// Site coordinates to GeoJSON positions (docs/cli.md "GeoJSON outputs").
// With site.geo: WGS84 longitude/latitude in degrees (RFC 7946), through a
// PROJ pipeline: the site's axes turned to east/north by site.geo.rotation
// and scaled to metres, then the inverse of an azimuthal equidistant
// projection centred on site.geo.origin. Without it: the site's own x, y.

#include "sitesim/activities/scenario.h"

#include <array>
#include <memory>
#include <optional>
#include <string>

namespace sitesim::cli {

class SiteProjection {
 public:
  /// Throws std::runtime_error when PROJ refuses the pipeline.
  explicit SiteProjection(const std::optional<activities::GeoReference>& geo);
  ~SiteProjection();
  SiteProjection(const SiteProjection&) = delete;
  SiteProjection& operator=(const SiteProjection&) = delete;

  /// True with site.geo: positions are [longitude, latitude].
  bool geographic() const { return pj_ != nullptr; }
  /// The PROJ pipeline used ("" without site.geo), written into the files.
  const std::string& pipeline() const { return pipeline_; }
  /// [lon, lat] rounded to 1e-9 degree with site.geo; else [x, y] exactly as
  /// the CSVs write them (format_number read back).
  std::array<double, 2> operator()(const activities::Vec2& p) const;

 private:
  std::string pipeline_;
  struct Context;
  std::unique_ptr<Context> ctx_;
  void* pj_ = nullptr;  ///< PJ*; void here so that proj.h stays out of the header
};

/// The site's PROJ pipeline for `geo` (site units in, degrees lon/lat out).
std::string site_pipeline(const activities::GeoReference& geo);

}  // namespace sitesim::cli
