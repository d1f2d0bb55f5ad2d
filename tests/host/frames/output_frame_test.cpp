// frames::ToOutputFrame: the body pose in the output frame from the sensor
// pose in the site frame, with its covariance.
#include "vlp/frames/output_frame.h"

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

FrameSetup MakeSetup(Axes axes, Eigen::Vector3d origin, double yaw_deg, Eigen::Vector3d lever = {0, 0, 0},
                 double mount_yaw_deg = 0, double mount_roll_deg = 0, double mount_pitch_deg = 0) {
  FrameSetup f;
  f.output.axes = axes;
  for (int i = 0; i < 3; ++i) f.output.origin_site_mm[i] = origin[i], f.mount.lever_arm_mm[i] = lever[i];
  f.output.yaw_rad = yaw_deg * kDeg;
  f.mount.yaw_rad = mount_yaw_deg * kDeg;
  f.mount.roll_rad = mount_roll_deg * kDeg;
  f.mount.pitch_rad = mount_pitch_deg * kDeg;
  return f;
}

PoseWithCovariance Out(const FrameSetup& f, const Pose<double>& p, const PoseCovariance& c = PoseCovariance::Zero()) {
  PoseWithCovariance out;
  std::string why;
  EXPECT_TRUE(ToOutputFrame(f, p, c, &out, &why)) << why;
  return out;
}

void ExpectPose(const Pose<double>& got, const Pose<double>& want, double tol = 1e-9) {
  frames::ExpectPose(got, want, tol);
}

Eigen::Isometry3d Iso(const Pose<double>& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Rotation(p.yaw_rad, p.roll_rad, p.pitch_rad);
  t.translation() = Eigen::Vector3d(p.x_mm, p.y_mm, p.z_mm);
  return t;
}

TEST(OutputFrame, IdentitySetupKeepsTheSensorPose) {
  const Pose<double> p{120, -340, 95, 33 * kDeg, 1 * kDeg, -2 * kDeg};
  ExpectPose(Out(MakeSetup(Axes::kEnu, {0, 0, 0}, 0), p).pose, p, 1e-12);
}

TEST(OutputFrame, KnownPoseInEnuAndNed) {
  // Output origin at site (1000, 2000, 0), its east axis along site +y (yaw 90°).
  // A robot 2 m along site x from the origin, 0.5 m up, facing site +y.
  const Pose<double> sensor{3000, 2000, 500, 90 * kDeg, 0, 0};
  // ENU: the robot is 2 m south of the origin (site x = output -north), facing east.
  ExpectPose(Out(MakeSetup(Axes::kEnu, {1000, 2000, 0}, 90), sensor).pose, {0, -2000, 500, 0, 0, 0});
  // NED: north -2000, east 0, down -500, yaw 90° (east, clockwise from north).
  ExpectPose(Out(MakeSetup(Axes::kNed, {1000, 2000, 0}, 90), sensor).pose, {-2000, 0, -500, 90 * kDeg, 0, 0});
  // A tilted body: ENU roll 5°, pitch 10° (nose down in FLU: +pitch turns x towards -z)
  // is NED roll 5°, pitch -10° (FRD: +pitch is nose up).
  const Pose<double> tilted{1000, 2000, 0, 90 * kDeg, 5 * kDeg, 10 * kDeg};
  ExpectPose(Out(MakeSetup(Axes::kNed, {1000, 2000, 0}, 90), tilted).pose, {0, 0, 0, 90 * kDeg, 5 * kDeg, -10 * kDeg});
}

TEST(OutputFrame, CovarianceIsRotatedWithTheOutputYaw) {
  // sigma 1 mm along site x, 3 mm along site y; output yaw 90°: output x = site y.
  PoseCovariance c = PoseCovariance::Zero();
  c(0, 0) = 1, c(1, 1) = 9, c(3, 3) = 1e-4;
  const auto enu = Out(MakeSetup(Axes::kEnu, {0, 0, 0}, 90), {0, 0, 0, 0, 0, 0}, c);
  EXPECT_NEAR(enu.covariance(0, 0), 9, 1e-12);
  EXPECT_NEAR(enu.covariance(1, 1), 1, 1e-12);
  EXPECT_NEAR(enu.covariance(3, 3), 1e-4, 1e-16);
  // 30° output yaw: var(x') = cos² 1 + sin² 9, cov(x', y') = sin·cos·(1 - 9)·(-1).
  const auto r = Out(MakeSetup(Axes::kEnu, {0, 0, 0}, 30), {0, 0, 0, 0, 0, 0}, c);
  const double cs = std::cos(30 * kDeg), sn = std::sin(30 * kDeg);
  EXPECT_NEAR(r.covariance(0, 0), cs * cs * 1 + sn * sn * 9, 1e-12);
  EXPECT_NEAR(r.covariance(1, 1), sn * sn * 1 + cs * cs * 9, 1e-12);
  EXPECT_NEAR(r.covariance(0, 1), cs * sn * (9 - 1), 1e-12);
  // NED: north = east rotated: var(north) = var(y_enu), yaw variance kept.
  const auto ned = Out(MakeSetup(Axes::kNed, {0, 0, 0}, 30), {0, 0, 0, 0, 0, 0}, c);
  EXPECT_NEAR(ned.covariance(0, 0), r.covariance(1, 1), 1e-12);
  EXPECT_NEAR(ned.covariance(1, 1), r.covariance(0, 0), 1e-12);
  EXPECT_NEAR(ned.covariance(3, 3), 1e-4, 1e-16);
}

TEST(OutputFrame, LeverArmMovesThePositionByTheRotatedOffset) {
  // The sensor 100 mm ahead of the body origin and 50 mm above it; the body faces site +y.
  const FrameSetup f = MakeSetup(Axes::kEnu, {0, 0, 0}, 0, {100, 0, 50});
  const auto out = Out(f, {500, 500, 300, 90 * kDeg, 0, 0});
  ExpectPose(out.pose, {500, 400, 250, 90 * kDeg, 0, 0});
  // Facing site -x: the body origin is 100 mm further along +x.
  ExpectPose(Out(f, {500, 500, 300, 180 * kDeg, 0, 0}).pose, {600, 500, 250, 180 * kDeg, 0, 0});
}

TEST(OutputFrame, LeverArmCouplesAttitudeSigmaIntoPosition) {
  // Body facing site +y (yaw 90°), sensor 100 mm ahead: x_body = x_s - 100 cos(yaw),
  // y_body = y_s - 100 sin(yaw), so d/dyaw = (100 sin 90°, -100 cos 90°) = (100, 0).
  const FrameSetup f = MakeSetup(Axes::kEnu, {0, 0, 0}, 0, {100, 0, 0});
  PoseCovariance c = PoseCovariance::Zero();
  const double s_yaw = 0.01;  // rad
  c(0, 0) = 1, c(1, 1) = 1, c(3, 3) = s_yaw * s_yaw;
  const auto out = Out(f, {0, 0, 0, 90 * kDeg, 0, 0}, c);
  EXPECT_NEAR(out.covariance(0, 0), 1 + 100.0 * 100.0 * s_yaw * s_yaw, 1e-12);
  EXPECT_NEAR(out.covariance(1, 1), 1, 1e-12);
  EXPECT_NEAR(out.covariance(0, 3), 100.0 * s_yaw * s_yaw, 1e-12);
  EXPECT_NEAR(out.covariance(1, 3), 0, 1e-12);
  // Without the lever arm the yaw sigma stays out of the position.
  const auto none = Out(MakeSetup(Axes::kEnu, {0, 0, 0}, 0), {0, 0, 0, 90 * kDeg, 0, 0}, c);
  EXPECT_NEAR(none.covariance(0, 0), 1, 1e-12);
  // Roll sigma moves a lever arm along z (sensor 200 mm above the body: roll swings it sideways).
  PoseCovariance cr = PoseCovariance::Zero();
  cr(4, 4) = s_yaw * s_yaw;
  const auto up = Out(MakeSetup(Axes::kEnu, {0, 0, 0}, 0, {0, 0, 200}), {0, 0, 0, 0, 0, 0}, cr);
  EXPECT_NEAR(up.covariance(1, 1), 200.0 * 200.0 * s_yaw * s_yaw, 1e-12);
}

TEST(OutputFrame, MountingYawIsNotOutputYaw) {
  // The same sensor pose: 2 m along site x, sensor yaw 90°.
  const Pose<double> sensor{2000, 0, 0, 90 * kDeg, 0, 0};
  // Sensor turned 90° on the body: the body faces site +x, position unchanged.
  const auto mounted = Out(MakeSetup(Axes::kEnu, {0, 0, 0}, 0, {0, 0, 0}, 90), sensor).pose;
  ExpectPose(mounted, {2000, 0, 0, 0, 0, 0});
  // Output frame turned 90° from the site: the position turns too (site x = output -y).
  const auto turned = Out(MakeSetup(Axes::kEnu, {0, 0, 0}, 90), sensor).pose;
  ExpectPose(turned, {0, -2000, 0, 0, 0, 0});
  EXPECT_GT(std::abs(mounted.y_mm - turned.y_mm), 1000);
  // With a lever arm the two differ in the arm's direction as well.
  const auto mounted_arm = Out(MakeSetup(Axes::kEnu, {0, 0, 0}, 0, {100, 0, 0}, 90), sensor).pose;
  ExpectPose(mounted_arm, {1900, 0, 0, 0, 0, 0});
  const auto turned_arm = Out(MakeSetup(Axes::kEnu, {0, 0, 0}, 90, {100, 0, 0}), sensor).pose;
  ExpectPose(turned_arm, {-100, -2000, 0, 0, 0, 0});  // arm along site +y = output +x
}

TEST(OutputFrame, RandomPosesAgreeWithAnIsometryComposition) {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> pos(-5000, 5000), angle(-180 * kDeg, 180 * kDeg), tilt(-30 * kDeg, 30 * kDeg),
      small(-20, 20), arm(-300, 300);
  Eigen::Matrix3d s, flip;
  s << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  flip = Eigen::Vector3d(1, -1, -1).asDiagonal();
  for (int i = 0; i < 200; ++i) {
    const Axes axes = i % 2 ? Axes::kNed : Axes::kEnu;
    const FrameSetup f = MakeSetup(axes, {pos(rng), pos(rng), small(rng)}, angle(rng) / kDeg, {arm(rng), arm(rng), arm(rng)},
                               angle(rng) / kDeg, small(rng), small(rng));
    const Pose<double> sensor{pos(rng), pos(rng), 100 + small(rng), angle(rng), tilt(rng), tilt(rng)};
    Eigen::Isometry3d site_out = Eigen::Isometry3d::Identity(), body_sensor = Eigen::Isometry3d::Identity();
    site_out.linear() = Rotation(f.output.yaw_rad, 0, 0);
    site_out.translation() = Eigen::Vector3d(f.output.origin_site_mm[0], f.output.origin_site_mm[1], f.output.origin_site_mm[2]);
    body_sensor.linear() = Rotation(f.mount.yaw_rad, f.mount.roll_rad, f.mount.pitch_rad);
    body_sensor.translation() = Eigen::Vector3d(f.mount.lever_arm_mm[0], f.mount.lever_arm_mm[1], f.mount.lever_arm_mm[2]);
    const Eigen::Isometry3d out_body = site_out.inverse() * Iso(sensor) * body_sensor.inverse();
    Eigen::Vector3d want_p = out_body.translation();
    Eigen::Matrix3d want_r = out_body.linear();
    if (axes == Axes::kNed) want_p = s * want_p, want_r = s * want_r * flip;

    // The covariance against central differences of the pose map.
    const Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Random();
    const PoseCovariance c = a * a.transpose() * 1e-2;
    const auto got = Out(f, sensor, c);
    EXPECT_LT((Eigen::Vector3d(got.pose.x_mm, got.pose.y_mm, got.pose.z_mm) - want_p).norm(), 1e-8) << i;
    EXPECT_LT((Rotation(got.pose.yaw_rad, got.pose.roll_rad, got.pose.pitch_rad) - want_r).norm(), 1e-12) << i;

    Eigen::Matrix<double, 6, 6> j;
    const double step[6] = {1e-3, 1e-3, 1e-3, 1e-7, 1e-7, 1e-7};
    for (int k = 0; k < 6; ++k) {
      Pose<double> lo = sensor, hi = sensor;
      double* l = &lo.x_mm + k;
      double* h = &hi.x_mm + k;
      *l -= step[k], *h += step[k];
      const Pose<double> pl = Out(f, lo).pose, ph = Out(f, hi).pose;
      const double* ql = &pl.x_mm;
      const double* qh = &ph.x_mm;
      for (int r = 0; r < 6; ++r) {
        double d = qh[r] - ql[r];
        if (r >= 3) d = std::remainder(d, 2 * geometry::kPi);
        j(r, k) = d / (2 * step[k]);
      }
    }
    const PoseCovariance want_c = j * c * j.transpose();
    EXPECT_LT((got.covariance - want_c).norm(), 1e-5 * want_c.norm()) << i;
  }
}

TEST(OutputFrame, PitchAt90DegreesIsRefused) {
  // A sensor pitched 90° on its body, seen level: the body points straight down/up.
  PoseWithCovariance out;
  std::string why;
  EXPECT_FALSE(ToOutputFrame(MakeSetup(Axes::kNed, {0, 0, 0}, 0, {0, 0, 0}, 0, 0, 90), {0, 0, 0, 0, 0, 0},
                             PoseCovariance::Identity(), &out, &why));
  EXPECT_NE(why.find("pitch is ±90 deg"), std::string::npos) << why;
}

}  // namespace
}  // namespace vlp::frames
