#pragma once
// The one way sitesim writes a CSV row: a table knows its header, and every
// row names each cell's column as it adds it, so a row whose cells are
// missing, extra or out of order is a programming error caught on the first
// row written (std::logic_error), not a file whose columns silently shift.
// Cells are formatted by number_format.h (docs/cli.md, "Numbers").

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sitesim::cli {

class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> columns);

  /// The header line: the column names (as CSV cells), then "\n".
  const std::string& header() const { return header_; }
  const std::vector<std::string>& columns() const { return columns_; }

  /// One row being appended to `out`; end() finishes it.
  class Row {
   public:
    Row& number(std::string_view column, double v);  ///< format_number
    Row& optional(std::string_view column,
                  const std::optional<double>& v);  ///< empty cell for nullopt
    Row& integer(std::string_view column, std::int64_t v);
    Row& text(std::string_view column, const std::string& v);  ///< csv_cell: quoted, formula-safe
    Row& boolean(std::string_view column, bool v);             ///< true / false
    /// A cell whose text is already a valid cell (a shared prefix, a
    /// round-trip number): written as it is.
    Row& raw(std::string_view column, std::string_view cell);
    /// Appends "\n"; every column must have had its cell.
    void end();

   private:
    friend class CsvTable;
    Row(const CsvTable& table, std::string& out) : table_(table), out_(out) {}
    void next(std::string_view column);
    const CsvTable& table_;
    std::string& out_;
    std::size_t at_ = 0;
  };
  Row row(std::string& out) const { return Row(*this, out); }

 private:
  std::vector<std::string> columns_;
  std::string header_;
};

}  // namespace sitesim::cli
