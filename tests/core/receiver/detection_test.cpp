// Detection at a stated false-alarm rate (impact/detection.h,
// docs/fixed-point.md "Detection"), through the real receiver path
// (Receiver<Bank>::Process on int16 frames): white Gaussian noise alone gives
// not_detected except at the design rate P_fa, within a factor 2 at 1e-3 and
// 1e-4; a tone of amplitude 8 sigma_A is detected in >= 99 % of the windows
// at the default 1e-6; a strong emitter's leakage does not make a dark
// emitter "detected" (the noise floor at 1e-3 of the tones' power).
#include "vlp/impact/detection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdint>
#include <memory>
#include <vector>

#include "support/demod_test_util.h"
#include "support/gaussian_noise.h"
#include "vlp/demod/goertzel_bank.h"
#include "vlp/demod/iq_demodulator_bank.h"
#include "vlp/demod/window_taper.h"
#include "vlp/receiver/receiver.h"

namespace vlp {
namespace {

constexpr double kFs = 1e6;
constexpr uint32_t kWindow = 1000;  // 1 kHz bins: the emitters sit on bins, no leakage between them
constexpr uint16_t kTaperPermille = 100;  // the schema's default
constexpr double kNoiseRms = 50;          // LSB per anode: far above the ADC's step, far below its rails
const std::vector<double> kFrequencies = {50000, 60000, 70000, 80000, 90000, 100000, 110000, 120000};

// G = sum w^2 / (sum w)^2 of a full window, from the taper's own weights.
double TaperGain() {
  const demod::WindowTaper taper(kWindow, kTaperPermille);
  double s1 = 0, s2 = 0;
  for (uint32_t p = 0; p < kWindow; ++p) {
    const double w = taper.WeightQ15(p) / 32768.0;
    s1 += w;
    s2 += w * w;
  }
  return s2 / (s1 * s1);
}

// sigma_A of the summed amplitude under the noise alone (the model under test).
double SigmaA() { return std::sqrt(2 * (kChannels * kNoiseRms * kNoiseRms) * TaperGain()); }

ReceiverConfig Config(uint64_t pfa_units) {
  ReceiverConfig cfg;
  cfg.bank = test_support::MakeBankConfig(kFrequencies, kFs, kWindow);
  cfg.bank.taper_permille = kTaperPermille;
  cfg.detection_multiple_q16 = impact::NoiseMultipleQ16(pfa_units);
  return cfg;
}

struct Counts {
  uint64_t emitter_windows = 0;
  uint64_t not_detected = 0;
  double mean_square_amplitude = 0;  // LSB^2, over all emitter-windows
};

// `windows` windows of white noise (plus, if tone_amplitude > 0, a tone of
// that summed amplitude on every emitter, equal on the four anodes, a new
// phase each window) through Receiver<Bank>.
template <class Bank>
Counts Run(uint64_t pfa_units, uint64_t windows, double tone_amplitude, uint64_t seed) {
  auto rx = std::make_unique<Receiver<Bank>>(Config(pfa_units));
  test_support::Gaussian g(seed);
  Counts counts;
  double sum_sq = 0;
  constexpr uint64_t kBatch = 64;
  std::vector<AdcFrame> frames(kBatch * kWindow);
  std::vector<double> phase(kFrequencies.size());
  for (uint64_t done = 0; done < windows; done += kBatch) {
    const uint64_t batch = windows - done < kBatch ? windows - done : kBatch;
    for (uint64_t w = 0; w < batch; ++w) {
      for (double& p : phase) p = 2 * M_PI * g.Next();
      for (uint32_t u = 0; u < kWindow; ++u) {
        const uint64_t t = (done + w) * kWindow + u;
        double tone = 0;
        if (tone_amplitude > 0) {
          for (size_t k = 0; k < kFrequencies.size(); ++k)
            tone += tone_amplitude / kChannels * std::cos(2 * M_PI * kFrequencies[k] * (t / kFs) + phase[k]);
        }
        AdcFrame& f = frames[w * kWindow + u];
        for (size_t c = 0; c < kChannels; ++c) f.ch[c] = static_cast<int16_t>(std::nearbyint(tone + kNoiseRms * g.Next()));
      }
    }
    rx->Process(frames.data(), batch * kWindow, [&](const Measurement& m) {
      for (size_t k = 0; k < m.num_emitters; ++k) {
        ++counts.emitter_windows;
        if (m.emitter[k].flags & kFlagNotDetected) ++counts.not_detected;
        const double a = m.emitter[k].amplitude_q8 / 256.0;
        sum_sq += a * a;
      }
    });
  }
  counts.mean_square_amplitude = sum_sq / counts.emitter_windows;
  return counts;
}

TEST(Detection, NoiseMultipleIsMinusTwoLnPfaInQ16) {
  for (uint64_t units : {uint64_t{1}, uint64_t{1000}, uint64_t{1000000000}, uint64_t{100000000000},
                         uint64_t{1000000000000}, uint64_t{999999999999999}}) {
    const double want = -2 * std::log(units * 1e-15) * 65536;
    EXPECT_NEAR(impact::NoiseMultipleQ16(units), want, 0.5 + 1e-9 * want) << units;
  }
  EXPECT_EQ(impact::NoiseMultipleQ16(impact::kPfaUnitsPerOne), 0u);  // P_fa = 1: off
  static_assert(impact::NoiseMultipleQ16(1) < (1u << 23), "the Q16 headroom stated in detection.h");
}

template <class Bank>
class DetectionTest : public ::testing::Test {};
using Banks = ::testing::Types<demod::IqDemodulatorBank, demod::GoertzelBank>;
TYPED_TEST_SUITE(DetectionTest, Banks);

// The model's constant: under the noise alone E[A^2] = 2 sigma_A^2.
TYPED_TEST(DetectionTest, NoiseAmplitudeIsRayleighWithTheDocumentedSigma) {
  const Counts c = Run<TypeParam>(impact::kPfaUnitsPerOne, 500, 0, 7);
  const double want = 2 * SigmaA() * SigmaA();
  // 4000 exponential samples: 1.6 % standard error.
  EXPECT_NEAR(c.mean_square_amplitude / want, 1.0, 0.06) << c.mean_square_amplitude << " vs " << want;
  EXPECT_EQ(c.not_detected, 0u);  // detection_pfa = 1: the test is off
}

// >= 25 / P_fa emitter-windows (expected >= 30 false alarms: a factor 2 is
// > 3 Poisson sigmas either way).
TYPED_TEST(DetectionTest, FalseAlarmRateIsTheDesignWithinAFactorTwo) {
  for (const uint64_t units : {uint64_t{1000000000000}, uint64_t{100000000000}}) {  // 1e-3, 1e-4
    const double pfa = units * 1e-15;
    const uint64_t windows = static_cast<uint64_t>(30 / pfa) / kFrequencies.size();
    const Counts c = Run<TypeParam>(units, windows, 0, 11 + units);
    const double measured = static_cast<double>(c.emitter_windows - c.not_detected) / c.emitter_windows;
    std::printf("P_fa design %g: measured %g (%llu of %llu emitter-windows)\n", pfa, measured,
                static_cast<unsigned long long>(c.emitter_windows - c.not_detected),
                static_cast<unsigned long long>(c.emitter_windows));
    EXPECT_GE(c.emitter_windows * pfa, 25.0);
    EXPECT_GT(measured, pfa / 2) << "design " << pfa << ", " << c.emitter_windows << " emitter-windows";
    EXPECT_LT(measured, pfa * 2) << "design " << pfa << ", " << c.emitter_windows << " emitter-windows";
  }
}

// docs/fixed-point.md: P_d >= 0.99 at A = 8 sigma_A for the default P_fa = 1e-6
// (the Rician tail: P_d ~ 0.997).
TYPED_TEST(DetectionTest, ToneAtEightSigmaIsDetectedAtTheDefaultRate) {
  const Counts c = Run<TypeParam>(impact::kDefaultPfaUnits, 500, 8 * SigmaA(), 5);
  const double pd = 1.0 - static_cast<double>(c.not_detected) / c.emitter_windows;
  std::printf("P_d at A = 8 sigma_A, P_fa 1e-6: %g (%llu emitter-windows)\n", pd,
              static_cast<unsigned long long>(c.emitter_windows));
  EXPECT_GE(pd, 0.99) << c.not_detected << " of " << c.emitter_windows;
}

// A strong clean tone (no noise: the residual is the ADC's step) and a
// configured dark emitter: the tone's leakage into the dark emitter is far
// above the quantisation noise's threshold, but below the floor at 1e-3 of
// the tones' power, so the dark emitter stays not_detected.
TYPED_TEST(DetectionTest, StrongEmitterLeakageIsNotADetection) {
  ReceiverConfig cfg = Config(impact::kDefaultPfaUnits);
  cfg.bank = test_support::MakeBankConfig({50000.4, 60000}, kFs, kWindow);  // 0.0004 bins off: leaks
  cfg.bank.taper_permille = 0;
  auto rx = std::make_unique<Receiver<TypeParam>>(cfg);
  std::vector<AdcFrame> frames(8 * kWindow);
  for (size_t t = 0; t < frames.size(); ++t)
    for (size_t c = 0; c < kChannels; ++c)
      frames[t].ch[c] = static_cast<int16_t>(std::nearbyint(8000 * std::cos(2 * M_PI * 50000.4 * (t / kFs) + 0.3)));
  size_t windows = 0;
  rx->Process(frames.data(), frames.size(), [&](const Measurement& m) {
    ++windows;
    EXPECT_EQ(m.emitter[0].flags & kFlagNotDetected, 0) << m.window_index;
    EXPECT_EQ(m.emitter[1].flags & kFlagNotDetected, kFlagNotDetected) << m.window_index;
    // Without the floor the threshold would be the quantisation noise's
    // (4/12 LSB^2): the leakage is far above it, so the floor is what holds.
    const double quantisation_threshold = std::sqrt(2 * (4 / 12.0) / kWindow * -2 * std::log(1e-6));
    EXPECT_GT(m.emitter[1].amplitude_q8 / 256.0, 3 * quantisation_threshold) << m.window_index;
  });
  EXPECT_EQ(windows, 8u);
}

}  // namespace
}  // namespace vlp
