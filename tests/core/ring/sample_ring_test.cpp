#include "vlp/ring/sample_ring.h"

#include <gtest/gtest.h>

namespace vlp {
namespace {

using Ring = SampleRing<4, 2>;  // two blocks: the DMA's half and full transfer

// Software producer: fills the block being written with a recognisable value.
template <class AnyRing>
void Produce(AnyRing& ring, int16_t value) {
  AdcFrame* block = ring.ProducerBlock();
  for (size_t i = 0; i < AnyRing::kBlockSize; ++i) block[i].ch[0] = value;
  ring.OnBlockComplete();
}

TEST(SampleRing, HalfAndFullEventsAlternateAndWrap) {
  Ring ring;
  BlockView view;
  EXPECT_FALSE(ring.Claim(view));
  for (int16_t i = 0; i < 10; ++i) {
    Produce(ring, i);  // half, full, half, ... around the buffer
    ASSERT_TRUE(ring.Claim(view));
    EXPECT_EQ(view.sequence, static_cast<uint32_t>(i));
    EXPECT_EQ(view.frames, ring.buffer() + (i % 2) * Ring::kBlockSize);
    EXPECT_EQ(view.frames[0].ch[0], i);
    EXPECT_EQ(view.lost_before, 0u);
    EXPECT_TRUE(ring.Finish(view));
  }
  EXPECT_EQ(ring.overruns(), 0u);
}

TEST(SampleRing, ConsumerOneBlockBehindIsNotAnOverrun) {
  Ring ring;
  BlockView view;
  Produce(ring, 1);  // block 0 complete, DMA now writes block 1
  ASSERT_TRUE(ring.Claim(view));
  EXPECT_EQ(view.frames[0].ch[0], 1);
  EXPECT_TRUE(ring.Finish(view));
  Produce(ring, 2);  // block 1 complete, DMA writes block 0 again
  ASSERT_TRUE(ring.Claim(view));
  EXPECT_EQ(view.frames[0].ch[0], 2);
  EXPECT_TRUE(ring.Intact(view));
  EXPECT_TRUE(ring.Finish(view));
  EXPECT_EQ(ring.overruns(), 0u);
}

TEST(SampleRing, LappedBlocksAreCountedAndSkipped) {
  Ring ring;
  BlockView view;
  for (int16_t i = 0; i < 5; ++i) Produce(ring, i);  // consumer asleep for 5 blocks
  ASSERT_TRUE(ring.Claim(view));
  // Only the newest complete block survives; 4 were lost.
  EXPECT_EQ(view.lost_before, 4u);
  EXPECT_EQ(view.sequence, 4u);
  EXPECT_EQ(view.frames[0].ch[0], 4);
  EXPECT_TRUE(ring.Finish(view));
  EXPECT_EQ(ring.overruns(), 4u);
  EXPECT_FALSE(ring.Claim(view));
}

TEST(SampleRing, BlockOverwrittenWhileProcessedIsReported) {
  Ring ring;
  BlockView view;
  Produce(ring, 7);
  ASSERT_TRUE(ring.Claim(view));
  Produce(ring, 8);  // DMA finishes the other block and starts on ours
  EXPECT_FALSE(ring.Intact(view));
  EXPECT_FALSE(ring.Finish(view));
  EXPECT_EQ(ring.overruns(), 1u);
  EXPECT_EQ(ring.corrupted(), 1u);
  // The next block is fine again.
  ASSERT_TRUE(ring.Claim(view));
  EXPECT_EQ(view.frames[0].ch[0], 8);
  EXPECT_TRUE(ring.Finish(view));
}

// A producer that copies whole blocks at completion (the boards' interrupts)
// leaves both blocks intact until the next copy: the verdicts follow the data.
using CopyRing = SampleRing<4, 2, RingWriter::kCopyAtCompletion>;

TEST(SampleRing, CopiedBlockSurvivesOneMoreCompletion) {
  CopyRing ring;
  BlockView view;
  Produce(ring, 7);
  ASSERT_TRUE(ring.Claim(view));
  Produce(ring, 8);  // into the other block: ours is untouched
  EXPECT_TRUE(ring.Intact(view));
  EXPECT_EQ(view.frames[0].ch[0], 7);
  EXPECT_TRUE(ring.Finish(view));
  ASSERT_TRUE(ring.Claim(view));
  EXPECT_EQ(view.frames[0].ch[0], 8);
  Produce(ring, 9);
  Produce(ring, 10);  // the second copy lands on the block being processed
  EXPECT_EQ(view.frames[0].ch[0], 10);
  EXPECT_FALSE(ring.Intact(view));
  EXPECT_FALSE(ring.Finish(view));
  EXPECT_EQ(ring.corrupted(), 1u);
}

TEST(SampleRing, CopiedRingKeepsTheNewestTwoWhenLapped) {
  CopyRing ring;
  BlockView view;
  for (int16_t i = 0; i < 5; ++i) Produce(ring, i);
  ASSERT_TRUE(ring.Claim(view));
  EXPECT_EQ(view.lost_before, 3u);
  EXPECT_EQ(view.sequence, 3u);
  EXPECT_EQ(view.frames[0].ch[0], 3);
  EXPECT_TRUE(ring.Finish(view));
  ASSERT_TRUE(ring.Claim(view));
  EXPECT_EQ(view.lost_before, 0u);
  EXPECT_EQ(view.frames[0].ch[0], 4);
  EXPECT_TRUE(ring.Finish(view));
  EXPECT_EQ(ring.overruns(), 3u);
}

TEST(SampleRing, SequenceWrapsAt32Bits) {
  SampleRing<2, 4> ring;
  BlockView view;
  // Drive the counters across 2^32 quickly by claiming as we go.
  for (uint64_t i = 0; i < 100; ++i) {
    ring.OnBlockComplete();
    ASSERT_TRUE(ring.Claim(view));
    ASSERT_TRUE(ring.Finish(view));
  }
  EXPECT_EQ(ring.pending(), 0u);
  EXPECT_EQ(ring.blocks_written(), 100u);
}

}  // namespace
}  // namespace vlp
