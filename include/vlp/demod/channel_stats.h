// Per-channel sum, sum of squares and clip count over a run of frames: the
// SNR estimate's raw material, shared by both banks. The banks take it as a
// policy (StatsKernel) so that a host SIMD version can stand in; every
// version must give the same numbers (tests/host/kernels).
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/demod/window_result.h"
#include "vlp/ring/adc_frame.h"

namespace vlp::demod {

// Adds n frames to stats; returns the channel-samples at or beyond a rail.
// Frame-major with one running sum per channel: the four channels' work
// interleaves (no strided pass per channel), and a sample is inside the
// rails iff (x - low - 1) as unsigned is below (high - low - 1) (rails with
// clip_low < clip_high, which Validate() checks).
inline uint32_t AccumulateChannelStats(const AdcFrame* frames, size_t n, int16_t clip_low,
                                       int16_t clip_high, ChannelStats stats[kChannels]) {
  const int32_t low_plus_one = int32_t{clip_low} + 1;
  const uint32_t inside_span = static_cast<uint32_t>(int32_t{clip_high} - low_plus_one);
  const uint32_t total = static_cast<uint32_t>(n * kChannels);
  uint32_t inside = 0;
  // Blocks of 2^16 frames keep the int32 sums exact (|x| <= 2^15).
  while (n > 0) {
    const size_t block = n < 65536 ? n : 65536;
    int32_t sum[kChannels] = {0, 0, 0, 0};
    uint64_t sum_sq[kChannels] = {0, 0, 0, 0};
    for (size_t t = 0; t < block; ++t) {
      for (size_t c = 0; c < kChannels; ++c) {
        const int32_t x = frames[t].ch[c];
        sum[c] += x;
        sum_sq[c] += static_cast<uint32_t>(x * x);
        inside += static_cast<uint32_t>(x - low_plus_one) < inside_span;
      }
    }
    for (size_t c = 0; c < kChannels; ++c) {
      stats[c].sum += sum[c];
      stats[c].sum_sq += sum_sq[c];
    }
    frames += block;
    n -= block;
  }
  return total - inside;
}

// The default StatsKernel of the banks.
struct PortableChannelStats {
  static uint32_t Accumulate(const AdcFrame* frames, size_t n, int16_t clip_low, int16_t clip_high,
                             ChannelStats stats[kChannels]) {
    return AccumulateChannelStats(frames, n, clip_low, clip_high, stats);
  }
};

}  // namespace vlp::demod
