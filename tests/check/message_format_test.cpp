// The number format of messages (validator violations, unassignable details, planner statements):
// one function, whose texts are those the three formatters it replaced printed.
#include "linecrew/util/format.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace linecrew::util {
namespace {

TEST(MessageFormat, SixSignificantDigitsByDefault) {
  EXPECT_EQ(format_significant(600.0), "600");
  EXPECT_EQ(format_significant(1234.5678), "1234.57");
  EXPECT_EQ(format_significant(0.1), "0.1");
  EXPECT_EQ(format_significant(-42.25), "-42.25");
  EXPECT_EQ(format_significant(1234567.0), "1.23457e+06");
  EXPECT_EQ(format_significant(2.5e-5), "2.5e-05");
  EXPECT_EQ(format_significant(0.0), "0");
}

TEST(MessageFormat, FewerDigitsOnRequest) {
  EXPECT_EQ(format_significant(12.3456, 3), "12.3");
  EXPECT_EQ(format_significant(0.000123456, 3), "0.000123");
  EXPECT_EQ(format_significant(99.96, 3), "100");
}

TEST(MessageFormat, ExtremesFitTheBuffer) {
  EXPECT_EQ(format_significant(-std::numeric_limits<double>::max(), 17),
            "-1.7976931348623157e+308");
  EXPECT_EQ(format_significant(std::numeric_limits<double>::denorm_min(), 17),
            "4.9406564584124654e-324");
  EXPECT_EQ(format_significant(std::numeric_limits<double>::infinity()), "inf");
}

}  // namespace
}  // namespace linecrew::util
