// The window's noise estimate (impact/snr_estimate.h): the taper-weighted
// variance, the tones and the halves' step out, against double references.
#include "vlp/impact/snr_estimate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "support/demod_test_util.h"
#include "support/test_signal.h"
#include "vlp/demod/goertzel_bank.h"
#include "vlp/demod/iq_demodulator_bank.h"
#include "vlp/demod/window_taper.h"

namespace vlp::impact {
namespace {

constexpr double kFs = 1e6;

demod::BankConfig TaperedConfig(const std::vector<double>& f, uint32_t n) {
  demod::BankConfig c = test_support::MakeBankConfig(f, kFs, n);
  c.taper_permille = 100;  // receiver.toml's default
  return c;
}

test_support::SignalSpec ToneInNoise(double amplitude, double sigma, uint64_t seed) {
  test_support::SignalSpec s;
  s.tones.assign(1, test_support::UniformTone(50000, amplitude));
  s.noise_rms = sigma;
  s.seed = seed;
  for (double& d : s.dc) d = 500;
  return s;
}

TEST(SnrEstimate, FollowsTheRequestedNoise) {
  // One tone of amplitude A per channel and white noise sigma per channel:
  // SNR = (4 A^2 / 2) / (4 sigma^2), 17 to 37 dB. Above ~40 dB the tone
  // power's own error (~3e-6 of it, the NCO's tables) dominates the
  // residual (docs/fixed-point.md).
  const double a = 1000;
  for (double sigma : {10.0, 30.0, 100.0}) {
    demod::IqDemodulatorBank bank(TaperedConfig({50000}, 100000));
    const auto windows = test_support::RunBank(bank, test_support::MakeSignal(ToneInNoise(a, sigma, 1), 100000));
    ASSERT_EQ(windows.size(), 1u);
    const double expected_db = 10 * std::log10((a * a / 2) / (sigma * sigma + 1.0 / 12));
    EXPECT_NEAR(SnrCentiDb(windows[0], 0) / 100.0, expected_db, 0.3) << sigma;
  }
}

// The unweighted variance shares only part of its noise with the weighted
// tone sums: the difference grows with the tone; weighted, what is left is
// the noise's own chi^2 scatter (sqrt(2 / (4 N)) = 1.6 % for N = 2000).
TEST(SnrEstimate, ScatterIsTheNoisesOwnBesideAStrongTone) {
  const double sigma = 40;  // 37 dB
  const auto frames = test_support::MakeSignal(ToneInNoise(4000, sigma, 2), 100 * 2000);
  demod::IqDemodulatorBank bank(TaperedConfig({50000}, 2000));
  double sum = 0, sum_sq = 0, unweighted_sq = 0;
  const auto windows = test_support::RunBank(bank, frames);
  ASSERT_EQ(windows.size(), 100u);
  const double truth = 4 * (sigma * sigma + 1.0 / 12);
  for (const auto& r : windows) {
    const WindowNoise w = EstimateWindowNoise(r);
    sum += w.noise;
    sum_sq += w.noise * w.noise;
    // The unweighted residual of the same window, for comparison.
    double variance = 0;
    for (const auto& s : r.stats) {
      const double mean = double(s.sum) / r.window_samples;
      variance += double(s.sum_sq) / r.window_samples - mean * mean;
    }
    const double d = variance - w.tones - truth;
    unweighted_sq += d * d;
  }
  const double mean = sum / 100, spread = std::sqrt(sum_sq / 100 - mean * mean);
  std::printf("noise over the truth: %.3f +- %.3f weighted, +- %.3f unweighted\n", mean / truth, spread / truth,
              std::sqrt(unweighted_sq / 100) / truth);
  EXPECT_NEAR(mean, truth, 0.03 * truth);
  EXPECT_LT(spread, 0.03 * truth);
  EXPECT_GT(std::sqrt(unweighted_sq / 100), 0.15 * truth);  // what the weighting removes
}

// The halves' step against its definition in double: the tone fitted by the
// bank's own Z taken out of every sample, then W1 W2 / W^2 (m1 - m2)^2 of
// the weighted halves.
template <class Bank>
void CompareStepWithDouble() {
  const uint32_t n = 2000;
  test_support::SignalSpec s = ToneInNoise(3000, 5, 3);
  s.tones.push_back(test_support::UniformTone(70000, 2000));
  for (double& f : s.flicker_amplitude) f = 60;
  const uint64_t first = 7 * n;
  const auto frames = test_support::MakeSignal(s, n, first);
  Bank bank(TaperedConfig({50000, 70000}, n));
  bank.Skip(first, [](const demod::WindowResult&) {});
  const auto windows = test_support::RunBank(bank, frames, 333);
  ASSERT_EQ(windows.size(), 1u);
  const demod::WindowResult& r = windows[0];
  ASSERT_EQ(r.first_sample, first);
  const demod::WindowTaper taper(n, 100);
  const double inv_norm = 1.0 / (r.weight_sum() * r.reference_scale);
  double w1 = 0, w2 = 0;
  for (uint32_t u = 0; u < n; ++u) (u < n / 2 ? w1 : w2) += taper.WeightQ15(u) / 32768.0;
  double expected = 0;
  for (size_t c = 0; c < kChannels; ++c) {
    double s1 = 0, s2 = 0;
    for (uint32_t u = 0; u < n; ++u) {
      double x = frames[u].ch[c];
      for (size_t k = 0; k < r.num_emitters; ++k) {
        const double omega = 2 * M_PI * r.emitter[k].frequency_word / 4294967296.0;
        const double phase = std::fmod(omega * double(first + u), 2 * M_PI);
        x -= 2 * inv_norm * (r.emitter[k].channel[c].i * std::cos(phase) - r.emitter[k].channel[c].q * std::sin(phase));
      }
      (u < n / 2 ? s1 : s2) += taper.WeightQ15(u) / 32768.0 * x;
    }
    const double step = s1 / w1 - s2 / w2;
    expected += w1 * w2 / ((w1 + w2) * (w1 + w2)) * step * step;
  }
  const double got = SlowDriftPower(ToneFreeHalfMeans(r, inv_norm));
  EXPECT_GT(expected, 100.0);  // the flicker's step is there to be found
  EXPECT_NEAR(got, expected, 1e-4 * expected);  // single precision
}

TEST(SnrEstimate, HalvesStepMatchesDoubleIq) { CompareStepWithDouble<demod::IqDemodulatorBank>(); }
TEST(SnrEstimate, HalvesStepMatchesDoubleGoertzel) { CompareStepWithDouble<demod::GoertzelBank>(); }

// Ambient flicker (100 Hz, a fifth of a period per 2 ms window) is not the
// tones' noise: the step takes out 3/4 of a slope's power (here the slope
// adds 24 % to the noise, the estimate keeps 7 %).
TEST(SnrEstimate, SlowDriftIsNotCountedAsNoise) {
  const double sigma = 10;
  test_support::SignalSpec s = ToneInNoise(1000, sigma, 4);
  for (double& f : s.flicker_amplitude) f = 2 * sigma;
  const auto frames = test_support::MakeSignal(s, 100 * 2000);
  demod::IqDemodulatorBank bank(TaperedConfig({50000}, 2000));
  const auto windows = test_support::RunBank(bank, frames);
  double with_step = 0, without = 0;
  for (const auto& r : windows) {
    const WindowNoise w = EstimateWindowNoise(r);
    with_step += w.noise;
    without += w.residual + w.drift;
  }
  const double truth = 100 * 4 * (sigma * sigma + 1.0 / 12);
  std::printf("noise over the truth: %.3f with the step, %.3f without\n", with_step / truth, without / truth);
  EXPECT_GT(without, 1.2 * truth);
  EXPECT_GT(with_step, 0.98 * truth);
  EXPECT_LT(with_step - truth, 0.35 * (without - truth));
}

TEST(SnrEstimate, Int64ToFloatIsWithinItsBound) {
  std::mt19937_64 rng(6);
  std::vector<int64_t> values = {0, 1, -1, (int64_t{1} << 22) - 1, int64_t{1} << 44, -(int64_t{1} << 62),
                                 INT64_MAX, INT64_MIN + 1};
  for (int i = 0; i < 10000; ++i) values.push_back(static_cast<int64_t>(rng()) >> (rng() % 63));
  for (int64_t v : values) {
    const double exact = static_cast<double>(v);
    EXPECT_LE(std::abs(Int64ToFloat(v) - exact), std::abs(exact) * 0x1p-23) << v;
  }
}

TEST(SnrEstimate, NoHalvesWhenSamplesAreMissing) {
  const auto frames = test_support::MakeSignal(ToneInNoise(1000, 10, 5), 2000);
  demod::IqDemodulatorBank bank(TaperedConfig({50000}, 2000));
  std::vector<demod::WindowResult> out;
  auto sink = [&](const demod::WindowResult& r) { out.push_back(r); };
  bank.Process(frames.data(), 500, sink);
  bank.Skip(10, sink);
  bank.Process(frames.data() + 510, 1490, sink);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_FALSE(HasHalves(out[0]));
  EXPECT_EQ(EstimateWindowNoise(out[0]).drift, 0.0);
}

}  // namespace
}  // namespace vlp::impact
