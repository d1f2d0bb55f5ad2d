#include "vlp/calib/weak_calibration.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "vlp/common/error.h"
#include "vlp/geometry/angle_units.h"
#include "vlp/geometry/receiver_model.h"
#include "support/run_command.h"

namespace vlp::calib {
namespace {

using vlp::geometry::kRadiansPerDegree;

struct Truth {
  geometry::ReceiverIntrinsics<double> in{8.12, 0.08, -0.05, 1.2e-3, 0.0};
  geometry::Misalignment<double> mis{0.5 * kRadiansPerDegree, -0.7 * kRadiansPerDegree, 0.3 * kRadiansPerDegree};
  double e2[3] = {0.0, 0.0, 2900.0};
  double e4[3] = {600.0, 600.0, 2910.0};
};

// The paper's setup: 6 receiver positions (corners and near the centre), two emitters.
std::vector<CalibrationPosition> Observe(const Truth& t, double sigma_xy, double sigma_yaw_deg) {
  const double xy[6][2] = {{-500, -450}, {500, -450}, {-500, 450}, {500, 450}, {-100, -150}, {100, 150}};
  const double yaw_deg[6] = {-90.0, -88.4, -91.2, -89.5, -90.7, -91.9};
  std::vector<CalibrationPosition> positions;
  for (int n = 0; n < 6; ++n) {
    CalibrationPosition p{"p" + std::to_string(n), xy[n][0], xy[n][1], 100.0, yaw_deg[n], sigma_xy, 0.0,
                          sigma_yaw_deg, {}};
    const geometry::Pose<double> pose{xy[n][0], xy[n][1], 100.0, yaw_deg[n] * kRadiansPerDegree, 0, 0};
    for (auto [id, e] : {std::pair<const char*, const double*>{"2", t.e2}, {"4", t.e4}}) {
      PsdImpact i{id, 0, 0};
      EXPECT_TRUE(geometry::ProjectToPsd(t.in, t.mis, pose, e, &i.x_mm, &i.y_mm));
      p.impacts.push_back(i);
    }
    positions.push_back(p);
  }
  return positions;
}

Site PaperSite(const Truth& t) {
  Site s;
  // Measured emitter positions off by up to 15 mm, tolerance 20 mm.
  s.emitters = {{"2", {t.e2[0] + 12.0, t.e2[1] - 9.0, t.e2[2] + 15.0}, 20.0},
                {"4", {t.e4[0] - 14.0, t.e4[1] + 6.0, t.e4[2] - 11.0}, 20.0}};
  s.f_nominal_mm = 8.0;
  s.f_min_mm = 7.5;
  s.f_max_mm = 8.5;
  s.emitter_prior = false;  // noise-free: let the data alone decide
  s.starts = 2;
  return s;
}

void ExpectRelative(double value, double truth, double rel, const char* what) {
  EXPECT_LE(std::abs(value - truth), rel * std::abs(truth)) << what << " = " << value << ", truth " << truth;
}

TEST(WeakCalibration, NoiseFreeDataRecoverAll13Parameters) {
  const Truth t;
  Site site = PaperSite(t);
  site.walls.resize(1);
  site.walls[0].reflectance = 0.3;
  site.emitters[0].half_power_angle_deg = 35.0;
  const auto result = CalibrateWeak(site, Observe(t, 0.0, 0.0));
  const Calibration& c = result.calibration;
  // The site's walls and beams go into calib.toml (for locate's wall model).
  ASSERT_EQ(c.walls.size(), 1u);
  EXPECT_EQ(c.walls[0].reflectance, 0.3);
  EXPECT_EQ(c.FindEmitter(site.emitters[0].id)->half_power_angle_deg, 35.0);
  ExpectRelative(c.intrinsics.f_mm, t.in.f_mm, 1e-6, "f");
  ExpectRelative(c.intrinsics.cx_mm, t.in.cx_mm, 1e-6, "cx");
  ExpectRelative(c.intrinsics.cy_mm, t.in.cy_mm, 1e-6, "cy");
  ExpectRelative(c.intrinsics.k1, t.in.k1, 1e-6, "k1");
  ExpectRelative(c.misalignment.alpha_rad, t.mis.alpha_rad, 1e-6, "alpha");
  ExpectRelative(c.misalignment.beta_rad, t.mis.beta_rad, 1e-6, "beta");
  ExpectRelative(c.misalignment.gamma_rad, t.mis.gamma_rad, 1e-6, "gamma");
  ASSERT_EQ(c.emitters.size(), 2u);
  for (const auto& e : c.emitters) {
    const double* truth = e.id == "2" ? t.e2 : t.e4;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(e.xyz_mm[k], truth[k], 1e-6 * 2900.0) << e.id << " " << k;
  }
  EXPECT_LT(c.reprojection_rms_um, 1e-6);
  EXPECT_NEAR(c.plane_z_mm, 100.0, 1e-12);
  // The PSD it was calibrated for goes into calib.toml (locate checks it).
  EXPECT_EQ(c.psd_length_x_mm, PaperSite(t).psd_size_x_mm);
  EXPECT_EQ(c.psd_length_y_mm, PaperSite(t).psd_size_y_mm);
}

TEST(WeakCalibration, RecoversWithPosePriorsAndNoise) {
  // Poses free with priors (sigma 5 mm, 1 deg), emitter priors at the
  // measured (15 mm off) positions: exact impacts (sigma 2 um) outweigh the
  // priors, so the emitters come out close to the truth.
  const Truth t;
  Site site = PaperSite(t);
  site.emitter_prior = true;
  const auto result = CalibrateWeak(site, Observe(t, 5.0, 1.0));
  const Calibration& c = result.calibration;
  EXPECT_LT(c.reprojection_rms_um, 0.1 * 1000.0 * site.impact_sigma_mm);
  for (const auto& e : c.emitters) {
    const double* truth = e.id == "2" ? t.e2 : t.e4;
    EXPECT_NEAR(e.xyz_mm[0], truth[0], 3.0) << e.id;
    EXPECT_NEAR(e.xyz_mm[1], truth[1], 3.0) << e.id;
  }
  EXPECT_GT(c.sigma_f_mm, 0.0);
  EXPECT_GT(c.emitters[0].sigma_mm[0], 0.0);
}

// Every number of the result, as bits.
std::vector<double> AllNumbers(const WeakCalibrationResult& r) {
  const Calibration& c = r.calibration;
  std::vector<double> v = {c.intrinsics.f_mm, c.intrinsics.cx_mm, c.intrinsics.cy_mm, c.intrinsics.k1,
                           c.misalignment.alpha_rad, c.misalignment.beta_rad, c.misalignment.gamma_rad,
                           c.sigma_f_mm, c.sigma_cx_mm, c.sigma_cy_mm, c.sigma_k1, c.sigma_alpha_deg,
                           c.sigma_beta_deg, c.sigma_gamma_deg, c.reprojection_rms_um, c.plane_z_mm,
                           r.scaled_condition_number};
  for (const auto& e : c.emitters) v.insert(v.end(), {e.xyz_mm[0], e.xyz_mm[1], e.xyz_mm[2], e.sigma_mm[0],
                                                      e.sigma_mm[1], e.sigma_mm[2]});
  v.insert(v.end(), r.start_costs.begin(), r.start_costs.end());
  return v;
}

// Run by the next test in a child process (skipped otherwise): prints every
// number of a calibration with 1-sigma, as exact bits.
TEST(WeakCalibration, PrintNumbersForTheNextTest) {
  if (std::getenv("VLP_PRINT_CALIBRATION") == nullptr) GTEST_SKIP() << "helper of BitIdenticalWhateverTheAllocator";
  const Truth t;
  Site site = PaperSite(t);
  site.emitter_prior = true;
  for (double v : AllNumbers(CalibrateWeak(site, Observe(t, 5.0, 1.0)))) std::printf("%a\n", v);
}

// The result does not depend on where the allocator puts things:
// ceres::Covariance orders its columns by the parameter blocks' addresses, and
// with blocks on the stack and in separate heap nodes the 1-sigma values
// changed in their last bits with glibc's malloc settings (and heap history).
TEST(WeakCalibration, BitIdenticalWhateverTheAllocator) {
  std::string first;
  for (const char* tunables : {"", "glibc.malloc.tcache_count=0",
                               "glibc.malloc.mmap_threshold=0:glibc.malloc.tcache_count=0"}) {
    std::string out, err;
    ASSERT_EQ(test_support::RunCommand(std::string("VLP_PRINT_CALIBRATION=1 GLIBC_TUNABLES=") + tunables +
                                           " /proc/" + std::to_string(::getpid()) +
                                           "/exe --gtest_filter=WeakCalibration.PrintNumbersForTheNextTest",
                                       &out, &err),
              0)
        << err;
    const std::string numbers = out.substr(0, out.find("[       OK ]"));
    ASSERT_NE(numbers.find("0x"), std::string::npos) << out;
    if (first.empty()) first = numbers;
    EXPECT_EQ(numbers, first) << "GLIBC_TUNABLES=" << tunables;
  }
}

TEST(WeakCalibration, BoundsAreRespectedAndReported) {
  Truth t;
  t.mis.beta_rad = -3.0 * kRadiansPerDegree;  // outside the +-2 deg box
  const Site site = PaperSite(t);
  const auto result = CalibrateWeak(site, Observe(t, 0.0, 0.0));
  const Calibration& c = result.calibration;
  EXPECT_GE(c.misalignment.beta_rad, -2.0 * kRadiansPerDegree - 1e-12);
  EXPECT_LE(std::abs(c.misalignment.alpha_rad), 2.0 * kRadiansPerDegree + 1e-12);
  EXPECT_GE(c.intrinsics.f_mm, 7.5);
  EXPECT_LE(c.intrinsics.f_mm, 8.5);
  for (const auto& e : c.emitters) {
    const SiteEmitter* s = site.FindEmitter(e.id);
    for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(e.xyz_mm[k] - s->xyz_mm[k]), 20.0 + 1e-9);
  }
  bool warned = false;
  for (const auto& w : c.warnings) warned = warned || w.find("on its bound") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(WeakCalibration, CommonEmitterHeightIsOneParameter) {
  Truth t;
  t.e4[2] = t.e2[2];  // both emitters on one ceiling plane
  Site site = PaperSite(t);
  site.common_emitter_height = true;
  const auto result = CalibrateWeak(site, Observe(t, 0.0, 0.0));
  const Calibration& c = result.calibration;
  ASSERT_EQ(c.emitters.size(), 2u);
  EXPECT_EQ(c.emitters[0].xyz_mm[2], c.emitters[1].xyz_mm[2]);
  EXPECT_NEAR(c.emitters[0].xyz_mm[2], t.e2[2], 1e-6 * t.e2[2]);
  ExpectRelative(c.intrinsics.f_mm, t.in.f_mm, 1e-6, "f");
}

TEST(WeakCalibration, CollinearPositionsAreAClearError) {
  const Truth t;
  auto positions = Observe(t, 0.0, 0.0);
  for (auto& p : positions) p.y_mm = 0.5 * p.x_mm;  // all on one line
  try {
    CalibrateWeak(PaperSite(t), positions, "obs.csv");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("obs.csv: calibration positions are collinear"), std::string::npos)
        << e.what();
  }
}

TEST(WeakCalibration, TooFewEquationsIsAClearError) {
  const Truth t;
  auto positions = Observe(t, 0.0, 0.0);
  positions.resize(3);  // 12 equations for 13 parameters
  EXPECT_THROW(CalibrateWeak(PaperSite(t), positions, "obs.csv"), Error);
}

TEST(WeakCalibration, UnknownEmitterIsAClearError) {
  const Truth t;
  auto positions = Observe(t, 0.0, 0.0);
  positions[0].impacts[0].emitter = "7";
  try {
    CalibrateWeak(PaperSite(t), positions, "obs.csv");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("emitter '7' is not in the site file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vlp::calib
