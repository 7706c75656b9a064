#include "quantize.h"

#include <algorithm>
#include <cmath>

namespace sitesim::planning::detail {

Quantizer::Quantizer(const Vec2& lo, const Vec2& hi) : centre_(0.5 * (lo + hi)) {
  // 2^29 leaves a factor of 4 below INT32_MAX, so points a little outside the
  // box (rounding) and the builder's differences still fit.
  const double half = std::max({0.5 * (hi.x() - lo.x()), 0.5 * (hi.y() - lo.y()), 1e-9});
  scale_ = std::ldexp(1.0, 29) / half;
}

std::int32_t Quantizer::x(double v) const {
  return static_cast<std::int32_t>(std::llround((v - centre_.x()) * scale_));
}

std::int32_t Quantizer::y(double v) const {
  return static_cast<std::int32_t>(std::llround((v - centre_.y()) * scale_));
}

Vec2 Quantizer::to_site(double gx, double gy) const {
  return {gx / scale_ + centre_.x(), gy / scale_ + centre_.y()};
}

}  // namespace sitesim::planning::detail
