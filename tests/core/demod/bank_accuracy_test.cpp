// Both banks against the double-precision DFT of the same samples, and the
// behaviour the receiver relies on: selectivity, DC and flicker rejection,
// clock offsets, headroom at full scale.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <cstring>

#include "support/test_signal.h"
#include "support/demod_test_util.h"
#include "vlp/demod/goertzel_bank.h"
#include "vlp/demod/iq_demodulator_bank.h"
#include "vlp/reference/dft_reference.h"

namespace vlp::demod {
namespace {

using test_support::AmplitudeOf;
using test_support::MakeBankConfig;
using test_support::MakeSignal;
using test_support::RunBank;
using test_support::SignalSpec;
using test_support::UniformTone;

template <class Bank>
class BankTest : public ::testing::Test {};
using Banks = ::testing::Types<IqDemodulatorBank, GoertzelBank>;
TYPED_TEST_SUITE(BankTest, Banks);

// Relative error of the bank's |Z| against the double DFT, per channel.
template <class Bank>
double WorstRelativeError(const std::vector<AdcFrame>& frames, double f, double fs, uint32_t n) {
  auto bank = std::make_unique<Bank>(MakeBankConfig({f}, fs, n));
  const auto windows = RunBank(*bank, frames, 777);  // blocks that do not align with windows
  double worst = 0;
  for (const WindowResult& w : windows) {
    std::complex<double> ref[kChannels];
    reference::DftAt(frames.data() + w.first_sample, n, f, fs, w.first_sample, ref);
    for (size_t c = 0; c < kChannels; ++c) {
      const double ours = AmplitudeOf(w.emitter[0].channel[c], n, w.reference_scale);
      const double expected = reference::AmplitudeFromDft(ref[c], n);
      worst = std::max(worst, std::abs(ours - expected) / expected);
      // The phase is comparable too (both banks rotate to absolute time).
      const std::complex<double> z(double(w.emitter[0].channel[c].i), double(w.emitter[0].channel[c].q));
      EXPECT_LT(std::abs(std::arg(z / ref[c])), 1e-3);
      // Q8 amplitude within half a Q8 step of the bank's own value.
      EXPECT_NEAR(w.emitter[0].amplitude_q8[c] / 256.0, ours, 0.5 / 256 + 1e-9);
    }
  }
  EXPECT_FALSE(windows.empty());
  return worst;
}

TYPED_TEST(BankTest, FullScaleAndMinus60DbfsMatchDoubleReference) {
  const double fs = 1e6;
  for (uint32_t n : {1000u, 4099u, 10000u}) {
    for (double amplitude : {32000.0, 32.767}) {
      SignalSpec s;
      s.tones = {UniformTone(50000, amplitude, 1.1)};
      s.tones[0].amplitude[1] *= 0.5;
      s.tones[0].amplitude[2] *= 0.25;
      s.noise_rms = amplitude > 1000 ? 0 : 0.3;
      const auto frames = MakeSignal(s, 3 * n);
      const double worst = WorstRelativeError<TypeParam>(frames, 50000, fs, n);
      EXPECT_LE(worst, 1e-4) << "N=" << n << " A=" << amplitude;
    }
  }
}

TYPED_TEST(BankTest, ThreeEmittersWithDcAndFlicker) {
  struct Case {
    double fs;
    std::vector<double> f;
    uint32_t n;
  };
  // The simulation's 50/70/90 kHz at 1 MS/s and the paper's lab 6/8/10 kHz
  // (here at 100 kS/s), both with on-bin windows.
  for (const Case& cs : {Case{1e6, {50000, 70000, 90000}, 10000}, Case{1e5, {6000, 8000, 10000}, 1000}}) {
    SignalSpec s;
    s.sample_rate_hz = cs.fs;
    const double truth[3] = {3000, 2000, 1000};
    for (int k = 0; k < 3; ++k) s.tones.push_back(UniformTone(cs.f[k], truth[k], 0.4 + k));
    for (double& d : s.dc) d = 8000;  // ambient DC larger than every tone
    for (double& a : s.flicker_amplitude) a = 1500;
    auto bank = std::make_unique<TypeParam>(MakeBankConfig(cs.f, cs.fs, cs.n));
    const auto windows = RunBank(*bank, MakeSignal(s, 4 * cs.n));
    ASSERT_EQ(windows.size(), 4u);
    for (const WindowResult& w : windows) {
      for (int k = 0; k < 3; ++k) {
        for (size_t c = 0; c < kChannels; ++c) {
          const double a = AmplitudeOf(w.emitter[k].channel[c], cs.n, w.reference_scale);
          EXPECT_NEAR(a / truth[k], 1.0, 1e-3) << "fs=" << cs.fs << " emitter " << k;
        }
      }
    }
  }
}

TYPED_TEST(BankTest, NeighbourLeakageBelowMinus80DbOnBin) {
  const double fs = 1e6;
  const uint32_t n = 10000;
  SignalSpec s;
  s.tones = {UniformTone(70000, 20000)};
  auto bank = std::make_unique<TypeParam>(MakeBankConfig({50000, 70000, 90000}, fs, n));
  const auto windows = RunBank(*bank, MakeSignal(s, 2 * n));
  for (const WindowResult& w : windows) {
    const double main = AmplitudeOf(w.emitter[1].channel[0], n, w.reference_scale);
    for (int k : {0, 2}) {
      const double leak = AmplitudeOf(w.emitter[k].channel[0], n, w.reference_scale);
      EXPECT_LE(20 * std::log10(leak / main + 1e-30), -80.0) << "emitter " << k;
    }
  }
}

// Emitter clocks +-50 ppm off nominal: the tone sits 2.5 Hz off the 100 Hz
// bins of a 10 ms window. Expected behaviour (docs/fixed-point.md): the
// amplitude follows the rectangular window's response |sin(pi d)/(N sin(pi d/N))|
// (a 1e-3 loss, plus ~3e-5 from the tone's negative-frequency image;
// identical on the four channels, so the impact point does not
// move), and a neighbour 200 bins away leaks at about -72 dB.
TYPED_TEST(BankTest, EmitterClockOffsetsBehaveAsPredicted) {
  const double fs = 1e6;
  const uint32_t n = 10000;
  for (double ppm : {-50.0, 50.0}) {
    const double f_true = 50000 * (1 + ppm * 1e-6);
    SignalSpec s;
    s.tones = {UniformTone(f_true, 20000)};
    auto bank = std::make_unique<TypeParam>(MakeBankConfig({50000, 70000}, fs, n));
    const auto windows = RunBank(*bank, MakeSignal(s, 3 * n));
    const double d = (f_true - 50000) * n / fs;  // offset in bins
    const double predicted = std::abs(std::sin(M_PI * d) / (n * std::sin(M_PI * d / n)));
    double worst_leak_db = -300;
    for (const WindowResult& w : windows) {
      for (size_t c = 0; c < kChannels; ++c) {
        const double a = AmplitudeOf(w.emitter[0].channel[c], n, w.reference_scale);
        EXPECT_NEAR(a / 20000, predicted, 1e-4) << ppm << " ppm";
      }
      const double leak = AmplitudeOf(w.emitter[1].channel[0], n, w.reference_scale) / 20000;
      worst_leak_db = std::max(worst_leak_db, 20 * std::log10(leak + 1e-30));
    }
    std::printf("clock %+.0f ppm: amplitude %.6f of nominal (predicted %.6f), neighbour leakage %.1f dB\n",
                ppm, AmplitudeOf(windows[0].emitter[0].channel[0], n, windows[0].reference_scale) / 20000,
                predicted, worst_leak_db);
    EXPECT_LT(worst_leak_db, -65.0);
    EXPECT_GT(worst_leak_db, -85.0);  // it is real leakage, not zero: the docs say so
  }
}

// Full-scale square wave on every channel at each emitter's frequency for
// 2^20 samples (the longest window): nothing may wrap.
TYPED_TEST(BankTest, FullScaleSquareWaveLongestWindowNoWrap) {
  const double fs = 1e6;
  const uint32_t n = kMaxWindowSamples;
  const std::vector<double> freqs = {1000, 3000, 50000, 123456, 499000};
  std::vector<AdcFrame> frames(n);
  for (uint32_t t = 0; t < n; ++t) {
    const bool high = std::fmod(t * 1000.0 / fs, 1.0) < 0.5;
    for (size_t c = 0; c < kChannels; ++c) frames[t].ch[c] = high ? 32767 : -32768;
  }
  auto bank = std::make_unique<TypeParam>(MakeBankConfig(freqs, fs, n));
  const auto windows = RunBank(*bank, frames, 65536);
  ASSERT_EQ(windows.size(), 1u);
  const WindowResult& w = windows[0];
  for (size_t k = 0; k < freqs.size(); ++k) {
    std::complex<double> ref[kChannels];
    // The bank runs at the frequency its 32-bit word gives (0.23 mHz steps):
    // over 2^20 samples that alone moves the phase by up to 5e-4 rad, so the
    // reference uses the same frequency and this test isolates arithmetic.
    const double f_word = nco::WordFrequency(bank->config().emitter[k].frequency_word, fs);
    reference::DftAt(frames.data(), n, f_word, fs, 0, ref);
    const double scale = w.reference_scale;
    for (size_t c = 0; c < kChannels; ++c) {
      const std::complex<double> z(double(w.emitter[k].channel[c].i), double(w.emitter[k].channel[c].q));
      // Error relative to the largest possible |Z| (full scale x N). A wrap
      // would be of order 1; what remains is the NCO's interpolated rotation
      // phasors (<= 4.7e-6) and the reference tables' rounding.
      EXPECT_LT(std::abs(z / scale - ref[c]) / (32768.0 * n), 2e-5) << "f=" << freqs[k];
    }
  }
  uint64_t sum_sq = 0;
  int64_t sum = 0;
  for (const AdcFrame& f : frames) {
    sum += f.ch[0];
    sum_sq += static_cast<uint64_t>(int64_t{f.ch[0]} * f.ch[0]);
  }
  for (size_t c = 0; c < kChannels; ++c) {
    EXPECT_EQ(w.stats[c].sum_sq, sum_sq);
    EXPECT_EQ(w.stats[c].sum, sum);
  }
  EXPECT_EQ(w.clipped_samples, n * kChannels);  // every sample is at a rail
}

// The taper-weighted moments and the first half's weighted sum (the noise
// estimate's inputs) against their definitions, the same for any split of
// the stream into blocks; full-scale samples over the longest taper a
// 2^20-sample window has exercise the accumulators' headroom.
TYPED_TEST(BankTest, WeightedMomentsMatchTheirDefinition) {
  for (uint32_t n : {999u, 2000u, 1u << 20}) {
    test_support::SignalSpec s;
    s.tones.assign(1, test_support::UniformTone(50000, n > 100000 ? 32000 : 3000));
    s.noise_rms = 40;
    for (double& d : s.dc) d = n > 100000 ? 0 : 700;
    const auto frames = test_support::MakeSignal(s, n);
    demod::BankConfig config = MakeBankConfig({50000, 90000}, 1e6, n);
    config.taper_permille = n > 100000 ? 1000 : 100;
    const WindowTaper taper(n, config.taper_permille);
    __int128 sum[kChannels] = {}, sum_sq_q15[kChannels] = {}, half[kChannels] = {}, half_weight = 0;
    for (uint32_t u = 0; u < n; ++u) {
      const int32_t w = taper.WeightQ15(u);
      if (u < n / 2) half_weight += w;
      for (size_t c = 0; c < kChannels; ++c) {
        const int64_t x = frames[u].ch[c];
        sum[c] += w * x;
        sum_sq_q15[c] += __int128{w} * (x * x);
        if (u < n / 2) half[c] += w * x;
      }
    }
    // sum w x^2 is rounded to LSB^2 once per bank chunk that holds tapered samples.
    const double chunks = std::ceil(double(n) / TypeParam::kChunkFrames);
    WindowResult first;
    for (size_t block : {size_t{1000}, size_t{4093}}) {
      auto bank = std::make_unique<TypeParam>(config);
      const auto windows = RunBank(*bank, frames, block);
      ASSERT_EQ(windows.size(), 1u);
      const WindowResult& r = windows[0];
      EXPECT_TRUE(__int128{r.first_half_weight_q15} == half_weight) << n;
      for (size_t c = 0; c < kChannels; ++c) {
        EXPECT_TRUE(__int128{r.weighted[c].sum_q15} == sum[c]) << n << " " << c;
        EXPECT_TRUE(__int128{r.first_half_sum_q15[c]} == half[c]) << n << " " << c;
        EXPECT_LE(std::abs(double(__int128{r.weighted[c].sum_sq} * 32768 - sum_sq_q15[c]) / 32768.0), 0.5 * chunks)
            << n << " " << c;
      }
      if (block == 1000) first = r;
      else EXPECT_EQ(std::memcmp(&first, &r, sizeof r), 0) << n << ": another split, other bits";
    }
  }
}

TEST(BankConfig, ValidateRejectsWhatCannotWork) {
  using test_support::MakeBankConfig;
  EXPECT_EQ(Validate(MakeBankConfig({50000}, 1e6, 1000)), ConfigStatus::kOk);
  EXPECT_EQ(Validate(MakeBankConfig({}, 1e6, 1000)), ConfigStatus::kNoEmitters);
  EXPECT_EQ(Validate(MakeBankConfig({500000}, 1e6, 1000)), ConfigStatus::kFrequencyAboveNyquist);
  EXPECT_EQ(Validate(MakeBankConfig({50000, 51000}, 1e6, 1000)), ConfigStatus::kEmittersTooClose);
  EXPECT_EQ(Validate(MakeBankConfig({50000, 52000}, 1e6, 1000)), ConfigStatus::kOk);
  EXPECT_EQ(Validate(MakeBankConfig({50000}, 1e6, 9)), ConfigStatus::kWindowTooShort);
  EXPECT_EQ(Validate(MakeBankConfig({50000}, 1e6, kMaxWindowSamples + 1)), ConfigStatus::kWindowTooLong);
}

}  // namespace
}  // namespace vlp::demod

namespace vlp::demod {
namespace {

// A 12-bit configuration fed with full 16-bit samples: the Goertzel holds
// them at the rails (its headroom is sized for them), counts them, and
// nothing overflows (UBSan would stop the test).
TEST(GoertzelBank, SamplesBeyondTheRailsAreHeldAndCounted) {
  auto config = test_support::MakeBankConfig({50000}, 1e6, 1000);
  config.clip_low = -2048;
  config.clip_high = 2047;
  GoertzelBank bank(config);
  EXPECT_EQ(bank.reference_scale(), 1u << 9);  // |rail| 2^F = 2^20
  std::vector<AdcFrame> frames(1000);
  for (size_t t = 0; t < frames.size(); ++t)
    for (auto& v : frames[t].ch) v = (t / 10) % 2 ? 32767 : -32768;
  const auto windows = test_support::RunBank(bank, frames);
  ASSERT_EQ(windows.size(), 1u);
  EXPECT_EQ(windows[0].clipped_samples, 4000u);
  // Same as the square wave at the rails.
  for (auto& f : frames)
    for (auto& v : f.ch) v = v > 0 ? 2047 : -2048;
  GoertzelBank railed(config);
  const auto expected = test_support::RunBank(railed, frames);
  EXPECT_EQ(windows[0].emitter[0].channel[0].i, expected[0].emitter[0].channel[0].i);
  EXPECT_EQ(windows[0].emitter[0].channel[0].q, expected[0].emitter[0].channel[0].q);
}

}  // namespace
}  // namespace vlp::demod
