// Unit tests of the text helpers: CSV cells neutralised for spreadsheets and
// user text made safe for the terminal.
#include "console_text.h"
#include "number_format.h"

#include <gtest/gtest.h>

namespace sitesim::cli {
namespace {

TEST(CsvCell, FormulaLikeTextGetsAQuotePrefix) {
  EXPECT_EQ(csv_cell("=1+1"), "'=1+1");
  EXPECT_EQ(csv_cell("+cmd"), "'+cmd");
  EXPECT_EQ(csv_cell("-x"), "'-x");
  EXPECT_EQ(csv_cell("@SUM(A1)"), "'@SUM(A1)");
  EXPECT_EQ(csv_cell("\tx"), "'\tx");
  EXPECT_EQ(csv_cell("\rx"), "\"'\rx\"");  // CR also forces quoting
}

TEST(CsvCell, FormulaWithCommaIsPrefixedThenQuoted) {
  EXPECT_EQ(csv_cell("=HYPERLINK(\"http://x\",\"y\")"),
            "\"'=HYPERLINK(\"\"http://x\"\",\"\"y\"\")\"");
}

TEST(CsvCell, NumbersAndOrdinaryTextStayAsTheyAre) {
  EXPECT_EQ(csv_cell("-1.5"), "-1.5");
  EXPECT_EQ(csv_cell("-3e-4"), "-3e-4");
  EXPECT_EQ(csv_cell("truck-1"), "truck-1");
  EXPECT_EQ(csv_cell("a=b"), "a=b");
  EXPECT_EQ(csv_cell(""), "");
  EXPECT_EQ(csv_cell("a,b"), "\"a,b\"");
}

TEST(ConsoleText, EscapesC0ControlsAndDel) {
  EXPECT_EQ(console_text("a\x1b[31mb\x07"), "a\\x1b[31mb\\x07");
  EXPECT_EQ(console_text(std::string("x\0y", 3)), "x\\x00y");
  EXPECT_EQ(console_text("\x7f"), "\\x7f");
  EXPECT_EQ(console_text("line\nnext\r"), "line\\x0anext\\x0d");
}

TEST(ConsoleText, KeepsNewlinesAndTabsWhenAsked) {
  EXPECT_EQ(console_text("a\tb\nc\x1b", true), "a\tb\nc\\x1b");
}

TEST(ConsoleText, EscapesC1ControlsAndInvalidUtf8) {
  EXPECT_EQ(console_text("\xc2\x9b"
                         "2J"),
            "\\xc2\\x9b2J");  // CSI as U+009B
  EXPECT_EQ(console_text("\x9b"
                         "2J"),
            "\\x9b2J");                                        // a lone C1 byte
  EXPECT_EQ(console_text("\xe2\x82"), "\\xe2\\x82");           // truncated sequence
  EXPECT_EQ(console_text("\xc0\xaf"), "\\xc0\\xaf");           // overlong '/'
  EXPECT_EQ(console_text("\xed\xa0\x80"), "\\xed\\xa0\\x80");  // surrogate
}

TEST(ConsoleText, LeavesOrdinaryUtf8Alone) {
  const std::string text =
      "Baustelle M\xc3\xbcnchen \xe2\x86\x92 \xf0\x9f\x9a\xa7 \xc2\xa0nbsp \\ backslash";
  EXPECT_EQ(console_text(text), text);
}

}  // namespace
}  // namespace sitesim::cli
