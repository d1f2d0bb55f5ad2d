// Avx2AccumulateChannelStats against the portable AccumulateChannelStats:
// sums, sums of squares and clip counts equal for every length 0..300 at
// every frame offset, full-scale values, any rails, and past its blocks.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "vlp/demod/front_end.h"
#include "vlp/kernels/avx2_front_end.h"
#include "vlp/kernels/kernel_selection.h"

namespace vlp::kernels {
namespace {

#define SKIP_WITHOUT_AVX2() \
  if (!CpuHasAvx2()) GTEST_SKIP() << "CPU has no AVX2"

void ExpectSame(const AdcFrame* frames, size_t n, int16_t low, int16_t high) {
  demod::ChannelStats want[kChannels] = {{5, 7}, {-3, 1}, {0, 0}, {1, 2}};  // added to, not replaced
  demod::ChannelStats got[kChannels] = {{5, 7}, {-3, 1}, {0, 0}, {1, 2}};
  const uint32_t want_clipped = demod::AccumulateChannelStats(frames, n, low, high, want);
  const uint32_t got_clipped = Avx2AccumulateChannelStats(frames, n, low, high, got);
  ASSERT_EQ(got_clipped, want_clipped) << "n " << n << " rails " << low << " " << high;
  for (size_t c = 0; c < kChannels; ++c) {
    ASSERT_EQ(got[c].sum, want[c].sum) << "n " << n << " channel " << c;
    ASSERT_EQ(got[c].sum_sq, want[c].sum_sq) << "n " << n << " channel " << c;
  }
}

std::vector<AdcFrame> RandomFrames(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> sample(-32768, 32767);
  const int16_t extremes[] = {-32768, -32767, -2048, 2047, 32766, 32767};
  std::vector<AdcFrame> f(n);
  for (auto& frame : f)
    for (auto& x : frame.ch) x = rng() % 4 == 0 ? extremes[rng() % 6] : static_cast<int16_t>(sample(rng));
  return f;
}

TEST(Avx2FrontEnd, EveryLengthAndOffsetAnyRails) {
  SKIP_WITHOUT_AVX2();
  const auto frames = RandomFrames(300 + 4, 3);
  // Rails as Validate() accepts them (clip_low < clip_high).
  const int16_t rails[][2] = {{-32768, 32767}, {-2048, 2047}, {0, 1}, {-1, 0}, {-32767, 32766}};
  for (const auto& r : rails)
    for (size_t offset = 0; offset < 4; ++offset)
      for (size_t n = 0; n <= 300; ++n) ExpectSame(frames.data() + offset, n, r[0], r[1]);
}

// All samples at -32768: the largest squares (2^30), all clipped; and past
// the kernel's 32768-frame blocks.
TEST(Avx2FrontEnd, FullScaleLongRuns) {
  SKIP_WITHOUT_AVX2();
  for (size_t n : {size_t{32767}, size_t{32768}, size_t{32771}, size_t{100001}}) {
    std::vector<AdcFrame> f(n, AdcFrame{{-32768, -32768, 32767, -32768}});
    ExpectSame(f.data(), n, -32768, 32767);
    demod::ChannelStats got[kChannels] = {};
    EXPECT_EQ(Avx2AccumulateChannelStats(f.data(), n, -32768, 32767, got), 4 * n);
    EXPECT_EQ(got[0].sum_sq, (uint64_t{1} << 30) * n);  // closed form
    EXPECT_EQ(got[2].sum, int64_t{32767} * static_cast<int64_t>(n));
  }
  const auto random = RandomFrames(70000, 4);
  ExpectSame(random.data(), random.size(), -2048, 2047);
}

}  // namespace
}  // namespace vlp::kernels
