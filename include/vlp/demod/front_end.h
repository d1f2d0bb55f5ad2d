// The banks' front end: what happens to the frames before any mixing.
// Per-channel sum, sum of squares and clip count over a run of frames (the
// SNR estimate's raw material), the split of interleaved frames into
// channel rows, and the taper of a tapered segment's rows. The banks take
// it as a policy (FrontEnd, kernel_policies.h) so that a host SIMD or MCU
// assembly version can stand in; every version must give the same numbers
// (tests/host/kernels, the fw-qemu runs).
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/demod/window_result.h"
#include "vlp/ring/adc_frame.h"

namespace vlp::demod {

// Adds n frames to stats; returns the channel-samples at or beyond a rail.
// One pass per channel with its sums in registers (the Cortex-M4 has too
// few for four channels' 64-bit sums at once): a strided load, an add, a
// 32x32+64 multiply-accumulate (SMLAL) and a range check per sample. A sample
// is inside the rails iff (x - low - 1) as unsigned is below
// (high - low - 1) (rails with clip_low < clip_high, which Validate() checks).
inline uint32_t AccumulateChannelStats(const AdcFrame* frames, size_t n, int16_t clip_low,
                                       int16_t clip_high, ChannelStats stats[kChannels]) {
  const int32_t low_plus_one = int32_t{clip_low} + 1;
  const uint32_t inside_span = static_cast<uint32_t>(int32_t{clip_high} - low_plus_one);
  uint32_t inside = 0;
  for (size_t c = 0; c < kChannels; ++c) {
    int64_t sum = 0;
    int64_t sum_sq = 0;  // < 2^30 per sample: 2^33 samples before it could wrap
    for (size_t t = 0; t < n; ++t) {
      const int32_t x = frames[t].ch[c];
      sum += x;
      sum_sq += static_cast<int64_t>(x) * x;
      inside += static_cast<uint32_t>(x - low_plus_one) < inside_span;
    }
    stats[c].sum += sum;
    stats[c].sum_sq += static_cast<uint64_t>(sum_sq);
  }
  return static_cast<uint32_t>(n * kChannels) - inside;
}

// Channel c of frame t to channel0[c * stride + t]: the IQ bank's
// channel-major chunk buffer.
inline void SplitChannels(const AdcFrame* frames, size_t n, int16_t* channel0, size_t stride) {
  for (size_t t = 0; t < n; ++t) {
    for (size_t c = 0; c < kChannels; ++c) channel0[c * stride + t] = frames[t].ch[c];
  }
}

// A tapered segment's rows: x = (x w + 2^14) >> 15 for the 4 rows
// channel0 + c * stride, w = weights[t] in Q15 [0, 32767] (one taper zone);
// |x w| < 2^30, and the result fits int16.
inline void TaperRows(int16_t* channel0, size_t stride, const int32_t* weights, size_t n) {
  for (size_t c = 0; c < kChannels; ++c) {
    int16_t* row = channel0 + c * stride;
    for (size_t t = 0; t < n; ++t) row[t] = static_cast<int16_t>((row[t] * weights[t] + (1 << 14)) >> 15);
  }
}

// The default FrontEnd of the banks (the reference). A FrontEnd has
//   Accumulate(frames, n, clip_low, clip_high, stats) -> clipped count,
//   SplitAndAccumulate(frames, n, channel0, stride, clip_low, clip_high, stats):
//     the same, and SplitChannels in the same pass where a kernel can, and
//   TaperRows(channel0, stride, weights, n): the rows' taper, as above.
struct PortableFrontEnd {
  static uint32_t Accumulate(const AdcFrame* frames, size_t n, int16_t clip_low, int16_t clip_high,
                             ChannelStats stats[kChannels]) {
    return AccumulateChannelStats(frames, n, clip_low, clip_high, stats);
  }
  static uint32_t SplitAndAccumulate(const AdcFrame* frames, size_t n, int16_t* channel0, size_t stride,
                                     int16_t clip_low, int16_t clip_high, ChannelStats stats[kChannels]) {
    SplitChannels(frames, n, channel0, stride);
    return AccumulateChannelStats(frames, n, clip_low, clip_high, stats);
  }
  static void TaperRows(int16_t* channel0, size_t stride, const int32_t* weights, size_t n) {
    demod::TaperRows(channel0, stride, weights, n);
  }
};

}  // namespace vlp::demod
