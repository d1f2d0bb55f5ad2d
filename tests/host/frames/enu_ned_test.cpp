// frames::SwapEnuNed: known poses, its own inverse, the covariance rotated.
#include "vlp/frames/enu_ned.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <random>

#include "pose_test_util.h"
#include "vlp/geometry/angle_units.h"

namespace vlp::frames {
namespace {

using geometry::kRadiansPerDegree;
using geometry::Pose;

constexpr double kDeg = kRadiansPerDegree;

void ExpectPose(const Pose<double>& got, const Pose<double>& want) { frames::ExpectPose(got, want, 1e-12); }

TEST(SwapEnuNed, LevelBodyFacingEastIsYaw90InNed) {
  // ENU yaw 0: body x along east. NED yaw is from north, clockwise: 90°.
  const auto out = SwapEnuNed({1000, 2000, 300, 0, 0, 0}, PoseCovariance::Zero());
  ExpectPose(out.pose, {2000, 1000, -300, 90 * kDeg, 0, 0});
}

TEST(SwapEnuNed, KnownTiltedPose) {
  // yaw_ned = 90° - yaw_enu, roll kept, pitch negated (FLU -> FRD).
  const auto out = SwapEnuNed({-150, 2500.5, 1200, 30 * kDeg, 10 * kDeg, 20 * kDeg}, PoseCovariance::Zero());
  ExpectPose(out.pose, {2500.5, -150, -1200, 60 * kDeg, 10 * kDeg, -20 * kDeg});
  // Yaw beyond 180° comes out wrapped: ENU yaw -135° (south-west) is NED 225° = -135°.
  const auto sw = SwapEnuNed({0, 0, 0, -135 * kDeg, 0, 0}, PoseCovariance::Zero());
  EXPECT_NEAR(sw.pose.yaw_rad, -135 * kDeg, 1e-12);
  // NED -> ENU with the same function: north-facing (NED yaw 0) is ENU yaw 90°.
  ExpectPose(SwapEnuNed({10, 20, -30, 0, 0, 0}, PoseCovariance::Zero()).pose, {20, 10, 30, 90 * kDeg, 0, 0});
}

TEST(SwapEnuNed, AttitudeIsTheRotationSwappedAndBodyFlipped) {
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> angle(-170 * kDeg, 170 * kDeg), tilt(-80 * kDeg, 80 * kDeg);
  Eigen::Matrix3d s, f;
  s << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  f = Eigen::Vector3d(1, -1, -1).asDiagonal();
  for (int i = 0; i < 200; ++i) {
    const Pose<double> enu{100.0 * i, -7.0 * i, 3.0 * i, angle(rng), angle(rng), tilt(rng)};
    const Pose<double> ned = SwapEnuNed(enu, PoseCovariance::Zero()).pose;
    EXPECT_LT((RotationOf(ned) - s * RotationOf(enu) * f).norm(), 1e-12) << i;
    EXPECT_EQ(ned.x_mm, enu.y_mm);
    EXPECT_EQ(ned.y_mm, enu.x_mm);
    EXPECT_EQ(ned.z_mm, -enu.z_mm);
  }
}

TEST(SwapEnuNed, IsItsOwnInverse) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-179 * kDeg, 179 * kDeg), tilt(-85 * kDeg, 85 * kDeg);
  for (int i = 0; i < 200; ++i) {
    const Pose<double> p{1.5 * i, -2.25 * i, 1000.0 + i, angle(rng), angle(rng), tilt(rng)};
    const Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Random();
    const PoseCovariance c = a * a.transpose();
    const auto once = SwapEnuNed(p, c);
    const auto twice = SwapEnuNed(once.pose, once.covariance);
    frames::ExpectPose(twice.pose, p, 1e-9);
    EXPECT_LT((twice.covariance - c).norm(), 1e-9 * c.norm()) << i;
  }
}

TEST(SwapEnuNed, CovarianceIsRotatedByTheSignedPermutation) {
  // Analytic Jacobian: x<->y, z, yaw and pitch negated, roll kept.
  Eigen::Matrix<double, 6, 6> j = Eigen::Matrix<double, 6, 6>::Zero();
  j(0, 1) = 1, j(1, 0) = 1, j(2, 2) = -1, j(3, 3) = -1, j(4, 4) = 1, j(5, 5) = -1;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-170 * kDeg, 170 * kDeg), tilt(-80 * kDeg, 80 * kDeg);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Random();
    const PoseCovariance c = a * a.transpose();
    const auto out = SwapEnuNed({1, 2, 3, angle(rng), angle(rng), tilt(rng)}, c);
    EXPECT_LT((out.covariance - j * c * j.transpose()).norm(), 1e-9 * c.norm()) << i;
  }
  // By hand: sigma_x 1 mm, sigma_y 2 mm, x correlated with yaw.
  PoseCovariance c = PoseCovariance::Zero();
  c(0, 0) = 1, c(1, 1) = 4, c(2, 2) = 9, c(3, 3) = 0.01, c(0, 3) = c(3, 0) = 0.05;
  const auto out = SwapEnuNed({0, 0, 0, 10 * kDeg, 0, 0}, c);
  EXPECT_NEAR(out.covariance(0, 0), 4, 1e-12);
  EXPECT_NEAR(out.covariance(1, 1), 1, 1e-12);
  EXPECT_NEAR(out.covariance(2, 2), 9, 1e-12);
  EXPECT_NEAR(out.covariance(3, 3), 0.01, 1e-12);
  EXPECT_NEAR(out.covariance(1, 3), -0.05, 1e-12);  // y_ned = x_enu, yaw_ned = 90° - yaw_enu
  EXPECT_NEAR(out.covariance(0, 3), 0, 1e-12);
}

}  // namespace
}  // namespace vlp::frames
