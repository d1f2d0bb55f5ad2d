// The interference test (impact/interference.h, docs/fixed-point.md
// "Interference") through the real receiver path (Receiver<Bank>::Process on
// int16 frames): its F quantiles and leakage tables against their
// definitions; white noise alone flags at the design rate (within a factor 2
// at 1e-3); a second tone 1.6 bins from an emitter is flagged in every
// window, the other emitters never; strong and weak emitters off their bins
// (clock offsets) under ambient flicker are never flagged.
#include "vlp/impact/interference.h"

#include <gtest/gtest.h>

#include <complex>
#include <cstdio>
#include <vector>

#include "support/demod_test_util.h"
#include "support/test_signal.h"
#include "vlp/demod/goertzel_bank.h"
#include "vlp/demod/iq_demodulator_bank.h"
#include "vlp/receiver/receiver.h"

namespace vlp {
namespace {

constexpr double kFs = 1e6;

ReceiverConfig Config(const std::vector<double>& frequencies, uint32_t window, uint64_t pfa_units) {
  ReceiverConfig cfg;
  cfg.bank = test_support::MakeBankConfig(frequencies, kFs, window);
  cfg.bank.taper_permille = 100;
  cfg.detection_multiple_q16 = impact::NoiseMultipleQ16(pfa_units);
  return cfg;
}

// A tone whose four anode amplitudes split `amplitude` like a spot at (u, v)
// of the PSD's half lengths (eqs. 1-2: X2 + Y1 - X1 - Y2 ~ u, ...).
test_support::Tone Spot(double f, double amplitude, double u, double v, double phase) {
  test_support::Tone t;
  t.frequency_hz = f;
  t.phase_rad = phase;
  const double w[4] = {(1 - u) * (1 - v), (1 + u) * (1 + v), (1 + u) * (1 - v), (1 - u) * (1 + v)};
  for (int c = 0; c < 4; ++c) t.amplitude[c] = amplitude * w[c] / 4;
  return t;
}

template <class Bank>
std::vector<Measurement> RunReceiver(const ReceiverConfig& cfg, const std::vector<AdcFrame>& frames) {
  auto receiver = std::make_unique<Receiver<Bank>>(cfg);
  std::vector<Measurement> out;
  receiver->Process(frames.data(), frames.size(), [&](const Measurement& m) { out.push_back(m); });
  return out;
}

TEST(InterferenceTables, FQuantilesMatchTheFTable) {
  // F(6, 6)_0.001 = 20.03, F(6, 12)_0.001 = 8.38, F(6, 18)_0.001 = 6.35.
  const ReceiverConfig cfg = Config({50000, 60000, 70000, 80000}, 1000, 1000000000000ull);
  const impact::InterferenceTables t = impact::ComputeInterferenceTables(cfg.bank, cfg.detection_multiple_q16);
  ASSERT_TRUE(t.enabled);
  EXPECT_NEAR(t.f_critical[1], 20.03, 0.02);
  EXPECT_NEAR(t.f_critical[2], 8.38, 0.01);
  EXPECT_NEAR(t.f_critical[3], 6.35, 0.01);
  EXPECT_FALSE(impact::ComputeInterferenceTables(cfg.bank, 0).enabled);  // detection off: test off
}

TEST(InterferenceTables, HalfSumsMatchTheirDefinition) {
  for (uint16_t taper : {0, 100, 250}) {
    ReceiverConfig cfg = Config({50000, 61000, 90000}, 999, impact::kDefaultPfaUnits);
    cfg.bank.taper_permille = taper;
    const impact::InterferenceTables t = impact::ComputeInterferenceTables(cfg.bank, cfg.detection_multiple_q16);
    const demod::WindowTaper w(999, taper);
    for (size_t k = 0; k < 3; ++k)
      for (size_t m = 0; m < 3; ++m) {
        const uint32_t word = (m == k ? 0u : cfg.bank.emitter[m].frequency_word) - cfg.bank.emitter[k].frequency_word;
        std::complex<double> first, second;
        for (uint32_t u = 0; u < 999; ++u) {
          const std::complex<double> e = std::polar(w.WeightQ15(u) / 32768.0, 2 * M_PI * (word / 4294967296.0) * u);
          (u < 999 / 2 ? first : second) += e;
        }
        const impact::ComplexF a = m == k ? t.mean1[k] : t.diff1[k][m];
        const impact::ComplexF b = m == k ? t.mean2[k] : t.diff2[k][m];
        // Single precision, the phasors by their step: 1e-5 of the half's length.
        EXPECT_NEAR(a.re, first.real(), 5e-3) << taper << " " << k << " " << m;
        EXPECT_NEAR(a.im, first.imag(), 5e-3) << taper << " " << k << " " << m;
        EXPECT_NEAR(b.re, second.real(), 5e-3) << taper << " " << k << " " << m;
        EXPECT_NEAR(b.im, second.imag(), 5e-3) << taper << " " << k << " " << m;
      }
  }
}

// Under white noise the halves' disagreement of one emitter over its peers'
// mean is F(6, 6K'): at a per-half SNR far too low for the 1 % floor to
// matter the flags come at the design rate.
template <class Bank>
void FalseAlarmRate() {
  const std::vector<double> f = {50000, 70000, 90000};
  const uint32_t n = 256, windows = 12000;
  test_support::SignalSpec s;
  s.tones = {Spot(f[0], 60, 0.3, -0.2, 0.1), Spot(f[1], 60, -0.5, 0.1, 1.0), Spot(f[2], 60, 0.05, 0.6, 2.0)};
  s.noise_rms = 20;
  s.seed = 7;
  for (double& d : s.dc) d = 800;
  const auto frames = test_support::MakeSignal(s, size_t{n} * windows);
  const double design = 1e-3;
  const auto ms = RunReceiver<Bank>(Config(f, n, 1000000000000ull), frames);
  uint64_t tested = 0, flagged = 0;
  for (const Measurement& m : ms)
    for (size_t k = 0; k < 3; ++k) {
      if (m.emitter[k].flags & kFlagNotDetected) continue;
      ++tested;
      flagged += (m.emitter[k].flags & kFlagInterference) != 0;
    }
  const double rate = double(flagged) / tested;
  std::printf("interference P_fa: %llu of %llu emitter-windows = %.2e (design %.0e)\n",
              static_cast<unsigned long long>(flagged), static_cast<unsigned long long>(tested), rate, design);
  EXPECT_GT(tested, 30000u);
  EXPECT_GT(rate, design / 2);
  EXPECT_LT(rate, design * 2);
}

TEST(Interference, FalseAlarmRateIq) { FalseAlarmRate<demod::IqDemodulatorBank>(); }
TEST(Interference, FalseAlarmRateGoertzel) { FalseAlarmRate<demod::GoertzelBank>(); }

// A foreign tone 1.6 bins above emitter 3, a third of its amplitude, its
// spot elsewhere: emitter 3 is flagged in every window, 1 and 2 never.
template <class Bank>
void SecondToneIsFlagged() {
  const std::vector<double> f = {50000, 70000, 90000};
  const uint32_t n = 2000, windows = 200;
  test_support::SignalSpec s;
  s.tones = {Spot(f[0], 6000, 0.3, -0.2, 0.1), Spot(f[1], 6000, -0.5, 0.1, 1.0), Spot(f[2], 6000, -0.4, -0.15, 2.0),
             Spot(90800, 2000, 0.2, -0.15, 0.4)};
  s.noise_rms = 30;
  for (double& d : s.dc) d = 3000;
  const auto ms = RunReceiver<Bank>(Config(f, n, impact::kDefaultPfaUnits), test_support::MakeSignal(s, size_t{n} * windows));
  ASSERT_EQ(ms.size(), windows);
  for (const Measurement& m : ms) {
    EXPECT_EQ(m.emitter[0].flags, 0) << m.window_index;
    EXPECT_EQ(m.emitter[1].flags, 0) << m.window_index;
    EXPECT_EQ(m.emitter[2].flags, kFlagInterference) << m.window_index;
  }
}

TEST(Interference, SecondToneIsFlaggedIq) { SecondToneIsFlagged<demod::IqDemodulatorBank>(); }
TEST(Interference, SecondToneIsFlaggedGoertzel) { SecondToneIsFlagged<demod::GoertzelBank>(); }

// What is not interference: emitters 40 dB apart, their clocks 40 ppm off
// the configured frequencies, a strong DC with 100 Hz flicker, the light
// changing within the window (motion, occlusion) as a common factor.
TEST(Interference, CleanEmittersOffTheirBinsAreNotFlagged) {
  const std::vector<double> f = {50000, 60000, 70000, 80000};
  const uint32_t n = 2000, windows = 400;
  test_support::SignalSpec s;
  s.tones = {Spot(f[0] * (1 + 40e-6), 20000, 0.3, -0.2, 0.1), Spot(f[1] * (1 - 40e-6), 200, -0.5, 0.1, 1.0),
             Spot(f[2] * (1 + 25e-6), 8000, 0.05, 0.6, 2.0), Spot(f[3], 2000, -0.7, -0.7, 3.0)};
  s.noise_rms = 5;
  for (double& d : s.dc) d = 4000;
  for (double& a : s.flicker_amplitude) a = 400;
  const auto frames = test_support::MakeSignal(s, size_t{n} * windows);
  for (const auto& ms : {RunReceiver<demod::IqDemodulatorBank>(Config(f, n, impact::kDefaultPfaUnits), frames),
                         RunReceiver<demod::GoertzelBank>(Config(f, n, impact::kDefaultPfaUnits), frames)})
    for (const Measurement& m : ms)
      for (size_t k = 0; k < f.size(); ++k) EXPECT_EQ(m.emitter[k].flags, 0) << m.window_index << " " << k;
}

TEST(Interference, OffSwitch) {
  const std::vector<double> f = {50000, 70000, 90000};
  test_support::SignalSpec s;
  s.tones = {Spot(f[0], 6000, 0.3, -0.2, 0.1), Spot(f[1], 6000, -0.5, 0.1, 1.0), Spot(f[2], 6000, -0.4, -0.15, 2.0),
             Spot(90800, 2000, 0.2, -0.15, 0.4)};
  s.noise_rms = 30;
  ReceiverConfig cfg = Config(f, 2000, impact::kDefaultPfaUnits);
  cfg.interference_test = false;
  for (const Measurement& m : RunReceiver<demod::IqDemodulatorBank>(cfg, test_support::MakeSignal(s, 2000 * 20)))
    EXPECT_EQ(m.emitter[2].flags & kFlagInterference, 0);
}

}  // namespace
}  // namespace vlp
