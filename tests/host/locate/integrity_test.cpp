// The impact-noise model, the fix covariance and the chi^2 test against
// synthetic impacts drawn with the model's noise, through the real solver:
// NEES and chi^2 over >= 2000 seeded fixes per mode (issue 11 item 3), fault
// detection and exclusion (item 4), quality (item 5).
#include "vlp/locate/integrity.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <boost/math/distributions/chi_squared.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "vlp/locate/impact_noise.h"

namespace vlp::locate {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLength = 9.0;  // PSD mm

ReceiverModel Model() {
  ReceiverModel m;
  m.intrinsics = {8.0, 0.05, -0.03, 1e-3, 0.0};
  m.misalignment = {0.01, -0.005, 0.02};
  return m;
}

// Ceiling emitters at 3 m around the origin: the first n of them.
std::vector<std::array<double, 3>> Emitters(int n) {
  const std::vector<std::array<double, 3>> all = {
      {-500, -500, 3000}, {500, -500, 2950}, {500, 500, 3000}, {-500, 500, 3050}, {0, 0, 2900}};
  return {all.begin(), all.begin() + n};
}

struct Mode {
  const char* name;
  int emitters;
  LocateOptions options;
  bool tilted;  // true poses with roll/pitch (full pose)
};

std::vector<Mode> Modes() {
  LocateOptions known;
  known.height_mm = 100.0;
  LocateOptions one = known;
  one.yaw_known = true;
  one.yaw_rad = 0.4;
  LocateOptions computed = known;
  computed.height_mode = HeightMode::kComputed;
  LocateOptions level = known;
  level.level = true;
  return {{"1 emitter", 1, one, false},          {"2 emitters known height", 2, known, false},
          {"2 emitters computed height", 2, computed, false}, {"4 emitters level", 4, level, false},
          {"4 emitters full pose", 4, known, true}, {"5 emitters full pose", 5, known, true}};
}

// Parameter layout of the free parameters within (x, y, z, yaw, roll, pitch).
std::vector<int> FreeIndexes(int p) {
  switch (p) {
    case 2: return {0, 1};
    case 3: return {0, 1, 3};
    case 4: return {0, 1, 2, 3};
    default: return {0, 1, 2, 3, 4, 5};
  }
}

struct Draw {
  std::vector<EmitterObservation> obs;
  geometry::Pose<double> truth;
};

// One seeded fix: a random pose, each emitter's impact with the model's
// noise at a random SNR (6..20 dB), its covariance evaluated at the measured
// point as locate does from a row.
bool DrawFix(const ReceiverModel& m, const Mode& mode, std::mt19937_64& rng, Draw* d, double bias_mm = 0,
             int biased = -1) {
  std::uniform_real_distribution<double> xy(-400, 400), yaw(-kPi, kPi), tilt(-0.03, 0.03), snr_db(6, 20);
  std::normal_distribution<double> gauss(0, 1);
  const double n_eff = EffectiveSamples(10000, 100);
  d->truth = {xy(rng), xy(rng), mode.options.height_mm, mode.options.yaw_known ? 0.4 : yaw(rng), 0, 0};
  if (mode.tilted) d->truth.roll_rad = tilt(rng), d->truth.pitch_rad = tilt(rng);
  d->obs.clear();
  const auto emitters = Emitters(mode.emitters);
  for (size_t k = 0; k < emitters.size(); ++k) {
    EmitterObservation o{{emitters[k][0], emitters[k][1], emitters[k][2]}, 0, 0, 0, 0};
    double x, y;
    if (!geometry::ProjectToPsd(m.intrinsics, m.misalignment, d->truth, o.emitter_mm, &x, &y)) return false;
    if (std::abs(x) > 4.0 || std::abs(y) > 4.0) return false;
    const double snr = std::pow(10.0, snr_db(rng) / 10);
    const Eigen::Matrix2d c = ImpactCovariance(x, y, kLength, kLength, snr, n_eff);
    const Eigen::Matrix2d l = c.llt().matrixL();
    const Eigen::Vector2d e = l * Eigen::Vector2d(gauss(rng), gauss(rng));
    o.x_mm = x + e.x() + (static_cast<int>(k) == biased ? bias_mm : 0.0);
    o.y_mm = y + e.y();
    const Eigen::Matrix2d at = ImpactCovariance(o.x_mm, o.y_mm, kLength, kLength, snr, n_eff);
    o.covariance_mm2[0] = at(0, 0), o.covariance_mm2[1] = at(0, 1), o.covariance_mm2[2] = at(1, 1);
    d->obs.push_back(o);
  }
  return true;
}

double Nees(const Fix& f, const geometry::Pose<double>& t) {
  const int p = f.free_parameters;
  const std::vector<int> idx = FreeIndexes(p);
  const double est[6] = {f.pose.x_mm, f.pose.y_mm, f.pose.z_mm, f.pose.yaw_rad, f.pose.roll_rad, f.pose.pitch_rad};
  const double tru[6] = {t.x_mm, t.y_mm, t.z_mm, t.yaw_rad, t.roll_rad, t.pitch_rad};
  Eigen::VectorXd e(p);
  Eigen::MatrixXd c(p, p);
  for (int i = 0; i < p; ++i) {
    e(i) = est[idx[i]] - tru[idx[i]];
    if (idx[i] == 3) e(i) = std::remainder(e(i), 2 * kPi);
    for (int j = 0; j < p; ++j) c(i, j) = f.covariance(idx[i], idx[j]);
  }
  return e.dot(c.ldlt().solve(e));
}

TEST(ImpactNoise, TaperAndFormula) {
  EXPECT_DOUBLE_EQ(EffectiveSamples(1000, 0), 1000.0);
  // Tukey alpha: N (1 - alpha/2)^2 / (1 - 5 alpha / 8).
  EXPECT_NEAR(EffectiveSamples(10000, 100) / 10000, 0.95 * 0.95 / (1 - 0.0625), 1e-3);
  EXPECT_NEAR(EffectiveSamples(10000, 1000) / 10000, 0.25 / 0.375, 1e-3);
  // The centre: var x = L^2 / (16 N S).
  const Eigen::Matrix2d c = ImpactCovariance(0, 0, 9, 9, 10.0, 1000);
  EXPECT_DOUBLE_EQ(c(0, 0), 81.0 / (16 * 1000 * 10.0));
  EXPECT_DOUBLE_EQ(c(0, 1), 0.0);
  // Off centre: (1+u^2)^2 (1+v^2), u v (1+u^2)(1+v^2).
  const Eigen::Matrix2d d = ImpactCovariance(2.25, -1.125, 9, 9, 10.0, 1000);  // u = 0.5, v = -0.25
  const double k = 81.0 / (16 * 1000 * 10.0);
  EXPECT_NEAR(d(0, 0), k * 1.25 * 1.25 * 1.0625, 1e-15);
  EXPECT_NEAR(d(1, 1), k * 1.25 * 1.0625 * 1.0625, 1e-15);
  EXPECT_NEAR(d(0, 1), k * -0.125 * 1.25 * 1.0625, 1e-15);
  // A row: SNR 12 dB = 1200 cB; without an SNR (hand-made rows), unknown.
  rows::ImpactRow row;
  row.snr_cb = 1200;
  row.amplitude_q8 = 256 * 900;
  Eigen::Matrix2d r;
  ASSERT_TRUE(RowImpactCovariance(row, 9, 9, 1000, &r));
  EXPECT_NEAR(r(0, 0), 81.0 / (16 * 1000 * std::pow(10.0, 1.2)), 1e-15);
  EXPECT_FALSE(RowImpactCovariance(row, INFINITY, 9, 1000, &r));
  EXPECT_FALSE(RowImpactCovariance(row, 9, 9, 0, &r));
  row.snr_cb = 0, row.amplitude_q8 = 0;
  EXPECT_FALSE(RowImpactCovariance(row, 9, 9, 1000, &r));
}

TEST(ImpactNoise, UndistortionJacobianIsTheCorrectionsDerivative) {
  const ReceiverModel m = Model();
  const double x = 2.1, y = -1.3, h = 1e-6;
  const Eigen::Matrix2d j = UndistortionJacobian(m.intrinsics, x, y);
  double a, b, c, d;
  geometry::UndistortImpact(m.intrinsics, x + h, y, &a, &b);
  geometry::UndistortImpact(m.intrinsics, x - h, y, &c, &d);
  EXPECT_NEAR(j(0, 0), (a - c) / (2 * h), 1e-8);
  EXPECT_NEAR(j(1, 0), (b - d) / (2 * h), 1e-8);
  geometry::UndistortImpact(m.intrinsics, x, y + h, &a, &b);
  geometry::UndistortImpact(m.intrinsics, x, y - h, &c, &d);
  EXPECT_NEAR(j(0, 1), (a - c) / (2 * h), 1e-8);
  EXPECT_NEAR(j(1, 1), (b - d) / (2 * h), 1e-8);
}

TEST(Integrity, ChiSquaredThresholdsArePfaQuantiles) {
  EXPECT_NEAR(ChiSquaredThreshold(1), 15.137, 1e-3);
  EXPECT_NEAR(ChiSquaredThreshold(2), 18.421, 1e-3);
  EXPECT_NEAR(ChiSquaredThreshold(6), 27.856, 1e-3);
  EXPECT_NEAR(ChiSquaredPValue(ChiSquaredThreshold(3), 3), kFalseAlarmPerFix, 1e-12);
  EXPECT_NEAR(ChiSquaredPValue(2.0, 2), std::exp(-1.0), 1e-12);
}

// NEES of the fix covariance and chi^2 of the whitened residual, per mode.
TEST(Integrity, NeesAndChiSquaredMatchTheirDistributions) {
  const ReceiverModel m = Model();
  constexpr int kFixes = 2000;
  std::printf("%-28s %5s %4s %9s %9s %9s %9s %9s\n", "mode", "fixes", "dof", "NEES", "in 95 %", "chi2", "chi2 dof",
              "quality");
  uint64_t seed = 11;
  for (const Mode& mode : Modes()) {
    std::mt19937_64 rng(seed++);
    double nees_sum = 0, chi2_sum = 0, quality_sum = 0;
    int inside = 0, fixes = 0, flagged = 0, p = 0, dof = 0;
    Draw d;
    while (fixes < kFixes) {
      if (!DrawFix(m, mode, rng, &d)) continue;
      std::vector<std::string> ids;
      for (size_t k = 0; k < d.obs.size(); ++k) ids.push_back(std::to_string(k + 1));
      const CheckedFix c = LocateChecked(m, d.obs, ids, mode.options);
      ASSERT_NE(c.verdict, Verdict::kNoFix) << mode.name << ": " << c.detail;
      flagged += c.verdict != Verdict::kOk;
      // The all-emitter fix, whatever the verdict (the rare flagged ones solved again).
      const Fix f = c.verdict == Verdict::kOk ? c.fix : Locate(m, d.obs, mode.options);
      p = f.free_parameters;
      dof = f.dof;
      const double nees = Nees(f, d.truth);
      nees_sum += nees;
      const boost::math::chi_squared_distribution<double> chi(p);
      inside += nees <= boost::math::quantile(chi, 0.95);
      chi2_sum += f.chi2;
      quality_sum += c.fix.quality;
      ++fixes;
    }
    const double nees_mean = nees_sum / fixes, fraction = double(inside) / fixes, chi2_mean = chi2_sum / fixes;
    std::printf("%-28s %5d %4d %9.3f %9.3f %9.3f %9d %9.1f\n", mode.name, fixes, p, nees_mean, fraction, chi2_mean,
                dof, quality_sum / fixes);
    EXPECT_NEAR(nees_mean, p, 0.15 * p) << mode.name;
    EXPECT_GE(fraction, 0.93) << mode.name;
    EXPECT_LE(fraction, 0.97) << mode.name;
    if (dof > 0) {
      EXPECT_NEAR(chi2_mean, dof, 0.15 * dof) << mode.name;
    }
    // P_fa 1e-4 per fix: 0.2 expected false alarms in 2000 (a few at most).
    EXPECT_LE(flagged, 3) << mode.name;
    EXPECT_EQ(dof, 2 * mode.emitters - p) << mode.name;
  }
}

TEST(Integrity, OneFaultyEmitterIsExcludedWhenTheRestCanBeTested) {
  const ReceiverModel m = Model();
  std::mt19937_64 rng(5);
  Draw d;
  const Mode level = Modes()[3];  // 4 emitters level: 3 left, dof 3
  ASSERT_TRUE(DrawFix(m, level, rng, &d, 0.05, 2));  // 50 um on emitter 3, ~10 sigma
  const std::vector<std::string> ids = {"11", "12", "13", "14"};
  const CheckedFix c = LocateChecked(m, d.obs, ids, level.options);
  ASSERT_EQ(c.verdict, Verdict::kExcluded) << c.detail;
  EXPECT_EQ(c.excluded, std::vector<size_t>{2});
  EXPECT_EQ(c.fix.emitters_used, 3);
  EXPECT_EQ(c.detail.rfind("emitter 13 excluded: chi2 ", 0), 0u) << c.detail;
  EXPECT_EQ(c.detail.find(','), std::string::npos) << c.detail;
  EXPECT_LT(std::hypot(c.fix.pose.x_mm - d.truth.x_mm, c.fix.pose.y_mm - d.truth.y_mm), 5 * std::sqrt(c.fix.covariance(0, 0) + c.fix.covariance(1, 1)));
  EXPECT_GT(c.fix.quality, 0);
  // The all-emitter fix was pulled away and failed its test.
  const Fix all = Locate(m, d.obs, level.options);
  EXPECT_GT(all.chi2, ChiSquaredThreshold(all.dof));
}

TEST(Integrity, TwoFaultsOrNoRedundancyLeftAreInconsistent) {
  const ReceiverModel m = Model();
  std::mt19937_64 rng(6);
  Draw d;
  const std::vector<std::string> ids = {"1", "2", "3", "4", "5"};
  // Level, 4 emitters, two of them 50 um off: no single exclusion explains it.
  const Mode level = Modes()[3];
  ASSERT_TRUE(DrawFix(m, level, rng, &d, 0.05, 0));
  d.obs[1].y_mm -= 0.05;
  CheckedFix c = LocateChecked(m, d.obs, ids, level.options);
  EXPECT_EQ(c.verdict, Verdict::kInconsistent) << c.detail;
  EXPECT_EQ(c.fix.quality, 0);
  EXPECT_TRUE(c.fix.ok);  // its pose is kept, flagged
  // Full pose with 4 emitters: the 3 left have dof 0, nothing to test them with.
  const Mode full = Modes()[4];
  ASSERT_TRUE(DrawFix(m, full, rng, &d, 0.5, 1));  // tilt absorbs much of a fault: a large one
  d.obs[1].y_mm -= 0.5;
  c = LocateChecked(m, d.obs, ids, full.options);
  EXPECT_EQ(c.verdict, Verdict::kInconsistent) << c.detail;
  EXPECT_NE(c.detail.find("too few emitters to exclude one (dof 0 without one)"), std::string::npos) << c.detail;
  // 2 emitters, known height: 1 left has dof 0.
  const Mode two = Modes()[1];
  ASSERT_TRUE(DrawFix(m, two, rng, &d, 0.05, 1));
  c = LocateChecked(m, d.obs, ids, two.options);
  EXPECT_EQ(c.verdict, Verdict::kInconsistent) << c.detail;
  // 5 emitters full pose: 4 left, dof 2 -- the fault is found.
  const Mode five = Modes()[5];
  ASSERT_TRUE(DrawFix(m, five, rng, &d, 0.2, 4));
  c = LocateChecked(m, d.obs, ids, five.options);
  EXPECT_EQ(c.verdict, Verdict::kExcluded) << c.detail;
  EXPECT_EQ(c.excluded, std::vector<size_t>{4});
}

TEST(Integrity, QualityFromPValueAndHdop) {
  Fix f;
  EXPECT_EQ(FixQuality(f), 0);  // no fix
  f.ok = true;
  f.hdop = 0.7;
  f.dof = 3;
  f.chi2 = 3.0;  // p = 0.39
  EXPECT_EQ(FixQuality(f), 100);
  f.chi2 = ChiSquaredThreshold(3);  // p = P_fa
  EXPECT_EQ(FixQuality(f), 0);
  // p = sqrt(0.05 * 1e-4), half way in log p.
  const boost::math::chi_squared_distribution<double> chi(3);
  f.chi2 = boost::math::quantile(boost::math::complement(chi, std::sqrt(kConsistentPValue * kFalseAlarmPerFix)));
  EXPECT_EQ(FixQuality(f), 50);
  // Unchecked (dof 0): at most 50; poor geometry scales it down.
  f.dof = 0;
  f.chi2 = 0;
  EXPECT_EQ(FixQuality(f), 50);
  f.hdop = 8.0;
  EXPECT_EQ(FixQuality(f), 13);  // 100 * 0.5 * 0.25, rounded
  f.dof = 2;
  f.hdop = 4.0;
  EXPECT_EQ(FixQuality(f), 50);
  // A passing fix rounds to no less than 1 (0 is a rejection's).
  f.hdop = 1e6;
  EXPECT_EQ(FixQuality(f), 1);
  f.hdop = 4.0;
  // One emitter overhead, yaw and height known: HDOP sqrt(2) from the solver.
  const ReceiverModel m = Model();
  EmitterObservation o{{0, 0, 3000}, 0, 0, 0, 0};
  geometry::ProjectToPsd(m.intrinsics, m.misalignment, geometry::Pose<double>{0, 0, 100, 0.4, 0, 0}, o.emitter_mm,
                         &o.x_mm, &o.y_mm);
  const Fix one = LocateOneEmitter(m, o, 100, 0.4);
  ASSERT_TRUE(one.ok) << one.error;
  EXPECT_NEAR(one.hdop, std::sqrt(2.0), 0.01);
  EXPECT_EQ(one.dof, 0);
}

}  // namespace
}  // namespace vlp::locate
