#include "vlp/boundaries/threshold_angle.h"

#include <gtest/gtest.h>

#include <cmath>

#include "vlp/boundaries/packet_link.h"
#include "vlp/geometry/angle_units.h"
#include "vlp/optics/lambertian.h"

namespace vlp::boundaries {
namespace {

using vlp::geometry::kRadiansPerDegree;

// The paper's LED2 and PD (Table 2) at 1 m, noise of Table 4.
LinkBudget PaperLink() { return PaperTableTwoLink(1.04e-12, 1.0); }

TEST(ThresholdAngle, PaperLinkIsTableTwo) {
  const LinkBudget l = PaperLink();
  EXPECT_NEAR(l.half_power_angle_rad, 38 * kRadiansPerDegree, 1e-15);
  EXPECT_EQ(l.transmit_power_w, 0.055);
  EXPECT_EQ(l.detector_area_m2, 1e-4);
  EXPECT_EQ(l.concentrator_index, 1.5);
  EXPECT_NEAR(l.field_of_view_rad, 90 * kRadiansPerDegree, 1e-15);
}

TEST(ThresholdAngle, OnAxisPowerIsEquationOne) {
  const LinkBudget l = PaperLink();
  const double m = optics::LambertianOrder(l.half_power_angle_rad);
  const double g = 1.5 * 1.5;  // n^2 / sin^2(90 deg)
  EXPECT_NEAR(ReceivedPower(l, 0.0), l.transmit_power_w * (m + 1) / (2 * M_PI) * l.detector_area_m2 * g, 1e-18);
  // Off axis: d = h / cos(phi), cos^m(phi) at the LED and cos(phi) at the receiver.
  const double phi = 30 * kRadiansPerDegree;
  EXPECT_NEAR(ReceivedPower(l, phi) / ReceivedPower(l, 0.0), std::pow(std::cos(phi), m + 3), 1e-12);
  EXPECT_EQ(ReceivedPower(l, 30 * kRadiansPerDegree, 65 * kRadiansPerDegree), 0.0);  // the ray beyond the 90 deg field of view
}

TEST(ThresholdAngle, MeetsTheRequiredSnrExactlyAndMatchesEquationThirteen) {
  const LinkBudget l = PaperLink();
  for (int bits : {4, 12}) {
    const double required = RequiredSnr(0.8, bits);
    const double phi = ThresholdAngle(l, required);
    ASSERT_FALSE(std::isnan(phi));
    EXPECT_NEAR(LinkSnr(l, phi) / required, 1.0, 1e-9) << bits;
    EXPECT_NEAR(phi, ThresholdAngleClosedForm(l, required), 1e-9) << bits;
    // Eq. 13 as printed: cos(phi)^(m+2) = 2 pi h^2 sigma Q^-1(.) / (R Pt A (m+1) g cos(phi)).
    const double m = optics::LambertianOrder(l.half_power_angle_rad);
    const double rhs = 2 * M_PI * std::sqrt(l.noise_variance) * InverseQFunction(RequiredBitErrorRate(0.8, bits)) /
                       (l.transmit_power_w * l.detector_area_m2 * (m + 1) * 2.25 * std::cos(phi));
    EXPECT_NEAR(std::acos(std::pow(rhs, 1.0 / (m + 2))), phi, 1e-9) << bits;
  }
  // The 4-bit packet keeps its delivery ratio further out than the 12-bit one.
  EXPECT_GT(ThresholdAngle(l, RequiredSnr(0.8, 4)), ThresholdAngle(l, RequiredSnr(0.8, 12)));
}

TEST(ThresholdAngle, TiltAwayShrinksTheFootprintAndTowardsMovesItsPeak) {
  const LinkBudget l = PaperLink();
  const double required = RequiredSnr(0.8, 12);
  const double level = ThresholdAngle(l, required);
  const double away = ThresholdAngle(l, required, 12 * kRadiansPerDegree);
  EXPECT_LT(away, level);
  EXPECT_NEAR(LinkSnr(l, away, 12 * kRadiansPerDegree) / required, 1.0, 1e-9);
  // Tilted towards the LED, the strongest point is at phi = 12 deg and the
  // boundary on that side lies further out than for a level receiver.
  const double towards = ThresholdAngle(l, required, -12 * kRadiansPerDegree);
  EXPECT_GT(towards, level);
  EXPECT_NEAR(LinkSnr(l, towards, -12 * kRadiansPerDegree) / required, 1.0, 1e-9);
}

TEST(ThresholdAngle, NoFootprintWhenEvenTheAxisFallsShortAndTheFieldOfViewCaps) {
  LinkBudget l = PaperLink();
  l.height_m = 30.0;  // 900x less power: below the 12-bit packet's need on axis
  EXPECT_LT(LinkSnr(l, 0.0), RequiredSnr(0.8, 12));
  EXPECT_TRUE(std::isnan(ThresholdAngle(l, RequiredSnr(0.8, 12))));
  EXPECT_TRUE(std::isnan(ThresholdAngleClosedForm(l, RequiredSnr(0.8, 12))));
  l = PaperLink();
  l.field_of_view_rad = 20 * kRadiansPerDegree;  // plenty of power, a narrow receiver
  EXPECT_NEAR(ThresholdAngle(l, 1.0), 20 * kRadiansPerDegree, 1e-9);
  EXPECT_NEAR(ThresholdAngleClosedForm(l, 1.0), 20 * kRadiansPerDegree, 1e-12);
  EXPECT_NEAR(FootprintRadius(l, 45 * kRadiansPerDegree), l.height_m, 1e-12);
}

}  // namespace
}  // namespace vlp::boundaries
