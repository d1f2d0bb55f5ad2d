// No negative zero in printed numbers (vlp/common/number_format.h).
#include "vlp/common/number_format.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vlp {
namespace {

TEST(NumberFormat, NegativeZerosLoseTheirSign) {
  EXPECT_EQ(WithoutNegativeZeros("-0"), "0");
  EXPECT_EQ(WithoutNegativeZeros("-0.000,1,-0.00e+00"), "0.000,1,0.00e+00");
  EXPECT_EQ(WithoutNegativeZeros("{\"x\":-0.0,\"y\":[-0.000000,-.0]}"), "{\"x\":0.0,\"y\":[0.000000,.0]}");
  EXPECT_EQ(WithoutNegativeZeros("a = -0.0\n(-0, -0)"), "a = 0.0\n(0, 0)");
  EXPECT_EQ(FormatNumbers("%.3f %.2f %g", -0.0001, -0.0, -0.0), "0.000 0.00 0");
}

TEST(NumberFormat, EverythingElseStays) {
  for (const char* kept : {"-0.001", "-1", "-10.000", "1e-0", "2024-01-02", "a-0", "--0", "x_mm-0", "-", "-0.0001e+5"})
    EXPECT_EQ(WithoutNegativeZeros(kept), kept);
  EXPECT_EQ(FormatNumbers("%.4f,%d", -0.25, -3), "-0.2500,-3");
  EXPECT_EQ(NoNegativeZero(-0.0), 0.0);
  EXPECT_FALSE(std::signbit(NoNegativeZero(-0.0)));
  EXPECT_TRUE(std::signbit(NoNegativeZero(-1e-300)));
}

}  // namespace
}  // namespace vlp
