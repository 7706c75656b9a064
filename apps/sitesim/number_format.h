#pragma once
// Numbers in output files: the shortest text that reads back to the same
// double (std::to_chars), so files are exact and identical on every platform.

#include <optional>
#include <string>

namespace sitesim::cli {

/// Shortest round-trip form; "nan"/"inf" never occur in sitesim's outputs.
std::string format_number(double v);
/// format_number, or "" for nullopt (an empty CSV cell).
std::string format_optional(const std::optional<double>& v);
/// A CSV cell of text (ids, names): quoted when it contains a comma, quote or
/// newline; text starting with = + - @ tab or CR (a formula to a spreadsheet)
/// gets a leading ' unless it is a number.
std::string csv_cell(const std::string& text);

}  // namespace sitesim::cli
