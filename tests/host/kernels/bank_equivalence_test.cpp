// Whole banks of every kernel set against the portable banks: identical
// WindowResults on a multi-emitter capture with taper, clipping, odd block
// sizes and a lost stretch, for K = 1..8.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <type_traits>
#include <vector>

#include "vlp/demod/kernel_set.h"
#include "vlp/kernels/kernel_selection.h"
#include "vlp/nco/nco.h"

namespace vlp::kernels {
namespace {

constexpr double kFs = 1e6;
constexpr uint32_t kWindow = 2000;  // emitters >= 2 fs / N = 1 kHz apart

double Frequency(size_t k) { return 31300.0 + 17100.0 * k; }

demod::BankConfig Config(size_t emitters, int16_t clip_low, int16_t clip_high) {
  demod::BankConfig c;
  c.window_samples = kWindow;
  c.num_emitters = static_cast<uint8_t>(emitters);
  c.taper_permille = 100;
  c.clip_low = clip_low;
  c.clip_high = clip_high;
  for (size_t k = 0; k < emitters; ++k)
    c.emitter[k] = {static_cast<uint16_t>(k + 1), nco::FrequencyWord(Frequency(k), kFs)};
  EXPECT_EQ(demod::Validate(c), demod::ConfigStatus::kOk);
  return c;
}

// Ambient DC and 100 Hz flicker, K tones of different strength and phase
// per channel, noise, and runs driven past the rails (clipped samples).
std::vector<AdcFrame> Capture(size_t emitters, double peak, uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, 0.002 * peak);
  const size_t frames = 3 * kWindow + kWindow / 2 + 17;
  std::vector<AdcFrame> out(frames);
  for (size_t t = 0; t < frames; ++t) {
    for (size_t c = 0; c < kChannels; ++c) {
      double v = 0.3 * peak + 0.05 * peak * std::sin(2 * M_PI * 100 * t / kFs);
      for (size_t k = 0; k < emitters; ++k)
        v += 0.5 * peak / emitters * (0.5 + 0.1 * c + 0.05 * k) * std::cos(2 * M_PI * Frequency(k) * t / kFs + c + k);
      v += noise(rng);
      if (t % 1500 < 3) v = (t % 2 ? 4 : -4) * peak;  // beyond a rail
      out[t].ch[c] = static_cast<int16_t>(std::lround(std::fmin(std::fmax(v, -32768.0), 32767.0)));
    }
  }
  return out;
}

// Odd block sizes (chunks split mid-way and at the taper's edges) and a lost
// stretch (Skip) in the second window.
template <class Bank>
std::vector<demod::WindowResult> RunBank(const demod::BankConfig& config, const std::vector<AdcFrame>& frames) {
  auto bank = std::make_unique<Bank>(config);
  std::vector<demod::WindowResult> out;
  auto sink = [&](const demod::WindowResult& r) { out.push_back(r); };
  const size_t blocks[] = {777, 1, 31, 256, 1003};
  size_t i = 0, b = 0;
  bool skipped = false;
  while (i < frames.size()) {
    const size_t n = std::min(blocks[b++ % 5], frames.size() - i);
    bank->Process(frames.data() + i, n, sink);
    i += n;
    if (!skipped && i > kWindow + 300) {
      bank->Skip(123, sink);
      skipped = true;
    }
  }
  return out;
}

void ExpectSameResults(const std::vector<demod::WindowResult>& got, const std::vector<demod::WindowResult>& want) {
  ASSERT_EQ(got.size(), want.size());
  ASSERT_GE(want.size(), 3u);
  for (size_t w = 0; w < want.size(); ++w) {
    const demod::WindowResult &g = got[w], &e = want[w];
    EXPECT_EQ(g.window_index, e.window_index);
    EXPECT_EQ(g.first_sample, e.first_sample);
    EXPECT_EQ(g.window_samples, e.window_samples);
    EXPECT_EQ(g.missing_samples, e.missing_samples);
    EXPECT_EQ(g.clipped_samples, e.clipped_samples);
    EXPECT_EQ(g.reference_scale, e.reference_scale);
    EXPECT_EQ(g.weight_sum_q15, e.weight_sum_q15);
    ASSERT_EQ(g.num_emitters, e.num_emitters);
    for (size_t k = 0; k < e.num_emitters; ++k) {
      EXPECT_EQ(g.emitter[k].id, e.emitter[k].id);
      for (size_t c = 0; c < kChannels; ++c) {
        EXPECT_EQ(g.emitter[k].channel[c].i, e.emitter[k].channel[c].i) << "window " << w << " emitter " << k;
        EXPECT_EQ(g.emitter[k].channel[c].q, e.emitter[k].channel[c].q) << "window " << w << " emitter " << k;
        EXPECT_EQ(g.emitter[k].amplitude_q8[c], e.emitter[k].amplitude_q8[c]);
      }
    }
    for (size_t c = 0; c < kChannels; ++c) {
      EXPECT_EQ(g.stats[c].sum, e.stats[c].sum);
      EXPECT_EQ(g.stats[c].sum_sq, e.stats[c].sum_sq);
    }
  }
  // The comparison means something: the tones are there.
  EXPECT_GT(want[1].emitter[0].amplitude_q8[0], 0u);
  EXPECT_GT(want[1].clipped_samples, 0u);
}

// Each kernel set this machine runs (WithKernelSet, as replay picks them)
// against the portable banks.
template <class Test>
void ForEachAvailableKernelSet(Test&& test) {
  size_t ran = 0;
  for (const KernelSelection selection : kAllKernelSelections) {
    if (!KernelSetAvailable(selection)) continue;
    SCOPED_TRACE(::testing::Message() << "kernel set " << KernelSetName(selection));
    WithKernelSet(selection, test);
    ++ran;
  }
  EXPECT_GE(ran, 1u);
}

TEST(KernelSetBanks, IqBankSameWindowsAsPortable) {
  ForEachAvailableKernelSet([](auto set) {
    for (size_t k = 1; k <= demod::kMaxEmitters; ++k) {
      SCOPED_TRACE(::testing::Message() << "K = " << k);
      const auto frames = Capture(k, 16000, static_cast<uint32_t>(k));
      const demod::BankConfig config = Config(k, -32768, 32767);
      ExpectSameResults(RunBank<demod::IqBankFor<decltype(set)>>(config, frames),
                        RunBank<demod::IqDemodulatorBank>(config, frames));
    }
  });
}

TEST(KernelSetBanks, GoertzelBankSameWindowsAsPortable) {
  ForEachAvailableKernelSet([](auto set) {
    for (size_t k = 1; k <= demod::kMaxEmitters; ++k) {
      SCOPED_TRACE(::testing::Message() << "K = " << k);
      const auto frames = Capture(k, 16000, static_cast<uint32_t>(k));
      const demod::BankConfig config = Config(k, -32768, 32767);
      ExpectSameResults(RunBank<demod::GoertzelBankFor<decltype(set)>>(config, frames),
                        RunBank<demod::GoertzelBank>(config, frames));
    }
  });
}

// A 12-bit ADC's rails: the Goertzel input format changes to Q9.
TEST(KernelSetBanks, GoertzelBankTwelveBitRails) {
  ForEachAvailableKernelSet([](auto set) {
    for (size_t k = 1; k <= demod::kMaxEmitters; ++k) {
      SCOPED_TRACE(::testing::Message() << "K = " << k);
      const auto frames = Capture(k, 1000, static_cast<uint32_t>(100 + k));
      const demod::BankConfig config = Config(k, -2048, 2047);
      const auto want = RunBank<demod::GoertzelBank>(config, frames);
      ASSERT_EQ(want[0].reference_scale, 1u << 9);
      ExpectSameResults(RunBank<demod::GoertzelBankFor<decltype(set)>>(config, frames), want);
    }
  });
}

// The set replay uses on an AVX2 machine is the AVX2 one (else this file
// would compare the portable set with itself only).
TEST(KernelSetBanks, Avx2SelectionIsTheAvx2Set) {
  const bool avx2 = WithKernelSet(KernelSelection::kAvx2,
                                  [](auto set) { return std::is_same_v<decltype(set), Avx2KernelSet>; });
  EXPECT_TRUE(avx2);
  const bool portable = WithKernelSet(KernelSelection::kPortable,
                                      [](auto set) { return std::is_same_v<decltype(set), demod::PortableKernelSet>; });
  EXPECT_TRUE(portable);
}

}  // namespace
}  // namespace vlp::kernels
