// Per-channel sum, sum of squares and clip count over a run of frames: the
// SNR estimate's raw material, shared by both banks.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/demod/window_result.h"
#include "vlp/ring/adc_frame.h"

namespace vlp::demod {

// Adds n frames to stats; returns the channel-samples at or beyond a rail.
inline uint32_t AccumulateChannelStats(const AdcFrame* frames, size_t n, int16_t clip_low,
                                       int16_t clip_high, ChannelStats stats[kChannels]) {
  uint32_t clipped = 0;
  for (size_t c = 0; c < kChannels; ++c) {
    int64_t sum = 0;
    uint64_t sum_sq = 0;
    for (size_t t = 0; t < n; ++t) {
      const int32_t x = frames[t].ch[c];
      sum += x;
      sum_sq += static_cast<uint64_t>(static_cast<int64_t>(x) * x);
      clipped += (x <= clip_low) | (x >= clip_high);
    }
    stats[c].sum += sum;
    stats[c].sum_sq += sum_sq;
  }
  return clipped;
}

}  // namespace vlp::demod
