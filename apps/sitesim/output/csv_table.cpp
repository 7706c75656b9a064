#include "csv_table.h"

#include "number_format.h"

#include <stdexcept>

namespace sitesim::cli {

CsvTable::CsvTable(std::vector<std::string> columns) : columns_(std::move(columns)) {
  for (const std::string& c : columns_) header_ += (header_.empty() ? "" : ",") + csv_cell(c);
  header_ += "\n";
}

void CsvTable::Row::next(std::string_view column) {
  if (at_ >= table_.columns_.size() || table_.columns_[at_] != column)
    throw std::logic_error(
        "CSV row: cell '" + std::string(column) + "' where the header has " +
        (at_ < table_.columns_.size() ? "'" + table_.columns_[at_] + "'" : "no more columns"));
  if (at_ > 0) out_ += ',';
  ++at_;
}

CsvTable::Row& CsvTable::Row::number(std::string_view column, double v) {
  return raw(column, format_number(v));
}

CsvTable::Row& CsvTable::Row::optional(std::string_view column, const std::optional<double>& v) {
  return raw(column, format_optional(v));
}

CsvTable::Row& CsvTable::Row::integer(std::string_view column, std::int64_t v) {
  return raw(column, std::to_string(v));
}

CsvTable::Row& CsvTable::Row::text(std::string_view column, const std::string& v) {
  return raw(column, csv_cell(v));
}

CsvTable::Row& CsvTable::Row::boolean(std::string_view column, bool v) {
  return raw(column, v ? "true" : "false");
}

CsvTable::Row& CsvTable::Row::raw(std::string_view column, std::string_view cell) {
  next(column);
  out_ += cell;
  return *this;
}

void CsvTable::Row::end() {
  if (at_ != table_.columns_.size())
    throw std::logic_error("CSV row: ends after " + std::to_string(at_) + " of " +
                           std::to_string(table_.columns_.size()) + " columns (next: '" +
                           table_.columns_[at_] + "')");
  out_ += '\n';
}

}  // namespace sitesim::cli
