// vlp::demod::AccumulateChannelStats (vlp/demod/front_end.h) with AVX2:
// four frames per register; the banks' FrontEnd on AVX2 hosts (at K = 1
// it was most of the IQ bank's time). Same results (tests/host/kernels).
// Call it only where CpuHasAvx2() is true.
#pragma once

#include <cstddef>
#include <cstdint>

#include "vlp/demod/front_end.h"
#include "vlp/demod/window_result.h"
#include "vlp/ring/adc_frame.h"

namespace vlp::kernels {

// Adds n frames to stats; returns the channel-samples at or beyond a rail.
uint32_t Avx2AccumulateChannelStats(const AdcFrame* frames, size_t n, int16_t clip_low, int16_t clip_high,
                                    demod::ChannelStats stats[kChannels]);

// The FrontEnd policy of the banks (demod::PortableFrontEnd's twin).
struct Avx2FrontEnd {
  static uint32_t Accumulate(const AdcFrame* frames, size_t n, int16_t clip_low, int16_t clip_high,
                             demod::ChannelStats stats[kChannels]) {
    return Avx2AccumulateChannelStats(frames, n, clip_low, clip_high, stats);
  }
  static uint32_t SplitAndAccumulate(const AdcFrame* frames, size_t n, int16_t* channel0, size_t stride,
                                     int16_t clip_low, int16_t clip_high, demod::ChannelStats stats[kChannels]) {
    demod::SplitChannels(frames, n, channel0, stride);
    return Avx2AccumulateChannelStats(frames, n, clip_low, clip_high, stats);
  }
  static void TaperRows(int16_t* channel0, size_t stride, const int32_t* weights, size_t n) {
    demod::TaperRows(channel0, stride, weights, n);  // the compiler vectorises the loop
  }
};

}  // namespace vlp::kernels
