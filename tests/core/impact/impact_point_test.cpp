#include "vlp/impact/impact_point.h"

#include <gtest/gtest.h>

#include <complex>
#include <random>

#include "../demod/demod_test_util.h"
#include "../support/test_signal.h"
#include "vlp/demod/goertzel_bank.h"
#include "vlp/demod/iq_demodulator_bank.h"
#include "vlp/impact/snr_estimate.h"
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
    testing::SignalSpec s;
    testing::Tone tone;
    tone.frequency_hz = f;
    tone.phase_rad = trial;
    for (int c = 0; c < 4; ++c) tone.amplitude[c] = 8000 * w[c];
    s.tones.assign(1, tone);  // not = {tone}: GCC 12 warns falsely (-Wnonnull) on that
    s.noise_rms = 20;
    s.seed = trial;
    for (double& d : s.dc) d = 3000;
    const auto frames = testing::MakeSignal(s, n);
    auto bank = std::make_unique<Bank>(testing::MakeBankConfig({f}, fs, n));
    const auto windows = testing::RunBank(*bank, frames);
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

TEST(SnrEstimate, FollowsTheRequestedNoise) {
  // One tone of amplitude A per channel and white noise sigma per channel:
  // SNR = (4 A^2 / 2) / (4 sigma^2).
  const double fs = 1e6, f = 50000, a = 1000;
  // The residual estimate rests on the tone power being exact to ~1e-6; it
  // reads about 52 dB for a true 56 dB (docs/fixed-point.md), so the test
  // stays at or below 40 dB.
  for (double sigma : {10.0, 30.0, 100.0}) {
    testing::SignalSpec s;
    s.tones.assign(1, testing::UniformTone(f, a));
    s.noise_rms = sigma;
    for (double& d : s.dc) d = 500;
    demod::IqDemodulatorBank bank(testing::MakeBankConfig({f}, fs, 100000));
    const auto windows = testing::RunBank(bank, testing::MakeSignal(s, 100000));
    ASSERT_EQ(windows.size(), 1u);
    const double expected_db = 10 * std::log10((a * a / 2) / (sigma * sigma + 1.0 / 12));
    EXPECT_NEAR(SnrCentiDb(windows[0], 0) / 100.0, expected_db, 0.3) << sigma;
  }
}

}  // namespace
}  // namespace vlp::impact
