#pragma once
// Numbers in text: read from an imported file's text (a DXF group's value,
// a P6 duration: the whole text one finite decimal, an optional leading
// '+'), and written into a diagnostic's message. Private to activities.

#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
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

/// v with at most `digits` significant digits, as a message shows it
/// ("1.5", "1e+06", "123.457"): iostream's default notation.
inline std::string significant_text(double v, int digits) {
  std::ostringstream o;
  o.precision(digits);
  o << v;
  return o.str();
}

}  // namespace sitesim::activities::detail
