// Detection for the host's FFT method (host_window.h MeasureEmitter, as
// `vlp replay --method fft` flags rows): with a rectangular window the
// reported amplitude under the noise alone is Rayleigh with
// sigma_A^2 = 2 sigma^2 / N (docs/fixed-point.md, "Detection", G = 1/N).
// White noise alone crosses the threshold at the design P_fa within a factor
// 2 at 1e-3 and 1e-4; a tone of 8 sigma_A is detected in >= 99 % of the
// windows at the default 1e-6.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "support/gaussian_noise.h"
#include "vlp/dsp/fft_bank.h"
#include "vlp/impact/detection.h"

namespace vlp {
namespace {

constexpr double kFs = 1e6;
constexpr uint32_t kWindow = 1000;  // 1 kHz bins: every emitter on a bin
constexpr double kNoiseRms = 50;    // LSB per anode
const std::vector<double> kFrequencies = {50000, 60000, 70000, 80000, 90000, 100000, 110000, 120000};

double SigmaA() { return std::sqrt(2 * (kChannels * kNoiseRms * kNoiseRms) / kWindow); }

double Multiple(uint64_t pfa_units) { return impact::NoiseMultipleQ16(pfa_units) / 65536.0; }

struct Counts {
  uint64_t emitter_windows = 0;
  uint64_t detected = 0;
  double mean_square_amplitude = 0;
};

Counts RunFft(uint64_t pfa_units, uint64_t windows, double tone_amplitude, uint64_t seed) {
  dsp::HostBankConfig config;
  config.sample_rate_hz = kFs;
  config.window_samples = kWindow;
  for (size_t k = 0; k < kFrequencies.size(); ++k) config.emitters.push_back({static_cast<uint16_t>(k + 1), kFrequencies[k]});
  dsp::FftBank bank(config);
  test_support::Gaussian g(seed);
  Counts counts;
  double sum_sq = 0;
  std::vector<AdcFrame> frames(kWindow);
  std::vector<double> phase(kFrequencies.size());
  for (uint64_t w = 0; w < windows; ++w) {
    for (double& p : phase) p = 2 * M_PI * g.Next();
    for (uint32_t u = 0; u < kWindow; ++u) {
      const double t = static_cast<double>(w * kWindow + u) / kFs;
      double tone = 0;
      if (tone_amplitude > 0)
        for (size_t k = 0; k < kFrequencies.size(); ++k)
          tone += tone_amplitude / kChannels * std::cos(2 * M_PI * kFrequencies[k] * t + phase[k]);
      for (size_t c = 0; c < kChannels; ++c)
        frames[u].ch[c] = static_cast<int16_t>(std::nearbyint(tone + kNoiseRms * g.Next()));
    }
    bank.Process(frames.data(), frames.size(), [&](const dsp::HostWindow& hw) {
      for (size_t k = 0; k < hw.num_emitters; ++k) {
        const dsp::HostMeasurement m = dsp::MeasureEmitter(hw, k, 9.0, 9.0, Multiple(pfa_units));
        ++counts.emitter_windows;
        const double a = hw.emitter[k].amplitude;
        counts.detected += !(a < m.detection_threshold);
        sum_sq += a * a;
      }
    });
  }
  counts.mean_square_amplitude = sum_sq / counts.emitter_windows;
  return counts;
}

TEST(FftDetection, NoiseAmplitudeIsRayleighWithTheDocumentedSigma) {
  const Counts c = RunFft(impact::kPfaUnitsPerOne, 500, 0, 7);
  const double want = 2 * SigmaA() * SigmaA();
  EXPECT_NEAR(c.mean_square_amplitude / want, 1.0, 0.06) << c.mean_square_amplitude << " vs " << want;
  EXPECT_EQ(c.detected, c.emitter_windows);  // detection_pfa = 1: no test
}

// >= 25 / P_fa emitter-windows: a factor 2 is > 3 Poisson sigmas either way.
TEST(FftDetection, FalseAlarmRateIsTheDesignWithinAFactorTwo) {
  for (const uint64_t units : {uint64_t{1000000000000}, uint64_t{100000000000}}) {  // 1e-3, 1e-4
    const double pfa = units * 1e-15;
    const uint64_t windows = static_cast<uint64_t>(30 / pfa) / kFrequencies.size();
    const Counts c = RunFft(units, windows, 0, 11 + units);
    const double measured = static_cast<double>(c.detected) / c.emitter_windows;
    std::printf("fft P_fa design %g: measured %g (%llu of %llu emitter-windows)\n", pfa, measured,
                static_cast<unsigned long long>(c.detected), static_cast<unsigned long long>(c.emitter_windows));
    EXPECT_GE(c.emitter_windows * pfa, 25.0);
    EXPECT_GT(measured, pfa / 2);
    EXPECT_LT(measured, pfa * 2);
  }
}

TEST(FftDetection, ToneAtEightSigmaIsDetectedAtTheDefaultRate) {
  const Counts c = RunFft(impact::kDefaultPfaUnits, 500, 8 * SigmaA(), 5);
  const double pd = static_cast<double>(c.detected) / c.emitter_windows;
  std::printf("fft P_d at A = 8 sigma_A, P_fa 1e-6: %g\n", pd);
  EXPECT_GE(pd, 0.99) << c.detected << " of " << c.emitter_windows;
}

}  // namespace
}  // namespace vlp
