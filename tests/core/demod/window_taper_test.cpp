#include "vlp/demod/window_taper.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

#include "support/test_signal.h"
#include "support/demod_test_util.h"
#include "vlp/demod/goertzel_bank.h"
#include "vlp/demod/iq_demodulator_bank.h"

namespace vlp::demod {
namespace {

TEST(WindowTaper, RaisedCosineWeights) {
  const WindowTaper taper(10000, 100);  // 10 %: 500 samples at each end
  ASSERT_EQ(taper.taper_samples(), 500u);
  for (uint32_t p = 0; p < 10000; ++p) {
    const int32_t w = taper.WeightQ15(p);
    if (p >= 500 && p < 9500) {
      ASSERT_EQ(w, WindowTaper::kUnitWeightQ15) << p;
      continue;
    }
    const double q = p < 500 ? p : 9999 - p;
    const double expected = 32767 * 0.5 * (1 - std::cos(M_PI * (q + 0.5) / 500));
    ASSERT_NEAR(w, expected, 1.0) << p;
    ASSERT_EQ(w, taper.WeightQ15(9999 - p));  // symmetric
  }
  EXPECT_EQ(taper.next_boundary(0), 500u);
  EXPECT_EQ(taper.next_boundary(500), 9500u);
  EXPECT_EQ(taper.next_boundary(9500), 10000u);
  EXPECT_EQ(WindowTaper(1000, 0).next_boundary(0), 1000u);
  EXPECT_FALSE(WindowTaper(1000, 0).tapered(0));
}

// Weighted DFT in double: sum w_p x[t] e^{-j w t}, w the same Q15 weights.
void WeightedDft(const std::vector<AdcFrame>& frames, uint32_t n, double f, double fs,
                 const WindowTaper& taper, std::complex<double> out[kChannels], double* weight_sum) {
  const double w = 2 * M_PI * f / fs;
  *weight_sum = 0;
  for (size_t c = 0; c < kChannels; ++c) out[c] = 0;
  for (uint32_t t = 0; t < n; ++t) {
    const double weight = taper.WeightQ15(t) / 32768.0;
    *weight_sum += weight;
    const std::complex<double> e = std::polar(1.0, -w * t);
    for (size_t c = 0; c < kChannels; ++c) out[c] += weight * double(frames[t].ch[c]) * e;
  }
}

template <class Bank>
class TaperedBankTest : public ::testing::Test {};
using Banks = ::testing::Types<IqDemodulatorBank, GoertzelBank>;
TYPED_TEST_SUITE(TaperedBankTest, Banks);

TYPED_TEST(TaperedBankTest, MatchesWeightedDoubleReference) {
  const double fs = 1e6, f = 50000;
  const uint32_t n = 10000;
  test_support::SignalSpec s;
  s.tones = {test_support::UniformTone(f, 1000, 0.7)};
  s.noise_rms = 3;
  const auto frames = test_support::MakeSignal(s, n);
  auto config = test_support::MakeBankConfig({f}, fs, n);
  config.taper_permille = 100;
  auto bank = std::make_unique<TypeParam>(config);
  const auto windows = test_support::RunBank(*bank, frames, 333);
  ASSERT_EQ(windows.size(), 1u);
  std::complex<double> ref[kChannels];
  double weight_sum = 0;
  WeightedDft(frames, n, nco::WordFrequency(config.emitter[0].frequency_word, fs), fs,
              WindowTaper(n, 100), ref, &weight_sum);
  EXPECT_NEAR(windows[0].weight_sum(), weight_sum, 1e-6);
  for (size_t c = 0; c < kChannels; ++c) {
    const auto& z = windows[0].emitter[0].channel[c];
    const std::complex<double> ours(double(z.i), double(z.q));
    EXPECT_LT(std::abs(ours / double(windows[0].reference_scale) - ref[c]) / std::abs(ref[c]), 1e-4);
    EXPECT_NEAR(windows[0].emitter[0].amplitude_q8[c] / 256.0, 1000, 0.5);
  }
}

// The reason for the taper: +-50 ppm clocks leak a neighbour at about -79 dB
// through a rectangular window; a 10 % taper pushes that below -110 dB.
TYPED_TEST(TaperedBankTest, TaperRemovesOffBinNeighbourLeakage) {
  const double fs = 1e6;
  const uint32_t n = 10000;
  for (double ppm : {-50.0, 50.0}) {
    test_support::SignalSpec s;
    s.tones = {test_support::UniformTone(50000 * (1 + ppm * 1e-6), 20000)};
    auto config = test_support::MakeBankConfig({50000, 70000}, fs, n);
    config.taper_permille = 100;
    auto bank = std::make_unique<TypeParam>(config);
    const auto windows = test_support::RunBank(*bank, test_support::MakeSignal(s, 3 * n));
    double worst = -300;
    for (const WindowResult& w : windows) {
      const double main = test_support::AmplitudeOf(w.emitter[0].channel[0], 1, 1);
      const double leak = test_support::AmplitudeOf(w.emitter[1].channel[0], 1, 1);
      worst = std::max(worst, 20 * std::log10(leak / main + 1e-30));
    }
    std::printf("taper 10%%, clock %+.0f ppm: neighbour leakage %.1f dB\n", ppm, worst);
    EXPECT_LT(worst, -110.0);
  }
}

}  // namespace
}  // namespace vlp::demod
