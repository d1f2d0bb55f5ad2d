#include "vlp/optics/lambertian.h"

#include <gtest/gtest.h>

#include <cmath>

#include "vlp/geometry/angle_units.h"

namespace vlp::optics {
namespace {

using vlp::geometry::kRadiansPerDegree;

TEST(LambertianTest, OrderFromHalfPowerAngle) {
  EXPECT_NEAR(LambertianOrder(60.0 * kRadiansPerDegree), 1.0, 1e-12);
  // cos^m(half angle) = 1/2 by definition
  for (double a : {10.0, 38.0, 45.0}) EXPECT_NEAR(std::pow(std::cos(a * kRadiansPerDegree), LambertianOrder(a * kRadiansPerDegree)), 0.5, 1e-12);
}

TEST(LambertianTest, LosGainAtKnownAngles) {
  const double area = 28.0, d = 3000.0;
  EXPECT_NEAR(LosGain(1.0, area, d, 0.0, 0.0, M_PI / 2), 2.0 * area / (2 * M_PI * d * d), 1e-18);
  // m = 1, phi = psi = 60 deg: (2/(2 pi d^2)) A (1/2)(1/2)
  EXPECT_NEAR(LosGain(1.0, area, d, 60 * kRadiansPerDegree, 60 * kRadiansPerDegree, M_PI / 2), 0.25 * area / (M_PI * d * d), 1e-18);
  const double m = LambertianOrder(10.0 * kRadiansPerDegree);  // at the half-power angle the gain halves
  EXPECT_NEAR(LosGain(m, area, d, 10 * kRadiansPerDegree, 0.0, M_PI / 2) / LosGain(m, area, d, 0.0, 0.0, M_PI / 2), 0.5, 1e-12);
  EXPECT_EQ(LosGain(1.0, area, d, 0.0, 50 * kRadiansPerDegree, 40 * kRadiansPerDegree), 0.0);  // outside the FoV
}

}  // namespace
}  // namespace vlp::optics
