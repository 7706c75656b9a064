// The number policy of docs/cli.md: the shortest text that reads back as the
// value rounded to 15 significant digits. The oracle is the C library's
// printf/strtod, independent of the std::to_chars the formatter uses:
// "%.15g" then strtod gives the rounded value, and the fewest "%.Pg" digits
// that read back as it give the expected length.
#include "number_format.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

namespace sitesim::cli {
namespace {

double printf_rounded(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return std::strtod(buf, nullptr);
}

// The fewest significant digits P with strtod("%.Pg" of r) == r.
int shortest_digits(double r) {
  for (int p = 1; p <= 17; ++p) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", p, r);
    if (std::strtod(buf, nullptr) == r) return p;
  }
  return 17;
}

// Significant digits written in `text` (mantissa digits without leading and trailing zeros).
int digits_in(const std::string& text) {
  std::string m;
  for (char c : text) {
    if (c == 'e' || c == 'E') break;
    if (c >= '0' && c <= '9') m += c;
  }
  const auto b = m.find_first_not_of('0');
  if (b == std::string::npos) return 0;
  return static_cast<int>(m.find_last_not_of('0') - b + 1);
}

void check_policy(double v) {
  const std::string text = format_number(v);
  const double back = std::strtod(text.c_str(), nullptr);
  const double want = printf_rounded(v);
  ASSERT_EQ(round_significant(v), want) << v;
  ASSERT_EQ(back, want) << v << " -> " << text;  // reads back as the rounded value
  ASSERT_EQ(digits_in(text), shortest_digits(want))
      << v << " -> " << text;  // and is the shortest such
  ASSERT_LE(digits_in(text), 15) << text;
  ASSERT_EQ(format_number(back), text) << v;  // written again, unchanged
}

TEST(NumberFormat, RandomDoublesRoundTripAtFifteenDigits) {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> mantissa(1.0, 10.0);
  std::uniform_int_distribution<int> exponent(-300, 300), near(-12, 12);
  for (int i = 0; i < 200000; ++i) {
    const int e = i % 4 == 0 ? exponent(rng) : near(rng);  // sitesim's range 1e-12..1e12 mostly
    double v = mantissa(rng) * std::pow(10.0, e);
    if (i % 2) v = -v;
    check_policy(v);
  }
}

TEST(NumberFormat, RandomBitPatternsRoundTripAtFifteenDigits) {
  std::mt19937_64 rng(16);
  for (int i = 0; i < 100000; ++i) {
    const std::uint64_t bits = rng();
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v) || std::abs(v) > 1e300) continue;  // DBL_MAX's neighbourhood: below
    check_policy(v);
  }
}

TEST(NumberFormat, SumsOfDecimalsPrintWithoutNoise) {
  EXPECT_EQ(format_number(0.1 + 0.2), "0.3");
  EXPECT_EQ(format_number(0.1 * 3), "0.3");
  EXPECT_EQ(format_number(1.1 * 1.1), "1.21");
  EXPECT_EQ(format_number(17375.777087639995), "17375.77708764");
  EXPECT_EQ(format_number(1.0 / 3.0), "0.333333333333333");
  EXPECT_EQ(format_number(2.0 / 3.0), "0.666666666666667");
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(14400), "14400");
  EXPECT_EQ(format_number(123456789012345678.0),
            "123456789012346000");  // shorter than 1.23456789012346e+17
  EXPECT_EQ(format_number(56113299888348798976.0), "5.61132998883488e+19");
  EXPECT_EQ(format_number(999999999999999.9), "1e+15");
}

// format_exact (the trace's times): reads back as the very same double and
// is no longer than printf's "%.Pg" with the fewest digits P that do (large
// integral values come out in fixed form, which is then shorter).
TEST(NumberFormat, ExactFormReadsBackBitForBitInTheFewestDigits) {
  std::mt19937_64 rng(17);
  for (int i = 0; i < 100000; ++i) {
    const std::uint64_t bits = rng();
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    const std::string text = format_exact(v);
    const double back = std::strtod(text.c_str(), nullptr);
    ASSERT_EQ(std::memcmp(&back, &v, sizeof v), 0) << text;
    char shortest[64];
    std::snprintf(shortest, sizeof shortest, "%.*g", shortest_digits(v), v);
    ASSERT_LE(text.size(), std::strlen(shortest)) << text << " against " << shortest;
  }
  EXPECT_EQ(format_exact(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(format_exact(86400.0), "86400");
  EXPECT_EQ(format_exact(0.5), "0.5");
}

TEST(NumberFormat, ZeroAndNegativeZeroPrintZero) {
  EXPECT_EQ(format_number(0.0), "0");
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_FALSE(std::signbit(round_significant(-0.0)));
  EXPECT_EQ(format_number(-1e-320), "-1e-320");  // a subnormal is not zero
  EXPECT_EQ(format_optional(std::nullopt), "");
  EXPECT_EQ(format_optional(-0.0), "0");
}

TEST(NumberFormat, HugeAndTinyValues) {
  EXPECT_EQ(format_number(1e300), "1e+300");
  EXPECT_EQ(format_number(-2.5e-300), "-2.5e-300");
  EXPECT_EQ(format_number(5e-324), "5e-324");  // the least subnormal
  EXPECT_EQ(format_number(1.2345678901234567e-200), "1.23456789012346e-200");
  EXPECT_EQ(format_number(1e12), "1e+12");  // shorter than 1000000000000
  EXPECT_EQ(format_number(86400), "86400");
  EXPECT_EQ(format_number(1e-12), "1e-12");
  // DBL_MAX rounded to 15 digits would overflow: it is written as it is and reads back finite.
  EXPECT_EQ(std::strtod(format_number(DBL_MAX).c_str(), nullptr), DBL_MAX);
  EXPECT_EQ(round_significant(DBL_MAX), DBL_MAX);
}

TEST(NumberFormat, FixedDecimalsAsPrintf) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1e6, 1e6);
  for (int i = 0; i < 20000; ++i) {
    const double v = u(rng);
    const int d = i % 7;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", d, v);
    std::string want = buf;
    if (want.front() == '-' && want.find_first_not_of("-0.") == std::string::npos) want.erase(0, 1);
    ASSERT_EQ(format_fixed(v, d), want) << v;
  }
  EXPECT_EQ(format_fixed(-0.04, 1), "0.0");  // no "-0.0" label
  EXPECT_EQ(format_fixed(-0.0, 0), "0");
  EXPECT_EQ(format_fixed(1234.5678, 2), "1234.57");
  EXPECT_EQ(format_fixed(1e20, 1), "100000000000000000000.0");  // never e-notation
}

TEST(NumberFormat, SignificantDigitsAsPrintfG) {
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> m(1.0, 10.0);
  std::uniform_int_distribution<int> e(-20, 20);
  for (int i = 0; i < 20000; ++i) {
    const double v = (i % 2 ? -1 : 1) * m(rng) * std::pow(10.0, e(rng));
    const int p = 1 + i % 10;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", p, v);
    ASSERT_EQ(format_significant(v, p), buf) << v;
  }
  EXPECT_EQ(format_significant(0.0, 6), "0");
  EXPECT_EQ(format_significant(-0.0, 6), "0");
}

}  // namespace
}  // namespace sitesim::cli
