#pragma once
// Every number sitesim writes, in one place (docs/cli.md, "Numbers"): data
// files (CSV, JSON) get the shortest text that reads back as the value
// rounded to 15 significant digits, so 0.1 + 0.2 is 0.3, not the
// 0.30000000000000004 of a round trip at 17 digits; pictures, tables and
// messages get fixed decimals or a few significant digits.

#include <optional>
#include <string>

namespace sitesim::cli {

/// Significant digits kept in data files: a double holds 15 decimal digits
/// exactly; the 16th and 17th are arithmetic noise.
inline constexpr int kSignificantDigits = 15;

/// `v` rounded to kSignificantDigits significant digits (0 for -0; values
/// that are not finite, or would overflow, unchanged).
double round_significant(double v);
/// The shortest text that reads back as round_significant(v) ("0" for 0 and
/// -0); "nan"/"inf" never occur in sitesim's outputs.
std::string format_number(double v);
/// The shortest text that reads back as exactly `v` (no rounding): the
/// engine trace's event times (events.csv), which identify an event to the
/// last bit and match the engine's own trace CSV.
std::string format_exact(double v);
/// format_number, or "" for nullopt (an empty CSV cell).
std::string format_optional(const std::optional<double>& v);
/// `v` with exactly `decimals` digits after the point (never e-notation;
/// -0.0 is 0.0): labels of pictures and tables.
std::string format_fixed(double v, int decimals);
/// `v` to at most `digits` significant digits, as printf's %g (terminal
/// summaries and messages).
std::string format_significant(double v, int digits);
/// A CSV cell of text (ids, names): quoted when it contains a comma, quote or
/// newline; text starting with = + - @ tab or CR (a formula to a spreadsheet)
/// gets a leading ' unless it is a number.
std::string csv_cell(const std::string& text);

}  // namespace sitesim::cli
