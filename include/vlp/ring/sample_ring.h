// Circular buffer of ADC frames, split into blocks. Single producer (the DMA,
// or an interrupt that copies a block and calls OnBlockComplete), single
// consumer (the main loop, which claims and finishes blocks), fixed capacity,
// no locks.
//
// Overrun: the producer never waits. How long a complete block survives
// depends on how the producer writes (RingWriter):
//  - kDmaInPlace: the DMA writes the ring itself (2 blocks = its half- and
//    full-transfer interrupts); the block after the newest complete one is
//    being written, so kBlocks - 1 complete blocks survive.
//  - kCopyAtCompletion: an interrupt copies a whole block into the ring when
//    it completes (the boards' ADC DMA has its own buffer); nothing is written
//    between completions, so all kBlocks survive until the next copy.
// The consumer learns of a lost block on Claim() (skipped and reported with
// the next good block) or on Finish() (it changed while it was processed).
// Every lost block is counted; nothing is silent.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include <atomic>

#include "vlp/ring/adc_frame.h"

namespace vlp {

struct BlockView {
  const AdcFrame* frames = nullptr;
  uint32_t count = 0;         // frames in the block
  uint32_t sequence = 0;      // block number since start (wraps at 2^32)
  uint32_t lost_before = 0;   // blocks overwritten since the previous claim
};

enum class RingWriter { kDmaInPlace, kCopyAtCompletion };

template <size_t kBlockFrames, size_t kBlocks = 2, RingWriter kWriter = RingWriter::kDmaInPlace>
class SampleRing {
  static_assert(kBlocks >= 2, "the producer needs a block to write while one is read");
  static_assert(kBlockFrames > 0, "empty blocks");

 public:
  static constexpr size_t kBlockSize = kBlockFrames;
  static constexpr size_t kBlockCount = kBlocks;
  static constexpr size_t kCapacityFrames = kBlockFrames * kBlocks;
  // Complete blocks that survive: the one after them is the next written.
  static constexpr uint32_t kSurvivingBlocks =
      kWriter == RingWriter::kDmaInPlace ? uint32_t{kBlocks - 1} : uint32_t{kBlocks};

  // The memory the DMA writes circularly (kCapacityFrames frames).
  AdcFrame* buffer() { return buffer_; }

  // --- producer side (DMA interrupt, or a software producer) ---

  // Block that the producer is filling now (for software producers that copy).
  AdcFrame* ProducerBlock() {
    const uint32_t w = written_.load(std::memory_order_relaxed);
    return &buffer_[(w % kBlocks) * kBlockFrames];
  }

  // Half/full-transfer event: one more block is complete. Never blocks.
  void OnBlockComplete() {
    const uint32_t w = written_.load(std::memory_order_relaxed) + 1;
    written_.store(w, std::memory_order_release);
  }

  // --- consumer side (main loop) ---

  // Oldest complete block that is still intact, if any. Blocks the DMA has
  // lapped are skipped and reported in lost_before.
  bool Claim(BlockView& view) {
    const uint32_t w = written_.load(std::memory_order_acquire);
    uint32_t r = read_;
    if (w == r) return false;
    uint32_t lost = 0;
    // Blocks r .. w-1 are complete; a block survives while w - r <= kSurvivingBlocks.
    if (w - r > kSurvivingBlocks) {
      lost = (w - r) - kSurvivingBlocks;
      r += lost;
      overruns_ += lost;
    }
    read_ = r;
    view.frames = &buffer_[(r % kBlocks) * kBlockFrames];
    view.count = kBlockFrames;
    view.sequence = r;
    view.lost_before = lost;
    return true;
  }

  // Releases the claimed block. Returns false (and counts an overrun) if the
  // DMA reached this block while it was being processed: its data is suspect.
  bool Finish(const BlockView& view) {
    const uint32_t w = written_.load(std::memory_order_acquire);
    read_ = view.sequence + 1;
    if (w - view.sequence > kSurvivingBlocks) {
      ++overruns_;
      ++corrupted_;
      return false;
    }
    return true;
  }

  // True while the DMA has not reached the claimed block again.
  bool Intact(const BlockView& view) const {
    return written_.load(std::memory_order_acquire) - view.sequence <= kSurvivingBlocks;
  }

  // Complete blocks waiting for the consumer (may exceed what survives).
  uint32_t pending() const { return written_.load(std::memory_order_acquire) - read_; }
  uint32_t blocks_written() const { return written_.load(std::memory_order_acquire); }
  // Blocks lost to the producer lapping the consumer (includes corrupted ones).
  uint32_t overruns() const { return overruns_; }
  // Blocks overwritten while the consumer was processing them.
  uint32_t corrupted() const { return corrupted_; }

 private:
  AdcFrame buffer_[kCapacityFrames] = {};
  std::atomic<uint32_t> written_{0};  // written by the producer only
  uint32_t read_ = 0;                 // consumer only
  uint32_t overruns_ = 0;             // consumer only
  uint32_t corrupted_ = 0;            // consumer only
};

}  // namespace vlp
