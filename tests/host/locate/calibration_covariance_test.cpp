// The calibration's share of a fix's covariance (locate.cpp,
// CalibrationCovariance; docs/geometry.md) against a Monte Carlo: a
// calibration whose errors are drawn from a correlated covariance C (the
// emitters, a common height, the lens and the misalignment) locates the
// same, exact impact points; the spread of the fixes it gives must be the
// covariance that locate reports for the calibration's mean with C.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "vlp/geometry/angle_units.h"
#include "vlp/locate/locate.h"

namespace vlp::locate {
namespace {

using geometry::kRadiansPerDegree;
using Parameter = CalibrationUncertainty::Parameter;

constexpr int kEmitters = 4;
const double kEmitterXy[kEmitters][2] = {{-500, -500}, {500, -500}, {500, 500}, {-500, 500}};
constexpr double kCeiling = 3000;

// The parameter list: f, alpha, beta, gamma, each emitter's x and y, the common height.
std::vector<Parameter> Parameters() {
  std::vector<Parameter> p = {Parameter::kF, Parameter::kAlpha, Parameter::kBeta, Parameter::kGamma};
  for (int i = 0; i < 2 * kEmitters + 1; ++i) p.push_back(Parameter::kEmitterCoordinate);
  return p;
}
int EmitterIndex(int i, int d) { return d < 2 ? 4 + 2 * i + d : 4 + 2 * kEmitters; }

ReceiverModel Truth() {
  ReceiverModel m;
  m.intrinsics = {8.0, 0.02, -0.03, 1.2e-3, 0};
  m.misalignment = {0.3 * kRadiansPerDegree, -0.2 * kRadiansPerDegree, 0.5 * kRadiansPerDegree};
  m.impact_sigma_mm = 1e-7;  // the impacts' own share negligible: what is left is the calibration's
  return m;
}

// A correlated C = B B^T: each parameter's own sigma plus common modes that
// couple the emitters' shift with the misalignment (as a weak calibration's do).
Eigen::MatrixXd SquareRoot() {
  const int m = static_cast<int>(Parameters().size());
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(m, m + 2);
  b(0, 0) = 0.02;                              // f, mm
  b(1, 1) = b(2, 2) = 0.05 * kRadiansPerDegree;  // alpha, beta
  b(3, 3) = 0.1 * kRadiansPerDegree;           // gamma
  for (int k = 4; k < m; ++k) b(k, k) = 2.0;   // emitter coordinates, mm
  // Common modes: all emitters shifted in x with beta, in y with alpha.
  for (int i = 0; i < kEmitters; ++i) {
    b(EmitterIndex(i, 0), m) = 5.0;
    b(EmitterIndex(i, 1), m + 1) = 5.0;
  }
  b(2, m) = 5.0 / kCeiling;
  b(1, m + 1) = -5.0 / kCeiling;
  return b;
}

std::vector<EmitterObservation> Observations(const ReceiverModel& m, const geometry::Pose<double>& pose,
                                             const Eigen::VectorXd& error) {
  std::vector<EmitterObservation> obs;
  for (int i = 0; i < kEmitters; ++i) {
    EmitterObservation o{{kEmitterXy[i][0], kEmitterXy[i][1], kCeiling}, 0, 0, 0, 0};
    EXPECT_TRUE(geometry::ProjectToPsd(m.intrinsics, m.misalignment, pose, o.emitter_mm, &o.x_mm, &o.y_mm));
    for (int d = 0; d < 3; ++d) {
      o.calibrated[d] = EmitterIndex(i, d);
      o.emitter_mm[d] += error(EmitterIndex(i, d));  // the calibration's idea of where the emitter is
    }
    obs.push_back(o);
  }
  return obs;
}

ReceiverModel Calibrated(const ReceiverModel& truth, const Eigen::VectorXd& error) {
  ReceiverModel m = truth;
  m.intrinsics.f_mm += error(0);
  m.misalignment.alpha_rad += error(1);
  m.misalignment.beta_rad += error(2);
  m.misalignment.gamma_rad += error(3);
  return m;
}

TEST(CalibrationCovariance, MatchesTheSpreadOfFixesFromCalibrationsDrawnFromIt) {
  const ReceiverModel truth = Truth();
  const Eigen::MatrixXd b = SquareRoot();
  const int m = static_cast<int>(b.rows());
  const geometry::Pose<double> pose{180.0, -120.0, 0.0, 20 * kRadiansPerDegree, 0, 0};
  LocateOptions options;
  options.level = true;
  options.height_mm = 0.0;

  // What locate reports for the calibration's mean (the truth) with C.
  ReceiverModel with_c = truth;
  auto u = std::make_shared<CalibrationUncertainty>();
  u->parameter = Parameters();
  u->covariance = b * b.transpose();
  with_c.calibration = u;
  const Fix reported = Locate(with_c, Observations(truth, pose, Eigen::VectorXd::Zero(m)), options);
  ASSERT_TRUE(reported.ok) << reported.error;
  const Fix exact = Locate(truth, Observations(truth, pose, Eigen::VectorXd::Zero(m)), options);
  ASSERT_TRUE(exact.ok) << exact.error;
  EXPECT_LT(exact.covariance(0, 0), 1e-6 * reported.covariance(0, 0));  // without C: the impacts' share only

  // The fixes that calibrations drawn from C give for the same impacts.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> gauss;
  constexpr int kDraws = 3000;
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();  // x, y, yaw
  const std::vector<EmitterObservation> seen = Observations(truth, pose, Eigen::VectorXd::Zero(m));
  for (int n = 0; n < kDraws; ++n) {
    Eigen::VectorXd z(b.cols());
    for (int k = 0; k < z.size(); ++k) z(k) = gauss(rng);
    const Eigen::VectorXd error = b * z;
    std::vector<EmitterObservation> obs = seen;
    for (int i = 0; i < kEmitters; ++i)
      for (int d = 0; d < 3; ++d) obs[i].emitter_mm[d] += error(EmitterIndex(i, d));
    const Fix f = Locate(Calibrated(truth, error), obs, options);
    ASSERT_TRUE(f.ok) << f.error;
    const Eigen::Vector3d e(f.pose.x_mm - pose.x_mm, f.pose.y_mm - pose.y_mm,
                            std::remainder(f.pose.yaw_rad - pose.yaw_rad, 2 * M_PI));
    spread += e * e.transpose() / kDraws;
  }
  const int index[3] = {0, 1, 3};  // x, y, yaw in the fix's 6x6
  // 3000 draws: a variance's standard error is sqrt(2 / 3000) = 2.6 %.
  for (int a = 0; a < 3; ++a) {
    const double want = reported.covariance(index[a], index[a]);
    EXPECT_NEAR(spread(a, a) / want, 1.0, 0.1) << "parameter " << a << ": spread " << spread(a, a) << ", reported " << want;
  }
  const double corr_reported =
      reported.covariance(0, 1) / std::sqrt(reported.covariance(0, 0) * reported.covariance(1, 1));
  EXPECT_NEAR(spread(0, 1) / std::sqrt(spread(0, 0) * spread(1, 1)), corr_reported, 0.1);
}

}  // namespace
}  // namespace vlp::locate
