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

}  // namespace
}  // namespace satsim
