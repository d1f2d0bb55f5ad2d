#include "vlp/locate/locate.h"
#include "vlp/geometry/angle_units.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vlp::locate {
namespace {

using vlp::geometry::kRadiansPerDegree;

ReceiverModel RealisticModel() {
  ReceiverModel m;
  m.intrinsics = {8.05, 0.12, -0.08, 1.5e-3, 2e-6};
  m.misalignment = {0.6 * kRadiansPerDegree, -0.4 * kRadiansPerDegree, 1.1 * kRadiansPerDegree};
  m.impact_sigma_mm = 0.002;
  return m;
}

EmitterObservation Observe(const ReceiverModel& m, const geometry::Pose<double>& pose, double ex, double ey,
                           double ez) {
  EmitterObservation o{{ex, ey, ez}, 0, 0, 0, 0};
  EXPECT_TRUE(geometry::ProjectToPsd(m.intrinsics, m.misalignment, pose, o.emitter_mm, &o.x_mm, &o.y_mm));
  return o;
}

TEST(Locate, TwoEmittersComputedHeightClosedFormIdealLens) {
  // Ideal lens, level receiver at the origin, emitters 3 m up: the impact of
  // the second emitter is x = -f * 1000 / 3000; the height must come out 0.
  ReceiverModel m;
  m.intrinsics = {8.0, 0.0, 0.0, 0.0, 0.0};
  m.misalignment = {0, 0, 0};
  EmitterObservation a{{0, 0, 3000}, 0.0, 0.0, 0, 0};
  EmitterObservation b{{1000, 0, 3000}, -8.0 / 3.0, 0.0, 0, 0};
  LocateOptions options;
  options.height_mode = HeightMode::kComputed;
  const Fix fix = LocateTwoEmitters(m, a, b, options);
  ASSERT_TRUE(fix.ok) << fix.error;
  EXPECT_NEAR(fix.pose.x_mm, 0.0, 1e-9);
  EXPECT_NEAR(fix.pose.y_mm, 0.0, 1e-9);
  EXPECT_NEAR(fix.pose.z_mm, 0.0, 1e-9);
  EXPECT_NEAR(fix.pose.yaw_rad, 0.0, 1e-12);
  EXPECT_LT(fix.residual_um, 1e-6);
}

TEST(Locate, OneEmitterNadirCovarianceIsSigmaTimesHeightOverF) {
  ReceiverModel m;
  m.intrinsics = {8.0, 0.0, 0.0, 0.0, 0.0};
  m.misalignment = {0, 0, 0};
  m.impact_sigma_mm = 0.002;
  EmitterObservation o{{250, -100, 2900}, 0.0, 0.0, 0, 0};
  const Fix fix = LocateOneEmitter(m, o, 100.0, 0.3);
  ASSERT_TRUE(fix.ok) << fix.error;
  EXPECT_NEAR(fix.pose.x_mm, 250, 1e-9);
  EXPECT_NEAR(fix.pose.y_mm, -100, 1e-9);
  EXPECT_NEAR(std::sqrt(fix.covariance(0, 0)), 0.002 * 2800 / 8.0, 1e-9);
  EXPECT_EQ(fix.covariance(2, 2), 0.0);  // z held fixed
}

TEST(Locate, OneEmitterRecoversPositionWithRealisticModel) {
  const ReceiverModel m = RealisticModel();
  const geometry::Pose<double> truth{640.0, -420.0, 95.0, -88.5 * kRadiansPerDegree, 0, 0};
  const Fix fix = LocateOneEmitter(m, Observe(m, truth, 0, 0, 2950), truth.z_mm, truth.yaw_rad);
  ASSERT_TRUE(fix.ok) << fix.error;
  EXPECT_NEAR(fix.pose.x_mm, truth.x_mm, 1e-6);
  EXPECT_NEAR(fix.pose.y_mm, truth.y_mm, 1e-6);
}

TEST(Locate, TwoEmittersKnownHeightRecoversXYYaw) {
  const ReceiverModel m = RealisticModel();
  const geometry::Pose<double> truth{-350.0, 280.0, 95.0, -91.3 * kRadiansPerDegree, 0, 0};
  LocateOptions options;
  options.height_mm = truth.z_mm;
  const Fix fix =
      LocateTwoEmitters(m, Observe(m, truth, 0, 0, 2950), Observe(m, truth, 600, 600, 2950), options);
  ASSERT_TRUE(fix.ok) << fix.error;
  EXPECT_NEAR(fix.pose.x_mm, truth.x_mm, 1e-6);
  EXPECT_NEAR(fix.pose.y_mm, truth.y_mm, 1e-6);
  EXPECT_NEAR(fix.pose.yaw_rad, truth.yaw_rad, 1e-9);
  EXPECT_EQ(fix.free_parameters, 3);
  EXPECT_GT(fix.covariance(3, 3), 0.0);
}

TEST(Locate, TwoEmittersComputedHeightRecoversXYZYaw) {
  const ReceiverModel m = RealisticModel();
  const geometry::Pose<double> truth{420.0, 130.0, 80.0, 12.0 * kRadiansPerDegree, 0, 0};
  LocateOptions options;
  options.height_mode = HeightMode::kComputed;
  const Fix fix =
      LocateTwoEmitters(m, Observe(m, truth, 0, 0, 2950), Observe(m, truth, -600, 600, 2940), options);
  ASSERT_TRUE(fix.ok) << fix.error;
  EXPECT_NEAR(fix.pose.x_mm, truth.x_mm, 1e-6);
  EXPECT_NEAR(fix.pose.y_mm, truth.y_mm, 1e-6);
  EXPECT_NEAR(fix.pose.z_mm, truth.z_mm, 1e-6);
  EXPECT_NEAR(fix.pose.yaw_rad, truth.yaw_rad, 1e-9);
}

TEST(Locate, ThreeOrMoreEmittersRecoverFullPose) {
  const ReceiverModel m = RealisticModel();
  const geometry::Pose<double> truth{150.0, -220.0, 120.0, 33.0 * kRadiansPerDegree, 2.0 * kRadiansPerDegree, -1.5 * kRadiansPerDegree};
  const std::vector<EmitterObservation> obs = {
      Observe(m, truth, 0, 0, 2950), Observe(m, truth, 600, 600, 2950), Observe(m, truth, -600, 500, 2930),
      Observe(m, truth, 500, -600, 2960)};
  for (size_t n : {size_t(3), size_t(4)}) {
    const Fix fix = Locate(m, {obs.begin(), obs.begin() + n}, LocateOptions{});
    ASSERT_TRUE(fix.ok) << fix.error;
    EXPECT_EQ(fix.free_parameters, 6);
    EXPECT_NEAR(fix.pose.x_mm, truth.x_mm, 1e-5);
    EXPECT_NEAR(fix.pose.y_mm, truth.y_mm, 1e-5);
    EXPECT_NEAR(fix.pose.z_mm, truth.z_mm, 1e-5);
    EXPECT_NEAR(fix.pose.yaw_rad, truth.yaw_rad, 1e-8);
    EXPECT_NEAR(fix.pose.roll_rad, truth.roll_rad, 1e-8);
    EXPECT_NEAR(fix.pose.pitch_rad, truth.pitch_rad, 1e-8);
  }
}

// The observability test must not mistake the mm/rad scale of the Jacobian
// (the lever arm) for degeneracy: three emitters about 1 m apart at 3 m,
// impacts quantised to the firmware's 1 nm, give a full pose (poses like
// these were refused before the Jacobian's columns were scaled).
TEST(Locate, ThreeEmittersFullPoseIsObservableInAnyUnits) {
  ReceiverModel m;
  m.intrinsics = {8.0, 0.05, -0.03, 1e-3, 0.0};
  m.misalignment = {0.01, -0.005, 0.02};
  m.impact_sigma_mm = 0.002;
  for (int i = 0; i < 5; ++i) {
    const geometry::Pose<double> truth{200.0 - 37.0 * i, -150.0 + 21.0 * i, 100.0, -1.2 + 0.3 * i, 0, 0};
    std::vector<EmitterObservation> obs = {Observe(m, truth, 0, 0, 2950), Observe(m, truth, 600, 600, 2950),
                                           Observe(m, truth, -500, 700, 2900)};
    for (auto& o : obs) {
      o.x_mm = std::round(o.x_mm * 1e6) / 1e6;
      o.y_mm = std::round(o.y_mm * 1e6) / 1e6;
    }
    const Fix fix = Locate(m, obs, LocateOptions{});
    ASSERT_TRUE(fix.ok) << i << ": " << fix.error;
    EXPECT_EQ(fix.free_parameters, 6);
    // 1 nm on the PSD is ~0.4 um at 3 m; the tilt/translation trade-off of
    // this spread amplifies it, and the covariance says by how much.
    // sigma of x for the quantisation noise (1 nm / sqrt 12) instead of m's 2 um
    const double sx = std::sqrt(fix.covariance(0, 0)) * (0.29e-6 / m.impact_sigma_mm);
    EXPECT_NEAR(fix.pose.x_mm, truth.x_mm, 5 * sx + 1e-6) << i;
    EXPECT_NEAR(fix.pose.yaw_rad, truth.yaw_rad, 1e-5) << i;
  }
}

// Three emitters on one line leave the rotation about that line free.
TEST(Locate, CollinearEmittersFullPoseIsDegenerate) {
  const ReceiverModel m = RealisticModel();
  const geometry::Pose<double> truth{100.0, 200.0, 300.0, 17.0 * kRadiansPerDegree, 0.0, 0.0};
  const std::vector<EmitterObservation> obs = {Observe(m, truth, 0, 0, 2950), Observe(m, truth, 500, 0, 2950),
                                               Observe(m, truth, 1000, 0, 2950)};
  const Fix fix = Locate(m, obs, LocateOptions{});
  EXPECT_FALSE(fix.ok);
  EXPECT_NE(fix.error.find("degenerate"), std::string::npos) << fix.error;
}

TEST(Locate, LevelModeWithFourEmittersRecoversXYZYaw) {
  const ReceiverModel m = RealisticModel();
  const geometry::Pose<double> truth{150.0, -220.0, 120.0, 33.0 * kRadiansPerDegree, 0, 0};
  const std::vector<EmitterObservation> obs = {
      Observe(m, truth, 0, 0, 2950), Observe(m, truth, 600, 600, 2950), Observe(m, truth, -600, 500, 2930),
      Observe(m, truth, 500, -600, 2960)};
  LocateOptions options;
  options.level = true;
  options.height_mode = HeightMode::kComputed;
  const Fix fix = Locate(m, obs, options);
  ASSERT_TRUE(fix.ok) << fix.error;
  EXPECT_EQ(fix.free_parameters, 4);
  EXPECT_NEAR(fix.pose.x_mm, truth.x_mm, 1e-6);
  EXPECT_NEAR(fix.pose.y_mm, truth.y_mm, 1e-6);
  EXPECT_NEAR(fix.pose.z_mm, truth.z_mm, 1e-6);
  EXPECT_NEAR(fix.pose.yaw_rad, truth.yaw_rad, 1e-9);
  options.height_mode = HeightMode::kKnown;
  options.height_mm = truth.z_mm;
  const Fix known = Locate(m, obs, options);
  ASSERT_TRUE(known.ok) << known.error;
  EXPECT_EQ(known.free_parameters, 3);
  EXPECT_NEAR(known.pose.x_mm, truth.x_mm, 1e-6);
}

TEST(Locate, OneEmitterWithoutYawIsAClearError) {
  const ReceiverModel m = RealisticModel();
  const geometry::Pose<double> truth{0, 0, 95, 0, 0, 0};
  const Fix fix = Locate(m, {Observe(m, truth, 100, 0, 2950)}, LocateOptions{});
  EXPECT_FALSE(fix.ok);
  EXPECT_NE(fix.error.find("yaw"), std::string::npos) << fix.error;
}

TEST(Locate, EmitterBelowTheReceiverIsAClearError) {
  const ReceiverModel m = RealisticModel();
  EmitterObservation o{{0, 0, 50}, 0.1, 0.1, 0, 0};
  const Fix fix = LocateOneEmitter(m, o, 95.0, 0.0);
  EXPECT_FALSE(fix.ok);
  EXPECT_NE(fix.error.find("not above"), std::string::npos) << fix.error;
}

TEST(Locate, NanImpactIsAClearError) {
  const ReceiverModel m = RealisticModel();
  EmitterObservation a{{0, 0, 2950}, NAN, 0.1, 0, 0};
  EmitterObservation b{{600, 0, 2950}, 0.2, 0.1, 0, 0};
  const Fix fix = LocateTwoEmitters(m, a, b, LocateOptions{});
  EXPECT_FALSE(fix.ok);
  EXPECT_NE(fix.error.find("not finite"), std::string::npos) << fix.error;
}

TEST(Locate, CoincidentEmittersAreAClearError) {
  const ReceiverModel m = RealisticModel();
  EmitterObservation a{{0, 0, 2950}, 0.1, 0.1, 0, 0};
  const Fix fix = LocateTwoEmitters(m, a, a, LocateOptions{});
  EXPECT_FALSE(fix.ok);
  EXPECT_NE(fix.error.find("same x, y"), std::string::npos) << fix.error;
}

}  // namespace
}  // namespace vlp::locate
