#include "core/number_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace satsim {
namespace {

TEST(NumberText, ShortestReadsBackAsTheSameDouble) {
  EXPECT_EQ(shortest_number(0.1), "0.1");
  EXPECT_EQ(shortest_number(1.0), "1");
  EXPECT_EQ(shortest_number(-0.0), "-0");
  EXPECT_EQ(shortest_number(1e300), "1e+300");
  EXPECT_EQ(shortest_number(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(shortest_number(-std::numeric_limits<double>::denorm_min()), "-5e-324");
  EXPECT_EQ(shortest_number(std::numeric_limits<double>::infinity()), "inf");
}

TEST(NumberText, SignificantDigitsAsPrintfG) {
  EXPECT_EQ(significant_number(1.0 / 3, 6), "0.333333");
  EXPECT_EQ(significant_number(2100.0, 3), "2.1e+03");
  EXPECT_EQ(significant_number(0.1, 17), "0.10000000000000001");
  EXPECT_EQ(significant_number(-1.2345678901234567e-308, 17), "-1.2345678901234567e-308");
  EXPECT_EQ(significant_number(25.0, 9), "25");
  EXPECT_EQ(significant_number(0.00001234, 9), "1.234e-05");
}

// The helpers it replaced printed with an ostream at a precision; the bytes are the same.
TEST(NumberText, SignificantDigitsEqualAnOstreamAtThatPrecision) {
  for (const double v : {0.0, 1.0, 120.5, 1e-7, 123456789012.0, 1.0 / 7, -3e20}) {
    std::ostringstream ss;
    ss.precision(12);
    ss << v;
    EXPECT_EQ(significant_number(v, 12), ss.str()) << v;
  }
}

TEST(ReportNumber, FixedPointWhereGWouldUseAnExponent) {
  // The bench report's old "2.1e+03" and "1.48e+03 ± 1e+03".
  EXPECT_EQ(report_number(2100.0, 3), "2100");
  EXPECT_EQ(report_number(1000.0, 3), "1000");
  EXPECT_EQ(report_number(1477.3, 3), "1477");  // integer digits are kept, not rounded to 1480
  EXPECT_EQ(report_number(1003.4, 2), "1003");
  EXPECT_EQ(report_number(21000.0), "21000");
  EXPECT_EQ(report_number(12345.678), "12346");
  EXPECT_EQ(report_number(-16123.4, 3), "-16123");
  EXPECT_EQ(report_number(0.00001234), "0.00001234");
  EXPECT_EQ(report_number(0.000012345, 2), "0.000012");
}

TEST(ReportNumber, SameAsFourDigitGInItsFixedRange) {
  // The values sweep reports already print (tests/runner/sweep/gridworld_runs_test.cpp).
  EXPECT_EQ(report_number(-1.48431), "-1.484");
  EXPECT_EQ(report_number(141.42136), "141.4");
  EXPECT_EQ(report_number(-1171.3), "-1171");
  EXPECT_EQ(report_number(0.48431), "0.4843");
  EXPECT_EQ(report_number(44.84), "44.84");
  EXPECT_EQ(report_number(0.3), "0.3");      // trailing zeros dropped
  EXPECT_EQ(report_number(20.0), "20");
  EXPECT_EQ(report_number(0.0001), "0.0001");
  EXPECT_EQ(report_number(0.566, 3), "0.566");
  EXPECT_EQ(report_number(0.0926, 3), "0.0926");
  EXPECT_EQ(report_number(32.44, 2), "32");
  EXPECT_EQ(report_number(2.0633, 3), "2.06");
}

TEST(ReportNumber, RoundingThatCarriesIntoANewDigit) {
  EXPECT_EQ(report_number(9999.6), "10000");  // %.4g: 1e+04
  EXPECT_EQ(report_number(0.099996), "0.1");
  EXPECT_EQ(report_number(99.96, 3), "100");
}

TEST(ReportNumber, ZeroAndNonFinite) {
  EXPECT_EQ(report_number(0.0), "0");
  EXPECT_EQ(report_number(-0.0), "0");
  EXPECT_EQ(report_number(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(report_number(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(report_number(std::numeric_limits<double>::quiet_NaN()), "nan");
}

}  // namespace
}  // namespace satsim
