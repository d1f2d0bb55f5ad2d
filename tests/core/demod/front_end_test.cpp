#include "vlp/demod/front_end.h"

#include <gtest/gtest.h>

#include <vector>

namespace vlp::demod {
namespace {

TEST(ChannelStats, ClosedFormsAcrossTheInt32Blocks) {
  // 70 000 full-scale frames: the per-channel sums pass 2^31 and need the
  // block split; every sample sits at a rail.
  std::vector<AdcFrame> frames(70000);
  for (auto& f : frames) f = AdcFrame{{32767, -32768, 32767, 5}};
  ChannelStats stats[kChannels];
  const uint32_t clipped = AccumulateChannelStats(frames.data(), frames.size(), -32768, 32767, stats);
  EXPECT_EQ(stats[0].sum, int64_t{70000} * 32767);
  EXPECT_EQ(stats[1].sum, int64_t{70000} * -32768);
  EXPECT_EQ(stats[1].sum_sq, uint64_t{70000} * 32768 * 32768);
  EXPECT_EQ(stats[3].sum, 70000 * 5);
  EXPECT_EQ(clipped, 3u * 70000);  // channel 3 is inside
}

TEST(ChannelStats, RailsAreInclusive) {
  const AdcFrame frames[] = {{{-2048, 2047, -2047, 2046}}, {{-3000, 3000, 0, 0}}};
  ChannelStats stats[kChannels];
  EXPECT_EQ(AccumulateChannelStats(frames, 2, -2048, 2047, stats), 4u);
  EXPECT_EQ(stats[0].sum, -5048);
  EXPECT_EQ(stats[2].sum_sq, uint64_t{2047} * 2047);
}

TEST(ChannelStats, InvertedRailsAreRejectedByValidate) {
  BankConfig c;
  c.num_emitters = 1;
  c.emitter[0].frequency_word = 1u << 28;
  c.clip_low = 100;
  c.clip_high = 100;
  EXPECT_EQ(Validate(c), ConfigStatus::kRailsInverted);
}

}  // namespace
}  // namespace vlp::demod
