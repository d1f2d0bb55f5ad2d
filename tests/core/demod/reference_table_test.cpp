// The two reference layouts hold the same numbers and mix to the same sums,
// and the taper's table gives the weights the taper computes.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "vlp/demod/iq_demodulator_bank.h"
#include "vlp/demod/mix_kernel.h"
#include "vlp/demod/window_taper.h"

namespace vlp::demod {
namespace {

constexpr uint32_t kFrames = 64;

TEST(ReferenceTable, PairedAndSplitLayoutsMixTheSame) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> sample(-32768, 32767), ref(-32767, 32767);
  SplitReferenceTable<kFrames> split{};
  PairedReferenceTable<kFrames> paired{};
  for (uint32_t u = 0; u < kFrames; ++u) {
    const auto c = static_cast<int16_t>(ref(rng)), s = static_cast<int16_t>(ref(rng));
    split.Set(u, c, s);
    paired.Set(u, c, s);
    ASSERT_EQ(paired.Cos(u), c);
    ASSERT_EQ(paired.Sin(u), s);
  }
  // Layout of one pair: cos u, cos u+1, sin u, sin u+1.
  EXPECT_EQ(paired.v[4], split.cos[2]);
  EXPECT_EQ(paired.v[5], split.cos[3]);
  EXPECT_EQ(paired.v[6], split.sin[2]);
  EXPECT_EQ(paired.v[7], split.sin[3]);
  std::vector<int16_t> x(kFrames);
  for (auto& v : x) v = static_cast<int16_t>(sample(rng));
  for (uint32_t position = 0; position < kFrames; ++position) {
    for (uint32_t n = 0; position + n <= kFrames; n += 5) {
      const DotPair want = MixChunk(x.data(), split.cos + position, split.sin + position, n);
      const DotPair got = MixWithTable(x.data(), paired, position, n);
      const DotPair kernel = PortableMixKernel::Mix(x.data(), split, position, n);
      ASSERT_EQ(got.with_cos, want.with_cos) << position << " " << n;
      ASSERT_EQ(got.with_sin, want.with_sin) << position << " " << n;
      ASSERT_EQ(kernel.with_cos, want.with_cos);
      ASSERT_EQ(kernel.with_sin, want.with_sin);
    }
  }
}

// The window's weights, from the table (tapers up to 2048 samples) or per
// sample (longer ones), are the taper's own, in order: at frequency 0 the
// reference is 32767 and every rotation is 1 to 2^-29 (the NCO's Q30
// peak), so Z = 32767 sum of the tapered samples to ~2^-27; a ramp tells a
// reversed or shifted zone by far more than that.
TEST(ReferenceTable, TaperWeightsFromTableAndComputedAreTheTapers) {
  for (uint32_t n : {1000u, 10001u, 60000u}) {  // 60 000 at 10 %: 3000 > the table
    BankConfig config;
    config.window_samples = n;
    config.taper_permille = 100;
    config.num_emitters = 1;
    config.emitter[0].frequency_word = 0;
    IqDemodulatorBank bank(config);
    std::vector<AdcFrame> frames(n);
    for (uint32_t p = 0; p < n; ++p) frames[p].ch[0] = static_cast<int16_t>(p % 30011);
    ChannelIq z;
    uint64_t weight_sum = 0;
    bank.Process(frames.data(), frames.size(), [&](const WindowResult& r) {
      z = r.emitter[0].channel[0];
      weight_sum = r.weight_sum_q15;
    });
    const WindowTaper taper(n, 100);
    int64_t want = 0;
    uint64_t want_weights = 0;
    for (uint32_t p = 0; p < n; ++p) {
      const int32_t w = taper.WeightQ15(p);
      want_weights += static_cast<uint32_t>(w);
      want += int64_t{static_cast<int16_t>((frames[p].ch[0] * w + (1 << 14)) >> 15)} * 32767;
    }
    EXPECT_NEAR(static_cast<double>(z.i), static_cast<double>(want), static_cast<double>((want >> 27) + 64)) << n;
    EXPECT_EQ(z.q, 0) << n;
    EXPECT_EQ(weight_sum, want_weights) << n;
  }
}

}  // namespace
}  // namespace vlp::demod
