#include "number_format.h"

#include <charconv>
#include <cmath>
#include <string_view>

namespace sitesim::cli {

double round_significant(double v) {
  if (v == 0.0 || !std::isfinite(v)) return v == 0.0 ? 0.0 : v;
  char buf[64];
  // d.dddddddddddddde+XX: 15 significant digits, correctly rounded.
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific,
                                 kSignificantDigits - 1);
  if (ec != std::errc()) return v;
  double r = 0.0;
  auto [p, rec] = std::from_chars(buf, end, r);
  return rec == std::errc() && p == end ? r : v;  // out of range: DBL_MAX rounds up past it
}

namespace {
// Significant digits of a number's text: its mantissa's digits without the
// leading and trailing zeros.
int significant_digits(std::string_view text) {
  text = text.substr(0, text.find_first_of("eE"));
  int first = -1, last = -1, k = 0;
  for (char c : text) {
    if (c < '0' || c > '9') continue;
    if (c != '0') {
      if (first < 0) first = k;
      last = k;
    }
    ++k;
  }
  return first < 0 ? 0 : last - first + 1;
}
}  // namespace

std::string format_number(double v) {
  const double r = round_significant(v);
  if (r == 0.0) return "0";  // also folds -0
  char buf[400];
  std::to_chars_result res = std::to_chars(buf, buf + sizeof buf, r);
  if (res.ec != std::errc()) return "nan";
  // The shorter of fixed and scientific; but an integral value from about
  // 1e17 up is written in fixed form with all its binary digits
  // (56113299888348798976): then the scientific form, whose digits are the
  // shortest (5.61132998883488e+19).
  if (significant_digits({buf, static_cast<std::size_t>(res.ptr - buf)}) > kSignificantDigits)
    res = std::to_chars(buf, buf + sizeof buf, r, std::chars_format::scientific);
  return res.ec == std::errc() ? std::string(buf, res.ptr) : std::string("nan");
}

std::string format_exact(double v) {
  char buf[400];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, ptr) : std::string("nan");
}

std::string format_fixed(double v, int decimals) {
  char buf[400];  // 1e308 in fixed notation has 309 digits
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  if (ec != std::errc()) return format_significant(v, 6);
  std::string out(buf, ptr);
  if (out.front() == '-' && out.find_first_not_of("-0.") == std::string::npos)
    out.erase(0, 1);  // -0.0
  return out;
}

std::string format_significant(double v, int digits) {
  if (v == 0.0) return "0";
  char buf[64];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, digits);
  return ec == std::errc() ? std::string(buf, ptr) : std::string("nan");
}

std::string format_optional(const std::optional<double>& v) {
  return v ? format_number(*v) : std::string();
}

namespace {

bool is_number(const std::string& text) {
  double v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  return ec == std::errc() && ptr == text.data() + text.size();
}

}  // namespace

std::string csv_cell(const std::string& text) {
  // A spreadsheet runs a cell that starts like a formula: text such cells get
  // a leading ' (shown as text, ignored by the formula parser). Numbers never.
  std::string cell = text;
  if (!cell.empty() && std::string_view("=+-@\t\r").find(cell.front()) != std::string_view::npos &&
      !is_number(cell))
    cell.insert(0, 1, '\'');
  if (cell.find_first_of(",\"\n\r") == std::string::npos) return cell;
  std::string out = "\"";
  for (char c : cell) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace sitesim::cli
