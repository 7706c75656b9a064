// CsvTable: a row is checked cell by cell against its header, so a missing,
// extra or misplaced cell throws; a complete row reads back, split by an
// independent CSV reader (this file's), into the header's columns.
#include "csv_table.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

namespace sitesim::cli {
namespace {

// Splits one CSV line (RFC 4180 quoting) into its cells.
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      cells.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

TEST(CsvTable, RowsReadBackIntoTheirColumns) {
  const CsvTable t({"id", "x", "ok", "n", "maybe"});
  EXPECT_EQ(t.header(), "id,x,ok,n,maybe\n");
  std::mt19937 rng(5);
  const std::vector<std::string> ids{"a", "b,c", "say \"hi\"", "plain"};
  for (int i = 0; i < 200; ++i) {
    std::string out;
    const std::string id = ids[rng() % ids.size()];
    const double x = static_cast<double>(rng() % 1000) / 8.0;
    t.row(out)
        .text("id", id)
        .number("x", x)
        .boolean("ok", i % 2 == 0)
        .integer("n", i)
        .optional("maybe", std::nullopt)
        .end();
    ASSERT_EQ(out.back(), '\n');
    const auto cells = split(out.substr(0, out.size() - 1));
    ASSERT_EQ(cells.size(), t.columns().size()) << out;
    EXPECT_EQ(cells[0], id);
    EXPECT_EQ(std::stod(cells[1]), x);
    EXPECT_EQ(cells[2], i % 2 == 0 ? "true" : "false");
    EXPECT_EQ(cells[3], std::to_string(i));
    EXPECT_EQ(cells[4], "");
  }
}

TEST(CsvTable, AMisplacedMissingOrExtraCellThrows) {
  const CsvTable t({"a", "b"});
  std::string out;
  EXPECT_THROW(t.row(out).integer("b", 1), std::logic_error);        // out of order
  EXPECT_THROW(t.row(out).integer("a", 1).end(), std::logic_error);  // missing b
  EXPECT_THROW(t.row(out).integer("a", 1).integer("b", 2).integer("c", 3),
               std::logic_error);  // extra
  out.clear();
  t.row(out).integer("a", 1).integer("b", 2).end();
  EXPECT_EQ(out, "1,2\n");
}

}  // namespace
}  // namespace sitesim::cli
