// vlp::demod::AccumulateChannelStats (vlp/demod/channel_stats.h) with AVX2:
// four frames per register. The banks call the portable function directly
// today; at K = 1 it is most of the IQ bank's time (tools/bench-replay's
// breakdown), so this is ready for the banks to take as a policy. Same
// results (tests/host/kernels). Call it only where CpuHasAvx2() is true.
#pragma once

#include <cstddef>
#include <cstdint>

#include "vlp/demod/window_result.h"
#include "vlp/ring/adc_frame.h"

namespace vlp::kernels {

// Adds n frames to stats; returns the channel-samples at or beyond a rail.
uint32_t Avx2AccumulateChannelStats(const AdcFrame* frames, size_t n, int16_t clip_low, int16_t clip_high,
                                    demod::ChannelStats stats[kChannels]);

}  // namespace vlp::kernels
