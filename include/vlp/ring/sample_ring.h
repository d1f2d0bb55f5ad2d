// Circular DMA buffer of ADC frames, split into blocks (2 blocks = the DMA's
// half- and full-transfer interrupts). Single producer (the DMA, whose
// interrupt calls OnBlockComplete), single consumer (the main loop, which
// claims and finishes blocks), fixed capacity, no locks.
//
// Overrun: real DMA hardware never waits. When a block completes and the block
// the DMA now starts writing has not been finished by the consumer, that
// block's data is being overwritten. The consumer learns of it on Claim()
// (lost blocks are skipped and reported with the next good block) or on
// Finish() (the block changed while it was being processed). Every lost block
// is counted; nothing is silent.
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

template <size_t kBlockFrames, size_t kBlocks = 2>
class SampleRing {
  static_assert(kBlocks >= 2, "the DMA needs a block to write while one is read");
  static_assert(kBlockFrames > 0, "empty blocks");

 public:
  static constexpr size_t kBlockSize = kBlockFrames;
  static constexpr size_t kBlockCount = kBlocks;
  static constexpr size_t kCapacityFrames = kBlockFrames * kBlocks;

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
    // Blocks r .. w-1 are complete; block w is being written. With kBlocks
    // slots, a complete block survives only while w - r <= kBlocks - 1.
    if (w - r > kBlocks - 1) {
      lost = (w - r) - (kBlocks - 1);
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
    if (w - view.sequence > kBlocks - 1) {
      ++overruns_;
      ++corrupted_;
      return false;
    }
    return true;
  }

  // True while the DMA has not reached the claimed block again.
  bool Intact(const BlockView& view) const {
    return written_.load(std::memory_order_acquire) - view.sequence <= kBlocks - 1;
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
