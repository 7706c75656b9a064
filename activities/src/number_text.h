#pragma once
// A number written in an imported file's text (a DXF group's value, a P6
// duration): the whole text one finite decimal, an optional leading '+'.
// Private to activities.

#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>
#include <system_error>

namespace sitesim::activities::detail {

/// The number, or nullopt when the text is empty, has anything else around
/// it, or is out of range, infinite or NaN.
inline std::optional<double> finite_number(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
    return std::nullopt;
  return v;
}

}  // namespace sitesim::activities::detail
