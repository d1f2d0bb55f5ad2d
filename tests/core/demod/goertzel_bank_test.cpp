// The Goertzel bank's own arithmetic: its phasor routine against the NCO's,
// and its int32 headroom at the worst case the proof in goertzel_bank.h
// names (w = 0 with a constant full-scale input, w = pi with an alternating
// one, for 16-bit and 12-bit rails), where a wrap would be of order 1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>
#include <vector>

#include "support/demod_test_util.h"
#include "vlp/demod/goertzel_bank.h"

namespace vlp::demod {
namespace {

TEST(GoertzelBank, ChunkPhasorIsTheNcoPhasor) {
  std::mt19937 rng(5);
  for (uint32_t i = 0; i < 200000; ++i) {
    // Every table entry and its half-way points, then random phases.
    const uint32_t phase = i < 4096 ? i << 20 : (i < 8192 ? (i << 20) + (1u << 21) - (i & 1) : rng());
    const nco::CosSin want = nco::CosSinQ30(phase), got = ChunkPhasorQ30(phase);
    ASSERT_EQ(got.cos, want.cos) << phase;
    ASSERT_EQ(got.sin, want.sin) << phase;
  }
}

// AddRuns: each lane's run result s1 conj(P0) - s2 conj(P1) added to the
// sums, against the exact phasors in double, to within the Q30 phasors'
// error (CosSinQ30's 4.8e-9 plus roundings: < 16 units per product at
// |s| < 2^31; a wrong sign or phase is ~2^31 off); the states back to rest.
TEST(GoertzelBank, AddRunsAddsTheRotatedRun) {
  std::mt19937 rng(7);
  constexpr size_t kEmitters = 8, kLanes = kEmitters * kChannels;
  for (int trial = 0; trial < 200; ++trial) {
    uint32_t word[kEmitters];
    nco::CosSin step[kEmitters];
    int32_t s1[kLanes], s2[kLanes], a[kLanes], b[kLanes];
    ChannelIq sums[kEmitters][kChannels];
    for (size_t k = 0; k < kEmitters; ++k) {
      word[k] = static_cast<uint32_t>(rng());
      step[k] = nco::PreciseCosSinQ30(word[k]);
    }
    for (size_t l = 0; l < kLanes; ++l) {
      a[l] = s1[l] = static_cast<int32_t>(rng());
      b[l] = s2[l] = static_cast<int32_t>(rng());
      sums[l / kChannels][l % kChannels].i = static_cast<int64_t>(rng()) << 8;
      sums[l / kChannels][l % kChannels].q = -(static_cast<int64_t>(rng()) << 8);
    }
    ChannelIq before[kEmitters][kChannels];
    std::copy(&sums[0][0], &sums[0][0] + kLanes, &before[0][0]);
    const uint32_t last = static_cast<uint32_t>(rng());
    PortableResonateRotateKernel::AddRuns(last, word, step, s1, s2, sums, kEmitters);
    for (size_t l = 0; l < kLanes; ++l) {
      const double w = 2 * M_PI * word[l / kChannels] / 4294967296.0;
      // The run's last sample's phase, mod 2 pi, from the word (as the NCO).
      const double theta0 = 2 * M_PI * static_cast<uint32_t>(word[l / kChannels] * last) / 4294967296.0;
      const std::complex<double> want = double(a[l]) * std::polar(1.0, -theta0) - double(b[l]) * std::polar(1.0, -theta0 - w);
      const ChannelIq& got = sums[l / kChannels][l % kChannels];
      const ChannelIq& was = before[l / kChannels][l % kChannels];
      ASSERT_NEAR(double(got.i - was.i), want.real(), 64.0) << trial << " " << l;
      ASSERT_NEAR(double(got.q - was.q), want.imag(), 64.0) << trial << " " << l;
      ASSERT_EQ(s1[l], 0);
      ASSERT_EQ(s2[l], 0);
    }
  }
}

struct WorstCase {
  uint32_t word;
  int16_t clip_low, clip_high;
  bool alternate;  // x[t] = (-1)^t * low, else x[t] = low
};

// Full-scale worst case over a whole window: Z against the exact sum
// (w = 0: sum x; w = pi: sum x (-1)^t), relative to N * full scale.
TEST(GoertzelBank, WorstCaseHeadroomAtFullScaleNoWrap) {
  const uint32_t n = 10000;
  for (const WorstCase& wc : {WorstCase{0, -32768, 32767, false}, WorstCase{1u << 31, -32768, 32767, true},
                              WorstCase{0, -2048, 2047, false}, WorstCase{1u << 31, -2048, 2047, true}}) {
    BankConfig config = test_support::MakeBankConfig({1000}, 1e6, n);
    config.emitter[0].frequency_word = wc.word;
    config.clip_low = wc.clip_low;
    config.clip_high = wc.clip_high;
    config.taper_permille = 0;
    std::vector<AdcFrame> frames(n);
    for (uint32_t t = 0; t < n; ++t)
      for (auto& v : frames[t].ch) v = static_cast<int16_t>(wc.alternate && t % 2 ? -wc.clip_low - 1 : wc.clip_low);
    auto bank = std::make_unique<GoertzelBank>(config);
    // |x| 2^F = 2^19 exactly: the headroom's bound is reached in every chunk.
    ASSERT_EQ(double(-wc.clip_low) * bank->reference_scale(), double(1 << kGoertzelInputBits));
    const auto windows = test_support::RunBank(*bank, frames, 512);
    ASSERT_EQ(windows.size(), 1u);
    double exact = 0;
    for (uint32_t t = 0; t < n; ++t) exact += frames[t].ch[0] * (wc.alternate && t % 2 ? -1.0 : 1.0);
    for (size_t c = 0; c < kChannels; ++c) {
      const ChannelIq& z = windows[0].emitter[0].channel[c];
      const std::complex<double> got(double(z.i), double(z.q));
      // What remains is the phasors' Q30 rounding (peak 2^30 - 1, and P1's
      // own rounding), times |s| / |Z'| ~ L/2 here: ~2e-8. A wrap: ~1.
      EXPECT_LT(std::abs(got / double(bank->reference_scale()) - exact) / (double(-wc.clip_low) * n), 1e-7)
          << "word " << wc.word << " rails " << wc.clip_low;
    }
  }
}

}  // namespace
}  // namespace vlp::demod

namespace vlp::demod {
namespace {

// The run length follows the headroom: 63 at w = 0 and pi, 96 (the chunk) at the
// emitters of a 1 MS/s capture, the shortest of the bank's emitters.
TEST(GoertzelBank, RunLengthFollowsTheHeadroom) {
  EXPECT_EQ(GoertzelBank(test_support::MakeBankConfig({50000, 90000}, 1e6, 1000)).run_length(), kGoertzelChunkFrames);
  EXPECT_EQ(GoertzelBank(test_support::MakeBankConfig({40000, 110000}, 1e6, 1000)).run_length(), kGoertzelChunkFrames);
  const uint32_t low = GoertzelBank(test_support::MakeBankConfig({1000, 50000}, 1e6, 1000)).run_length();
  EXPECT_GE(low, 63u);
  EXPECT_LT(low, kGoertzelChunkFrames);
  BankConfig dc = test_support::MakeBankConfig({50000}, 1e6, 1000);
  dc.emitter[0].frequency_word = 0;
  EXPECT_EQ(GoertzelBank(dc).run_length(), 63u);
}

// Where a whole-chunk run only just fits: the full-scale input matched to
// the resonator's impulse response in every run drives the state to within
// 1 % of 2^31; Z against the double DFT of the same samples.
TEST(GoertzelBank, MatchedWorstCaseAtTheLongestRunNoWrap) {
  uint32_t word = 0;
  while (HeadroomRunLength(MakeResonatorCoefficient(word), kGoertzelChunkFrames) < kGoertzelChunkFrames)
    word += 1u << 16;
  const uint32_t n = 40 * kGoertzelChunkFrames;
  BankConfig config = test_support::MakeBankConfig({1000}, 1e6, n);
  config.emitter[0].frequency_word = word;
  GoertzelBank bank(config);
  ASSERT_EQ(bank.run_length(), kGoertzelChunkFrames);
  const ResonatorCoefficient a = MakeResonatorCoefficient(word);
  const double ad = a.integer + a.fraction_q32 / 4294967296.0;
  std::vector<double> u(kGoertzelChunkFrames);
  for (size_t m = 0; m < u.size(); ++m) u[m] = m == 0 ? 1 : (m == 1 ? ad : ad * u[m - 1] - u[m - 2]);
  std::vector<AdcFrame> frames(n);
  for (uint32_t t = 0; t < n; ++t) {
    const bool negative = u[kGoertzelChunkFrames - 1 - t % kGoertzelChunkFrames] < 0;
    for (auto& v : frames[t].ch) v = negative ? 32767 : -32768;  // x 2^5 = -2^20 where U > 0
  }
  const auto windows = test_support::RunBank(bank, frames, 512);
  ASSERT_EQ(windows.size(), 1u);
  const double w = 2 * M_PI * word / 4294967296.0;
  std::complex<double> exact = 0;
  for (uint32_t t = 0; t < n; ++t) exact += double(frames[t].ch[0]) * std::polar(1.0, -w * t);
  for (size_t c = 0; c < kChannels; ++c) {
    const ChannelIq& z = windows[0].emitter[0].channel[c];
    const std::complex<double> got(double(z.i), double(z.q));
    EXPECT_LT(std::abs(got / double(bank.reference_scale()) - exact) / (32768.0 * n), 1e-7) << "word " << word;
  }
}

}  // namespace
}  // namespace vlp::demod
