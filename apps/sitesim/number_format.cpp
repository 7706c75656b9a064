#include "number_format.h"

#include <charconv>
#include <cmath>
#include <string_view>

namespace sitesim::cli {

std::string format_number(double v) {
  if (v == 0.0) return "0";  // also folds -0
  char buf[64];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, ptr) : std::string("nan");
}

std::string format_optional(const std::optional<double>& v) { return v ? format_number(*v) : std::string(); }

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
