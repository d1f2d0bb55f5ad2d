#include "vlp/geometry/receiver_model.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>

namespace vlp::geometry {
namespace {

constexpr double kPi = 3.14159265358979323846;

ReceiverIntrinsics<double> Ideal() { return {8.0, 0.1, -0.2, 0.0, 0.0}; }
Misalignment<double> Aligned() { return {0.0, 0.0, 0.0}; }
Pose<double> AtOrigin() { return {0, 0, 0, 0, 0, 0}; }

TEST(ReceiverModel, PinholeMatchesClosedFormWithImageInversion) {
  const double e[3] = {300.0, -150.0, 2500.0};
  double x, y;
  ASSERT_TRUE(ProjectToPsd(Ideal(), Aligned(), AtOrigin(), e, &x, &y));
  EXPECT_NEAR(x, 0.1 - 8.0 * 300.0 / 2500.0, 1e-12);
  EXPECT_NEAR(y, -0.2 + 8.0 * 150.0 / 2500.0, 1e-12);
}

TEST(ReceiverModel, YawRotatesTheImageAboutTheOpticalAxis) {
  // Yaw +90 deg: the body x axis points along world +y.
  const double e[3] = {100.0, 0.0, 1000.0};
  Pose<double> pose = AtOrigin();
  pose.yaw_rad = kPi / 2;
  double x, y;
  ASSERT_TRUE(ProjectToPsd(Ideal(), Aligned(), pose, e, &x, &y));
  // In the body frame the emitter is at (0, -100, 1000).
  EXPECT_NEAR(x, 0.1, 1e-12);
  EXPECT_NEAR(y, -0.2 + 8.0 * 100.0 / 1000.0, 1e-12);
}

TEST(ReceiverModel, TranslationAndTiltClosedForm) {
  // Roll alpha about x: an emitter straight above appears at y = Cy - f tan(alpha).
  Misalignment<double> mis{0.01, 0.0, 0.0};
  Pose<double> pose{50.0, -70.0, 100.0, 0, 0, 0};
  const double e[3] = {50.0, -70.0, 2900.0};
  double x, y;
  ASSERT_TRUE(ProjectToPsd(Ideal(), mis, pose, e, &x, &y));
  EXPECT_NEAR(x, 0.1, 1e-12);
  EXPECT_NEAR(y, -0.2 - 8.0 * std::tan(0.01), 1e-12);
}

TEST(ReceiverModel, UndistortIsPaperEquations2To5) {
  ReceiverIntrinsics<double> in{8.0, 0.1, -0.2, 2e-3, -1e-5};
  const double x = 3.0, y = -2.5;
  const double dx = x - 0.1, dy = y + 0.2, r2 = dx * dx + dy * dy;
  const double k = 2e-3 * r2 - 1e-5 * r2 * r2;
  double xu, yu;
  UndistortImpact(in, x, y, &xu, &yu);
  EXPECT_NEAR(xu, x - dx * k, 1e-14);
  EXPECT_NEAR(yu, y - dy * k, 1e-14);
}

TEST(ReceiverModel, DistortInvertsUndistort) {
  ReceiverIntrinsics<double> in{8.0, 0.1, -0.2, 2e-3, 1e-5};
  for (double x = -4.0; x <= 4.0; x += 0.5) {
    for (double y = -4.0; y <= 4.0; y += 0.5) {
      double xd, yd, xu, yu;
      ASSERT_TRUE(DistortImpact(in, x, y, &xd, &yd));
      UndistortImpact(in, xd, yd, &xu, &yu);
      EXPECT_NEAR(xu, x, 1e-12);
      EXPECT_NEAR(yu, y, 1e-12);
    }
  }
}

TEST(ReceiverModel, EmitterBehindLensIsRejected) {
  const double e[3] = {0.0, 0.0, -10.0};
  double x = 0, y = 0;
  EXPECT_FALSE(ProjectToPsd(Ideal(), Aligned(), AtOrigin(), e, &x, &y));
}

TEST(ReceiverModel, BodyRayPointsAtTheEmitter) {
  ReceiverIntrinsics<double> in{8.1, 0.12, -0.07, 2e-3, 1e-5};
  Misalignment<double> mis{0.01, -0.015, 0.02};
  Pose<double> pose{120.0, -340.0, 95.0, -1.5, 0.0, 0.0};
  const double e[3] = {800.0, 400.0, 2950.0};
  double x, y, ray[3];
  ASSERT_TRUE(ProjectToPsd(in, mis, pose, e, &x, &y));
  ImpactToBodyRay(in, mis, x, y, ray);
  // Expected: R_wb^T (E - P), normalised.
  double r_wb[9], body[3];
  RotationZYX(pose.yaw_rad, 0.0, 0.0, r_wb);
  const double v[3] = {e[0] - pose.x_mm, e[1] - pose.y_mm, e[2] - pose.z_mm};
  RotateTransposed(r_wb, v, body);
  const double nb = std::sqrt(body[0] * body[0] + body[1] * body[1] + body[2] * body[2]);
  const double nr = std::sqrt(ray[0] * ray[0] + ray[1] * ray[1] + ray[2] * ray[2]);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(ray[i] / nr, body[i] / nb, 1e-12);
}

TEST(ReceiverModel, IncidenceAngleIsTheRaysAngleFromTheSensorAxis) {
  ReceiverIntrinsics<double> in{8.1, 0.12, -0.07, 2e-3, 1e-5};
  Misalignment<double> mis{0.01, -0.015, 0.02};
  const Pose<double> pose{120.0, -340.0, 95.0, -1.5, 0.03, -0.02};
  for (const double e0 : {120.0, 600.0, 1500.0}) {
    const double e[3] = {e0, 400.0, 2950.0};
    double x, y, p[3];
    ASSERT_TRUE(ProjectToPsd(in, mis, pose, e, &x, &y));
    // The emitter in the sensor frame: its angle from the sensor's z axis.
    EmitterInPsdFrame(mis, pose, e, p);
    const double expected = std::atan2(std::hypot(p[0], p[1]), p[2]);
    EXPECT_NEAR(IncidenceAngle(in, x, y), expected, 1e-10) << e0;
  }
  EXPECT_DOUBLE_EQ(IncidenceAngle(in, in.cx_mm, in.cy_mm), 0.0);
}

TEST(ReceiverModel, WorksWithCeresJets) {
  using J = ceres::Jet<double, 1>;
  ReceiverIntrinsics<J> in{J(8.0, 0), J(0.0), J(0.0), J(0.0), J(0.0)};
  Misalignment<J> mis{J(0.0), J(0.0), J(0.0)};
  Pose<J> pose{J(0.0), J(0.0), J(0.0), J(0.0), J(0.0), J(0.0)};
  const J e[3] = {J(300.0), J(0.0), J(2500.0)};
  J x, y;
  ASSERT_TRUE(ProjectToPsd(in, mis, pose, e, &x, &y));
  EXPECT_NEAR(x.a, -8.0 * 300.0 / 2500.0, 1e-12);
  EXPECT_NEAR(x.v[0], -300.0 / 2500.0, 1e-12);  // dx/df
}

}  // namespace
}  // namespace vlp::geometry
