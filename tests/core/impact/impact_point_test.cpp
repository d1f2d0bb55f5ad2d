#include "vlp/impact/impact_point.h"

#include <gtest/gtest.h>

#include <complex>
#include <random>

#include "support/demod_test_util.h"
#include "support/test_signal.h"
#include "vlp/demod/goertzel_bank.h"
#include "vlp/demod/iq_demodulator_bank.h"
#include "vlp/reference/dft_reference.h"
#include "vlp/reference/impact_reference.h"

namespace vlp::impact {
namespace {

constexpr double kLength = 9.0;  // mm
constexpr int32_t kHalfNm = 4500000;

TEST(ImpactFromCurrents, ClosedForms) {
  const int64_t centre[4] = {100, 100, 100, 100};
  ImpactPoint p = ImpactFromCurrents(centre, kHalfNm, kHalfNm);
  EXPECT_TRUE(p.valid);
  EXPECT_EQ(p.x_nm, 0);
  EXPECT_EQ(p.y_nm, 0);
  // All light on X2: x = y = +L/2 (anode X2 sits at (+, +)).
  const int64_t x2[4] = {0, 1000, 0, 0};
  p = ImpactFromCurrents(x2, kHalfNm, kHalfNm);
  EXPECT_EQ(p.x_nm, kHalfNm);
  EXPECT_EQ(p.y_nm, kHalfNm);
  // Y1 at (+, -).
  const int64_t y1[4] = {0, 0, 1 << 20, 0};
  p = ImpactFromCurrents(y1, kHalfNm, kHalfNm);
  EXPECT_EQ(p.x_nm, kHalfNm);
  EXPECT_EQ(p.y_nm, -kHalfNm);
  const int64_t none[4] = {0, 0, 0, 0};
  EXPECT_FALSE(ImpactFromCurrents(none, kHalfNm, kHalfNm).valid);
  const int64_t negative[4] = {-5, 1, 1, 1};
  EXPECT_FALSE(ImpactFromCurrents(negative, kHalfNm, kHalfNm).valid);
}

// Currents of a spot at (x, y) mm on the 9 mm PSD, at a scale of 2^40.
void SpotCurrents(double x_mm, double y_mm, int64_t w[4]) {
  double d[4];
  reference::CornerSplit(x_mm, y_mm, kLength, kLength, d);
  for (int c = 0; c < 4; ++c) w[c] = static_cast<int64_t>(std::llround(d[c] * double(int64_t{1} << 40)));
}

TEST(ImpactFromCurrents, OffPsdIsFlagged) {
  int64_t w[4];
  SpotCurrents(6.0, 0.0, w);  // 1.5 mm beyond the edge
  ImpactPoint p = ImpactFromCurrents(w, kHalfNm, kHalfNm);
  EXPECT_TRUE(p.valid);
  EXPECT_TRUE(p.off_psd);
  EXPECT_NEAR(p.x_nm, 6000000, 1);  // the formula's value is still reported
  SpotCurrents(0.0, -6.0, w);
  EXPECT_TRUE(ImpactFromCurrents(w, kHalfNm, kHalfNm).off_psd);
  SpotCurrents(4.4, 4.4, w);  // inside, near the corner
  p = ImpactFromCurrents(w, kHalfNm, kHalfNm);
  EXPECT_TRUE(p.valid);
  EXPECT_FALSE(p.off_psd);
  EXPECT_NEAR(p.x_nm, 4400000, 1);
  // The edge itself is on the PSD; one current unit beyond it is not.
  const int64_t edge[4] = {0, 1000, 0, 0};  // x = y = +L/2 exactly
  EXPECT_FALSE(ImpactFromCurrents(edge, kHalfNm, kHalfNm).off_psd);
  const int64_t beyond[4] = {-1, 1001, 0, 0};  // sum 1000, nx 1002
  p = ImpactFromCurrents(beyond, kHalfNm, kHalfNm);
  EXPECT_TRUE(p.off_psd);
  EXPECT_EQ(p.x_nm, 4509000);
  // On in x, off in y by 0.1 mm.
  SpotCurrents(4.4, 4.6, w);
  EXPECT_TRUE(ImpactFromCurrents(w, kHalfNm, kHalfNm).off_psd);
  // The test is on the ratio (eqs. (1)-(2) give x / (Lx/2)), so it holds
  // for any PSD length the config gives: the same currents on a 4 mm PSD.
  SpotCurrents(6.0, 0.0, w);
  p = ImpactFromCurrents(w, 2000000, 2000000);
  EXPECT_TRUE(p.off_psd);
  EXPECT_NEAR(p.x_nm, 2666667, 1);
}

TEST(ImpactFromCurrents, NonPositiveSumIsInvalidNotOffPsd) {
  const int64_t zero_sum[4] = {-(int64_t{1} << 60), int64_t{1} << 60, 5, -5};
  ImpactPoint p = ImpactFromCurrents(zero_sum, kHalfNm, kHalfNm);
  EXPECT_FALSE(p.valid);
  EXPECT_FALSE(p.off_psd);
  EXPECT_EQ(p.x_nm, 0);
  EXPECT_EQ(p.y_nm, 0);
  const int64_t negative_sum[4] = {-3, 1, 0, 1};
  EXPECT_FALSE(ImpactFromCurrents(negative_sum, kHalfNm, kHalfNm).valid);
}

// A near-zero positive sum under currents of up to 2^61 puts x at ~1e20 nm:
// it saturates to +-(2^31 - 1) with the sign kept, and nothing overflows
// (the gtest build runs UBSan-free, so the exact values are the check: a
// wrapped product would give a wrong sign or a small value).
TEST(ImpactFromCurrents, HugeRatioSaturatesWithoutOverflow) {
  const int64_t big = (int64_t{1} << 61) - 1;
  // nx = (X2 + Y1) - (X1 + Y2) = 4 big + 1 (2^63 - 3), ny = -1, sum = 1.
  const int64_t w1[4] = {-big, big, big + 1, -big};
  ImpactPoint p = ImpactFromCurrents(w1, kHalfNm, kHalfNm);
  EXPECT_TRUE(p.valid);
  EXPECT_TRUE(p.off_psd);
  EXPECT_EQ(p.x_nm, INT32_MAX);
  EXPECT_EQ(p.y_nm, -kHalfNm);
  const int64_t w2[4] = {big, -big, -big, big + 1};  // nx = -(2^63 - 3), ny = +1, sum 1
  p = ImpactFromCurrents(w2, kHalfNm, kHalfNm);
  EXPECT_TRUE(p.off_psd);
  EXPECT_EQ(p.x_nm, -INT32_MAX);
  EXPECT_EQ(p.y_nm, kHalfNm);
  // Just below the saturation bound on the largest PSD (1 m, h = 5e8 nm):
  // |x| = 5 h = 2.5e9 nm > 2^31 - 1, still saturated, not wrapped.
  const int64_t w3[4] = {0, 3, 2, 0};  // sum 5, nx 5: x = h, the edge
  p = ImpactFromCurrents(w3, 500000000, 500000000);
  EXPECT_FALSE(p.off_psd);
  EXPECT_EQ(p.x_nm, 500000000);
  const int64_t w4[4] = {-10, 8, 7, 0};  // sum 5, nx 25: x = 5 h
  p = ImpactFromCurrents(w4, 500000000, 500000000);
  EXPECT_TRUE(p.off_psd);
  EXPECT_EQ(p.x_nm, INT32_MAX);
  const int64_t w5[4] = {-2, 4, 3, 0};  // sum 5, nx 9: x = 1.8 h = 9e8 nm, representable
  p = ImpactFromCurrents(w5, 500000000, 500000000);
  EXPECT_TRUE(p.off_psd);
  EXPECT_EQ(p.x_nm, 900000000);
}

TEST(SaturatingScaledRatio, AroundTheBound) {
  // h = 1: bound = 2^31 * sum. n = bound -> 2^31 (clamped), n = bound + 1 -> saturated.
  const int64_t sum = (int64_t{1} << 31) - 1;
  const int64_t bound = (int64_t{INT32_MAX} + 1) * sum;
  EXPECT_EQ(SaturatingScaledRatio(bound, sum, 1), INT32_MAX);
  EXPECT_EQ(SaturatingScaledRatio(bound + 1, sum, 1), INT32_MAX);
  EXPECT_EQ(SaturatingScaledRatio(-bound, sum, 1), -INT32_MAX);
  EXPECT_EQ(SaturatingScaledRatio(INT64_MAX, 1, (1 << 30) - 1), INT32_MAX);
  EXPECT_EQ(SaturatingScaledRatio(-INT64_MAX, 1, (1 << 30) - 1), -INT32_MAX);
  EXPECT_EQ(SaturatingScaledRatio(int64_t{INT32_MAX - 1} * sum, sum, 1), INT32_MAX - 1);
  EXPECT_EQ(SaturatingScaledRatio(-7, 2, 3), -11);  // round half away from zero, -10.5
}

TEST(ImpactFromCurrents, ResolutionBetterThanOneHundredthMicron) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> pos(-4.5, 4.5);
  for (int i = 0; i < 20000; ++i) {
    const double x = pos(rng), y = pos(rng);
    double w[4];
    reference::CornerSplit(x, y, kLength, kLength, w);
    // Currents at a large scale (what a long window gives) and a small one.
    for (double scale : {double(int64_t{1} << 58), 1e6}) {
      int64_t wi[4];
      for (int c = 0; c < 4; ++c) wi[c] = static_cast<int64_t>(std::llround(w[c] * scale));
      const ImpactPoint p = ImpactFromCurrents(wi, kHalfNm, kHalfNm);
      const double tol_nm = scale > 1e9 ? 10.0 : 10.0 + 9e6 / scale;  // current rounding at small scale
      ASSERT_NEAR(p.x_nm, x * 1e6, tol_nm);
      ASSERT_NEAR(p.y_nm, y * 1e6, tol_nm);
    }
  }
}

// Full chain fixed vs double: a spot's four anode currents as tones in noise,
// the bank's I/Q -> impact point; the double DFT of the same samples -> the
// same estimator in double. They must agree within 0.01 um.
template <class Bank>
void CompareChainWithDouble(Estimator estimator) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> pos(-4.0, 4.0);
  const double fs = 1e6, f = 50000;
  const uint32_t n = 10000;
  for (int trial = 0; trial < 20; ++trial) {
    const double x = pos(rng), y = pos(rng);
    double w[4];
    reference::CornerSplit(x, y, kLength, kLength, w);
    test_support::SignalSpec s;
    test_support::Tone tone;
    tone.frequency_hz = f;
    tone.phase_rad = trial;
    for (int c = 0; c < 4; ++c) tone.amplitude[c] = 8000 * w[c];
    s.tones.assign(1, tone);  // not = {tone}: GCC 12 warns falsely (-Wnonnull) on that
    s.noise_rms = 20;
    s.seed = trial;
    for (double& d : s.dc) d = 3000;
    const auto frames = test_support::MakeSignal(s, n);
    auto bank = std::make_unique<Bank>(test_support::MakeBankConfig({f}, fs, n));
    const auto windows = test_support::RunBank(*bank, frames);
    ASSERT_EQ(windows.size(), 1u);
    const ImpactPoint p = ImpactFromIq(windows[0].emitter[0], estimator, kHalfNm, kHalfNm);
    std::complex<double> z[4];
    reference::DftAt(frames.data(), n, nco::WordFrequency(bank->config().emitter[0].frequency_word, fs), fs, 0, z);
    const reference::ImpactMm r = estimator == Estimator::kCoherent
                                      ? reference::CoherentImpact(z, kLength, kLength)
                                      : reference::MagnitudeImpact(z, kLength, kLength);
    ASSERT_TRUE(p.valid);
    EXPECT_NEAR(p.x_nm * 1e-6, r.x_mm, 1e-5) << "trial " << trial;  // 0.01 um
    EXPECT_NEAR(p.y_nm * 1e-6, r.y_mm, 1e-5) << "trial " << trial;
    // And the estimate is near the truth (noise 20 LSB on 8000: ~um level).
    EXPECT_NEAR(p.x_nm * 1e-6, x, 0.01);
    EXPECT_NEAR(p.y_nm * 1e-6, y, 0.01);
  }
}

TEST(ImpactChain, IqCoherentMatchesDouble) { CompareChainWithDouble<demod::IqDemodulatorBank>(Estimator::kCoherent); }
TEST(ImpactChain, IqMagnitudeMatchesDouble) { CompareChainWithDouble<demod::IqDemodulatorBank>(Estimator::kMagnitude); }
TEST(ImpactChain, GoertzelCoherentMatchesDouble) { CompareChainWithDouble<demod::GoertzelBank>(Estimator::kCoherent); }
TEST(ImpactChain, GoertzelMagnitudeMatchesDouble) { CompareChainWithDouble<demod::GoertzelBank>(Estimator::kMagnitude); }

}  // namespace
}  // namespace vlp::impact
